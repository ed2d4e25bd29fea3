#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "../expect_error.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/number_list.h"
#include "core/common/pose.h"
#include "core/common/pose_json.h"

#include <nlohmann/json.hpp>
#include "core/common/random.h"

using namespace gengrasp;

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    (void)c.next();
  }
  EXPECT_NE(Rng(42).next(), Rng(43).next());
  EXPECT_NE(Rng::stream(1, 0).next(), Rng::stream(1, 1).next());
  EXPECT_EQ(Rng::stream(1, 5).next(), Rng::stream(1, 5).next());
}

TEST(Rng, UniformAndNormalMoments) {
  Rng rng(7);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = rng.normal();
    sn += z;
    sn2 += z * z;
  }
  // Standard errors: uniform mean 0.29/sqrt(n) ~ 6.5e-4, normal mean 2.2e-3, variance 3.2e-3.
  EXPECT_NEAR(su / n, 0.5, 4e-3);
  EXPECT_NEAR(sn / n, 0.0, 1.2e-2);
  EXPECT_NEAR(sn2 / n, 1.0, 1.6e-2);
}

TEST(Rng, IndexInRange) {
  Rng rng(3);
  int counts[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 50000; ++i) counts[rng.index(5)]++;
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(NumberList, AssignmentsComeInOrderTrimmedAndAMissingEqualsIsAnError) {
  std::vector<std::pair<std::string, std::string>> seen;
  const auto keep = [&](const std::string& n, const std::string& v) { seen.emplace_back(n, v); };
  for_each_assignment(" a = 1 ,, b=x=2 ,", "--joints", keep);
  EXPECT_EQ(seen, (std::vector<std::pair<std::string, std::string>>{{"a", "1"}, {"b", "x=2"}}));
  seen.clear();
  EXPECT_THROW_MESSAGE(for_each_assignment("a=1, b", "--joints", keep), InputError, "--joints: 'b' is not NAME=VALUE");
  EXPECT_EQ(seen.size(), 1u);  // the item before the bad one was seen first
}

TEST(NumberList, CommaSeparatedFiniteNumbersWithSpacesAroundThem) {
  EXPECT_EQ(parse_number_list("1, -2.5 ,3e-2", "--x"), (std::vector<double>{1, -2.5, 0.03}));
  EXPECT_TRUE(parse_number_list("", "--x").empty());
  EXPECT_THROW_MESSAGE(parse_number_list("1,,2", "--x"), InputError, "--x: '1,,2' has an empty item");
  EXPECT_THROW_MESSAGE(parse_number_list("1,2,", "--x"), InputError, "has an empty item");
  EXPECT_THROW_MESSAGE(parse_number_list(",1", "--x"), InputError, "has an empty item");
  EXPECT_THROW_MESSAGE(parse_number_list(" ", "--x"), InputError, "has an empty item");
  EXPECT_THROW_MESSAGE(parse_number_list("1,2x", "--x"), InputError, "'2x' is not a finite number (in '1,2x')");
  EXPECT_THROW_MESSAGE(parse_number_list("nan", "--x"), InputError, "'nan' is not a finite number");
  EXPECT_THROW_MESSAGE(parse_number_list("1e999", "--x"), InputError, "'1e999' is not a finite number");
  EXPECT_THROW_MESSAGE(parse_number_list("1 2", "--x"), InputError, "'1 2' is not a finite number");
  EXPECT_THROW_MESSAGE(parse_number_list("1e-400", "--x"), InputError, "'1e-400' is not a finite number");
  double v = 0.0;
  EXPECT_TRUE(parse_finite("-0.25", &v));
  EXPECT_EQ(v, -0.25);
  EXPECT_FALSE(parse_finite("", &v));
  EXPECT_FALSE(parse_finite("0.5 ", &v));  // callers trim first
  EXPECT_FALSE(parse_finite("inf", &v));
  EXPECT_EQ(trim_blanks(" \t a b\t "), "a b");
  EXPECT_EQ(trim_blanks(" \t "), "");
}

TEST(Pose, ParseAndRoundTrip) {
  const Pose X = parse_pose("0.1,0.2,0.3,0,0,0,1", "--wrist");
  const auto a = pose_to_array(X);
  EXPECT_NEAR(a[0], 0.1, 1e-12);
  EXPECT_NEAR(a[6], 1.0, 1e-12);
  EXPECT_TRUE(is_rigid(X.matrix()));
  EXPECT_THROW_MESSAGE(parse_pose("1,2", "--wrist"), InputError, "--wrist");
  EXPECT_THROW_MESSAGE(parse_pose("1,2,x", "--wrist"), InputError, "--wrist");
  EXPECT_THROW_MESSAGE(parse_pose("1,2,3,0,0,0,0", "--wrist"), InputError, "--wrist");
  EXPECT_THROW_MESSAGE(parse_pose("1,2,nan", "--wrist"), InputError, "--wrist");
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M(0, 0) = 2;
  EXPECT_FALSE(is_rigid(M));
}

TEST(Pose, LookAtPointsZAtTarget) {
  const Pose X = look_at({1, 0, 1}, {0, 0, 0});
  const Eigen::Vector3d z = X.linear().col(2);
  EXPECT_NEAR((z - Eigen::Vector3d(-1, 0, -1).normalized()).norm(), 0, 1e-12);
  EXPECT_TRUE(is_rigid(X.matrix()));
}

TEST(AtomicFile, WriteReadHash) {
  const std::string path = (std::filesystem::temp_directory_path() / "gg_atomic_test.bin").string();
  write_file_atomic(path, "hello");
  EXPECT_EQ(read_file(path), "hello");
  EXPECT_EQ(file_hash(path), content_hash("hello"));
  EXPECT_NE(content_hash("hello"), content_hash("hellp"));
  std::remove(path.c_str());
  EXPECT_THROW_MESSAGE(read_file("/nonexistent/file"), InputError, "/nonexistent/file");
  EXPECT_THROW_MESSAGE(write_file_atomic("/nonexistent/dir/file", "x"), InputError, "/nonexistent/dir/file");
}

TEST(PoseJson, RoundTripAndMessages) {
  using nlohmann::json;
  const Pose X = make_pose(0.1, -0.2, 0.3, 0.5, 0.5, -0.5, 0.5);
  const Pose Y = pose_from_json(pose_to_json(X), "t");
  EXPECT_TRUE(X.isApprox(Y, 1e-12));
  auto message = [](const json& j) {
    try {
      pose_from_json(j, "f.json: wrist");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(json::parse(R"({"q": [1, 0, 0, 0]})")), "f.json: wrist: missing \"p\" (expected [x, y, z])");
  EXPECT_EQ(message(json::parse(R"({"p": [0, 0], "q": [1, 0, 0, 0]})")), "f.json: wrist.p: must be [x, y, z]");
  EXPECT_EQ(message(json::parse(R"({"p": [0, 0, "a"], "q": [1, 0, 0, 0]})")), "f.json: wrist.p: must hold numbers");
  EXPECT_NE(message(json::parse(R"({"p": [0, 0, 0], "q": [2, 0, 0, 0]})")).find("not a unit quaternion"),
            std::string::npos);
  EXPECT_NE(message(json::parse("[1, 2]")).find("expected {"), std::string::npos);
  // Positions are bounded (a camera at 1e300 m): the coordinate in short form, the bound.
  EXPECT_EQ(message(json::parse(R"({"p": [0, 1e300, 0], "q": [1, 0, 0, 0]})")),
            "f.json: wrist.p: coordinate 1e+300 m is out of range (within 1000 m of the origin)");
  EXPECT_EQ(message(json::parse(R"({"p": [-999, 0, 0], "q": [1, 0, 0, 0]})")), "no error");
}
