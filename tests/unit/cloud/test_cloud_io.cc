// Reading and writing clouds: PCD (ascii, binary, binary_compressed), PLY,
// depth images, sidecars, and every malformed input giving InputError.
#include <gtest/gtest.h>

#include <array>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "../expect_error.h"
#include "core/cloud/cloud_io.h"
#include "core/cloud/lzf.h"
#include "core/cloud/pcd_io.h"
#include "core/cloud/ply_io.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/random.h"
#include "../common/shared_data.h"

using namespace gengrasp;
namespace fs = std::filesystem;

namespace {


// A fresh temporary folder per test.
class CloudIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gg_cloud_io_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// An organised 4 x 3 cloud with NaNs and normals.
PointCloud small_organised() {
  PointCloud c;
  c.width = 4;
  c.height = 3;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 12; ++i) {
    if (i % 5 == 2) c.points.emplace_back(nan, nan, nan);
    else c.points.emplace_back(0.1f * i, -0.2f * i + 0.123456f, 1.0f + 0.01f * i);
    c.normals.emplace_back(0.f, 0.6f, 0.8f);
  }
  c.X_WC = make_pose(0.5, -0.25, 1.5, std::cos(0.3), 0.0, std::sin(0.3), 0.0);
  return c;
}

void expect_same(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!is_finite_point(a.points[i])) {
      EXPECT_FALSE(is_finite_point(b.points[i])) << i;
      continue;
    }
    EXPECT_EQ(a.points[i], b.points[i]) << i;
  }
  ASSERT_EQ(a.has_normals(), b.has_normals());
  if (a.has_normals()) {
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.normals[i], b.normals[i]) << i;
  }
  EXPECT_TRUE(a.X_WC.isApprox(b.X_WC, 1e-12));
}

template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

std::string pcd_header(const std::string& fields, const std::string& size, const std::string& type,
                       int width, int height, const std::string& data) {
  return "# test\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type +
         "\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(width * height) + "\nDATA " + data +
         "\n";
}

}  // namespace

TEST(Lzf, RoundTripsAndRejectsCorruptData) {
  Rng rng(5);
  std::string data;
  for (int i = 0; i < 50000; ++i)  // compressible: runs and repeats, plus noise
    data.push_back(static_cast<char>(i % 97 < 60 ? (i / 7) % 13 : rng.index(256)));
  const std::string packed =
      lzf_compress(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
  EXPECT_LT(packed.size(), data.size());
  std::string out(data.size(), '\0');
  EXPECT_EQ(lzf_decompress(reinterpret_cast<const std::uint8_t*>(packed.data()), packed.size(),
                           reinterpret_cast<std::uint8_t*>(&out[0]), out.size()),
            "");
  EXPECT_EQ(out, data);
  // Wrong output size, truncated input, random garbage: an error string, never a crash.
  std::string small(data.size() - 1, '\0');
  EXPECT_NE(lzf_decompress(reinterpret_cast<const std::uint8_t*>(packed.data()), packed.size(),
                           reinterpret_cast<std::uint8_t*>(&small[0]), small.size()),
            "");
  EXPECT_NE(lzf_decompress(reinterpret_cast<const std::uint8_t*>(packed.data()), packed.size() / 2,
                           reinterpret_cast<std::uint8_t*>(&out[0]), out.size()),
            "");
  for (int trial = 0; trial < 200; ++trial) {
    std::string junk(1 + rng.index(300), '\0');
    for (char& c : junk) c = static_cast<char>(rng.index(256));
    std::string sink(1 + rng.index(2000), '\0');
    (void)lzf_decompress(reinterpret_cast<const std::uint8_t*>(junk.data()), junk.size(),
                         reinterpret_cast<std::uint8_t*>(&sink[0]), sink.size());
  }
  // Incompressible data grows by at most 1 byte in 32.
  std::string noise(4096, '\0');
  for (char& c : noise) c = static_cast<char>(rng.index(256));
  EXPECT_LE(lzf_compress(reinterpret_cast<const std::uint8_t*>(noise.data()), noise.size()).size(),
            noise.size() + noise.size() / 32 + 1);
}

TEST_F(CloudIo, PcdRoundTripsInEveryEncoding) {
  const PointCloud c = small_organised();
  for (PcdEncoding e : {PcdEncoding::kAscii, PcdEncoding::kBinary, PcdEncoding::kBinaryCompressed}) {
    PcdWriteOptions o;
    o.encoding = e;
    save_pcd(path("c.pcd"), c, o);
    const PointCloud back = load_cloud(path("c.pcd"));
    expect_same(c, back);
    EXPECT_EQ(back.source, path("c.pcd"));
    o.write_normals = false;
    save_pcd(path("c.pcd"), c, o);
    EXPECT_FALSE(load_cloud(path("c.pcd")).has_normals());
  }
}

TEST_F(CloudIo, PcdReadsOtherFieldTypesAndSkipsExtraFields) {
  // x as double, y as int16, z as uint8 (COUNT 1), a 3-float padding field between.
  std::string bytes = "VERSION .7\nFIELDS x _ y z rgb\nSIZE 8 4 2 1 4\nTYPE F F I U U\n"
                      "COUNT 1 3 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n";
  for (int i = 0; i < 2; ++i) {
    const double x = 1.5 + i;
    const float pad[3] = {9, 9, 9};
    const std::int16_t y = static_cast<std::int16_t>(-7 - i);
    const std::uint8_t z = static_cast<std::uint8_t>(200 + i);
    const std::uint32_t rgb = 0xffffff;
    bytes.append(reinterpret_cast<const char*>(&x), 8);
    bytes.append(reinterpret_cast<const char*>(pad), 12);
    bytes.append(reinterpret_cast<const char*>(&y), 2);
    bytes.append(reinterpret_cast<const char*>(&z), 1);
    bytes.append(reinterpret_cast<const char*>(&rgb), 4);
  }
  const PointCloud c = parse_pcd(bytes, "typed.pcd");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[1], Eigen::Vector3f(2.5f, -8.f, 201.f));
  EXPECT_FALSE(c.has_normals());
  // ASCII with nan tokens and an rgb column.
  const PointCloud a = parse_pcd(pcd_header("x y z rgb", "4 4 4 4", "F F F F", 2, 1, "ascii") +
                                     "1 2 3 4.2e6\nnan nan nan 0\n",
                                 "a.pcd");
  EXPECT_EQ(a.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_FALSE(is_finite_point(a.points[1]));
}

TEST(CloudIoScan, RealScanLoadsOrganisedWithNaNs) {
  GENGRASP_REQUIRE_SHARED(testdata::kMilkScan);
  const PointCloud c = load_cloud(testdata::shared_path(testdata::kMilkScan));
  EXPECT_EQ(c.width, 640u);
  EXPECT_EQ(c.height, 480u);
  EXPECT_TRUE(c.is_organised());
  ASSERT_EQ(c.size(), 640u * 480u);
  std::size_t finite = 0;
  for (const auto& p : c.points)
    if (is_finite_point(p)) {
      ++finite;
      EXPECT_GT(p.z(), 0.3f);  // a Kinect sees nothing nearer
      EXPECT_LT(p.z(), 5.0f);
    }
  EXPECT_GT(finite, 200000u);
  EXPECT_LT(finite, c.size());  // it has NaNs
  EXPECT_TRUE(c.X_WC.isApprox(Pose::Identity()));
  // Row-major organisation: neighbouring pixels are neighbouring points.
  const Eigen::Vector3f a = c.points[240 * 640 + 320], b = c.points[240 * 640 + 321];
  ASSERT_TRUE(is_finite_point(a) && is_finite_point(b));
  EXPECT_LT((a - b).norm(), 0.02f);
}

TEST_F(CloudIo, TruncatedOrCorruptScanGivesInputErrorNeverACrash) {
  GENGRASP_REQUIRE_SHARED(testdata::kMilkScan);
  const std::string bytes = read_file(testdata::shared_path(testdata::kMilkScan));
  const std::size_t header = bytes.find("DATA binary_compressed\n") + 23;
  std::uint32_t packed = 0;
  std::memcpy(&packed, bytes.data() + header, 4);
  const std::size_t data_end = header + 8 + packed;  // PCL may pad the file beyond this
  ASSERT_LE(data_end, bytes.size());
  // Cut the file anywhere: header, size words, compressed body.
  for (std::size_t cut : {std::size_t(0), std::size_t(40), header - 3, header, header + 5,
                          header + 8, header + 100, bytes.size() / 2, data_end - 1}) {
    const std::string msg = input_error_of([&] { parse_pcd(bytes.substr(0, cut), "cut.pcd"); });
    EXPECT_NE(msg, "<no InputError>") << cut;
    EXPECT_EQ(msg.rfind("cut.pcd: ", 0), 0u) << msg;
  }
  EXPECT_NE(input_error_of([&] { parse_pcd(bytes.substr(0, bytes.size() / 2), "c.pcd"); })
                .find("truncated"),
            std::string::npos);
  // Corrupt bytes in the body: a clean error or a cloud, never a crash.
  Rng rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    std::string bad = bytes;
    for (int k = 0; k < 20; ++k) bad[header + 8 + rng.index(bad.size() - header - 8)] ^= 0x5a;
    try {
      parse_pcd(bad, "bad.pcd");
    } catch (const InputError&) {
    }
  }
}

TEST_F(CloudIo, TruncatedPcdInEveryEncoding) {
  const PointCloud c = small_organised();
  for (PcdEncoding e : {PcdEncoding::kAscii, PcdEncoding::kBinary, PcdEncoding::kBinaryCompressed}) {
    PcdWriteOptions o;
    o.encoding = e;
    const std::string bytes = encode_pcd(c, o);
    write_file_atomic(path("t.pcd"), bytes.substr(0, bytes.size() - 30));
    const std::string msg = input_error_of([&] { load_cloud(path("t.pcd")); });
    EXPECT_NE(msg.find("t.pcd"), std::string::npos) << msg;
    EXPECT_TRUE(msg.find("truncated") != std::string::npos || msg.find("corrupt") != std::string::npos)
        << msg;
  }
}

TEST(CloudIoErrors, MalformedPcdHeaders) {
  struct Case {
    std::string bytes, expect;
  };
  const std::string ok_data = "1 2 3\n";
  const Case cases[] = {
      {"", "empty"},
      {"VERSION 0.7\nFIELDS x y z\n", "DATA"},
      {pcd_header("x y", "4 4", "F F", 1, 1, "ascii") + "1 2\n", "no field 'z'"},
      {pcd_header("x y z", "4 4", "F F F", 1, 1, "ascii") + ok_data, "SIZE has 2 entries"},
      {pcd_header("x y z", "4 4 4", "F F Q", 1, 1, "ascii") + ok_data, "TYPE"},
      {pcd_header("x y z", "4 4 3", "F F F", 1, 1, "ascii") + ok_data, "SIZE 3"},
      {pcd_header("x y z", "4 4 4", "F F F", 1, 1, "lzma") + ok_data, "encoding"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n", "POINTS 3"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH -2\nDATA ascii\n", "WIDTH"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nVIEWPOINT 0 0 0 0 0 0 0\nDATA ascii\n1 2 3",
       "zero quaternion"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nBOGUS 1\nDATA ascii\n", "BOGUS"},
      {pcd_header("x y z", "4 4 4", "F F F", 2, 1, "ascii") + "1 2 3\n4 five 6\n", "'five'"},
      {pcd_header("x y z", "4 4 4", "F F F", 1000000, 1000, "binary"), "truncated"},
      {pcd_header("x y z", "4 4 4", "F F F", 1000, 1000, "ascii") + ok_data, "truncated"},
      {pcd_header("x y z", "4 4 4", "F F F", 10, 1, "binary_compressed") + "abc", "size words"},
  };
  for (const Case& c : cases) {
    const std::string msg = input_error_of([&] { parse_pcd(c.bytes, "bad.pcd"); });
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << msg;
  }
}

TEST_F(CloudIo, EmptyMissingAndUnknownFiles) {
  write_file_atomic(path("empty.pcd"), pcd_header("x y z", "4 4 4", "F F F", 0, 1, "ascii"));
  EXPECT_NE(input_error_of([&] { load_cloud(path("empty.pcd")); }).find("no points"), std::string::npos);
  CloudLoadOptions o;
  o.allow_empty = true;
  EXPECT_TRUE(load_cloud(path("empty.pcd"), o).empty());
  EXPECT_NE(input_error_of([&] { load_cloud(path("nope.pcd")); }).find("no such file"), std::string::npos);
  write_file_atomic(path("x.xyz"), "1 2 3\n");
  EXPECT_NE(input_error_of([&] { load_cloud(path("x.xyz")); }).find("unknown point cloud format"),
            std::string::npos);
}

TEST_F(CloudIo, PoseSidecarOverridesViewpoint) {
  PointCloud c = small_organised();
  save_pcd(path("view.pcd"), c);
  const Pose X = make_pose(1, 2, 3, 0, 1, 0, 0);
  save_pose_json(path("view.pose.json"), X);
  const PointCloud back = load_cloud(path("view.pcd"));
  EXPECT_TRUE(back.X_WC.isApprox(X, 1e-12));
  EXPECT_EQ(back.points[0], c.points[0]);  // points are not moved for PCD
  write_file_atomic(path("view.pose.json"), R"({"p": [0, 0, 1], "q": [1, 0, 0, 0]})");
  EXPECT_NEAR(load_cloud(path("view.pcd")).X_WC.translation().z(), 1.0, 1e-12);
  write_file_atomic(path("view.pose.json"),
                    R"({"X_WC": [[1,0,0,0.5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})");
  EXPECT_NEAR(load_cloud(path("view.pcd")).X_WC.translation().x(), 0.5, 1e-12);
  write_file_atomic(path("view.pose.json"), R"({"X_WC": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})");
  EXPECT_NE(input_error_of([&] { load_cloud(path("view.pcd")); }).find("rigid"), std::string::npos);
  write_file_atomic(path("view.pose.json"), "{not json");
  EXPECT_NE(input_error_of([&] { load_cloud(path("view.pcd")); }).find("view.pose.json"),
            std::string::npos);
  CloudLoadOptions o;
  o.X_WC = Pose::Identity();  // an explicit pose wins over a broken sidecar
  EXPECT_TRUE(load_cloud(path("view.pcd"), o).X_WC.isApprox(Pose::Identity()));
  EXPECT_EQ(sidecar_path("a/b/scene.png", ".camera.json"), "a/b/scene.camera.json");
}

TEST_F(CloudIo, PlyAsciiAndBinaryBothEndians) {
  const char* header =
      "ply\nformat %s 1.0\ncomment made by a test\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty double z\nproperty uchar red\nproperty list uchar int extra\n"
      "property float nx\nproperty float ny\nproperty float nz\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  const float xyz[3][3] = {{0.1f, 0.2f, 0.3f}, {-1, 0, 2}, {5, 6, 7}};
  char text[1024];
  std::snprintf(text, sizeof text, header, "ascii");
  std::string ascii = text;
  for (const auto& p : xyz) {
    char line[200];
    std::snprintf(line, sizeof line, "%g %g %g 255 2 7 8 0 0 1\n", p[0], p[1], p[2]);
    ascii += line;
  }
  ascii += "3 0 1 2\n";
  const PointCloud a = parse_ply(ascii, "a.ply");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a.points[1], Eigen::Vector3f(-1, 0, 2));
  ASSERT_TRUE(a.has_normals());
  EXPECT_EQ(a.normals[2], Eigen::Vector3f(0, 0, 1));
  for (bool big : {false, true}) {
    std::snprintf(text, sizeof text, header, big ? "binary_big_endian" : "binary_little_endian");
    std::string bin = text;
    auto put = [&](const void* v, int n) {
      std::string b(static_cast<const char*>(v), n);
      if (big) std::reverse(b.begin(), b.end());
      bin += b;
    };
    for (const auto& p : xyz) {
      const double z = p[2];
      const std::uint8_t red = 1, count = 1;
      const std::int32_t extra = 42;
      const float n[3] = {1, 0, 0};
      put(&p[0], 4), put(&p[1], 4), put(&z, 8), put(&red, 1), put(&count, 1), put(&extra, 4);
      for (float v : n) put(&v, 4);
    }
    const PointCloud b = parse_ply(bin, "b.ply");
    ASSERT_EQ(b.size(), 3u);
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(b.points[i], Eigen::Vector3f(xyz[i][0], xyz[i][1], xyz[i][2])) << big;
    EXPECT_EQ(b.normals[0], Eigen::Vector3f(1, 0, 0));
    EXPECT_NE(input_error_of([&] { parse_ply(bin.substr(0, bin.size() - 10), "t.ply"); }).find("truncated"),
              std::string::npos);
  }
  EXPECT_NE(input_error_of([&] { parse_ply("plx\n", "n.ply"); }).find("not a PLY"), std::string::npos);
  EXPECT_NE(input_error_of([&] {
              parse_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n", "m.ply");
            }).find("x, y and z"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { parse_ply("ply\nformat ascii 1.0\nelement vertex 1\n", "h.ply"); })
                .find("end_header"),
            std::string::npos);
}

TEST_F(CloudIo, DepthPngNeedsIntrinsicsAndBackProjects) {
  DepthImage img;
  img.width = 8;
  img.height = 6;
  img.depth.assign(48, 0.0f);
  img.depth[2 * 8 + 5] = 1.234f;  // u = 5, v = 2
  img.depth[5 * 8 + 0] = 0.5f;
  save_depth_png(path("d.png"), img);
  // No intrinsics: a clear error naming the sidecar and the option.
  const std::string msg = input_error_of([&] { load_cloud(path("d.png")); });
  EXPECT_NE(msg.find("intrinsics"), std::string::npos) << msg;
  EXPECT_NE(msg.find("d.camera.json"), std::string::npos) << msg;
  CloudLoadOptions o;
  o.intrinsics = CameraIntrinsics{100, 110, 4, 3};
  const PointCloud c = load_cloud(path("d.png"), o);
  EXPECT_EQ(c.width, 8u);
  EXPECT_EQ(c.height, 6u);
  const Eigen::Vector3f p = c.points[2 * 8 + 5];
  EXPECT_NEAR(p.z(), 1.234f, 1e-6);  // PNG holds whole millimetres
  EXPECT_NEAR(p.x(), 1.234 * (5 - 4) / 100.0, 1e-6);
  EXPECT_NEAR(p.y(), 1.234 * (2 - 3) / 110.0, 1e-6);
  EXPECT_FALSE(is_finite_point(c.points[0]));  // zero depth is no reading
  // Sidecar intrinsics and pose: points are moved into W.
  write_file_atomic(path("d.camera.json"), R"({"fx": 100, "fy": 110, "cx": 4, "cy": 3})");
  save_pose_json(path("d.pose.json"), make_pose(0, 0, 2, 1, 0, 0, 0));
  const PointCloud w = load_cloud(path("d.png"));
  EXPECT_NEAR(w.points[2 * 8 + 5].z(), 2 + 1.234f, 1e-5);
  EXPECT_NEAR(w.viewpoint().z(), 2.0, 1e-12);
  write_file_atomic(path("d.camera.json"), R"({"fx": 0, "fy": 110, "cx": 4, "cy": 3})");
  EXPECT_NE(input_error_of([&] { load_cloud(path("d.png")); }).find("positive fx"), std::string::npos);
  write_file_atomic(path("e.png"), "\x89PNG\r\n\x1a\n garbage");
  o.read_sidecars = false;
  EXPECT_NE(input_error_of([&] { load_cloud(path("e.png"), o); }).find("e.png"), std::string::npos);
  EXPECT_THROW_MESSAGE(parse_intrinsics("1,2,3", "--intrinsics"), InputError, "expected fx,fy,cx,cy");
  EXPECT_THROW_MESSAGE(parse_intrinsics("-1,2,3,4", "--intrinsics"), InputError, "positive fx, fy");
}

TEST_F(CloudIo, DepthPfmAndNpyInMetres) {
  // 3 x 2 PFM, little-endian (negative scale), rows bottom to top.
  std::string pfm = "Pf\n3 2\n-1.0\n";
  const float bottom[3] = {2.0f, 2.5f, 3.0f}, top[3] = {1.0f, 0.0f, 1.5f};
  pfm.append(reinterpret_cast<const char*>(bottom), 12);
  pfm.append(reinterpret_cast<const char*>(top), 12);
  write_file_atomic(path("d.pfm"), pfm);
  CloudLoadOptions o;
  o.intrinsics = CameraIntrinsics{10, 10, 1, 0.5};
  const PointCloud c = load_cloud(path("d.pfm"), o);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_FLOAT_EQ(c.points[0].z(), 1.0f);  // top-left pixel
  EXPECT_FALSE(is_finite_point(c.points[1]));
  EXPECT_FLOAT_EQ(c.points[5].z(), 3.0f);
  write_file_atomic(path("t.pfm"), pfm.substr(0, pfm.size() - 4));
  EXPECT_NE(input_error_of([&] { load_cloud(path("t.pfm"), o); }).find("truncated"), std::string::npos);
  write_file_atomic(path("c.pfm"), "PF\n1 1\n-1\nxxxxxxxxxxxx");
  EXPECT_NE(input_error_of([&] { load_cloud(path("c.pfm"), o); }).find("greyscale"), std::string::npos);

  // NumPy float32 (2, 3), version 1.0 header padded to 64 bytes.
  auto npy = [](const std::string& descr, const std::string& shape, const std::string& body) {
    std::string h = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': " + shape + ", }";
    while ((10 + h.size() + 1) % 64) h += ' ';
    h += '\n';
    std::string out = "\x93NUMPY";
    out += '\x01';
    out += '\x00';
    out += static_cast<char>(h.size() & 0xff);
    out += static_cast<char>(h.size() >> 8);
    return out + h + body;
  };
  const float f[6] = {1, 2, 3, 4, std::numeric_limits<float>::quiet_NaN(), -1};
  write_file_atomic(path("d.npy"), npy("<f4", "(2, 3)", std::string(reinterpret_cast<const char*>(f), 24)));
  const PointCloud n = load_cloud(path("d.npy"), o);
  ASSERT_EQ(n.size(), 6u);
  EXPECT_EQ(n.width, 3u);
  EXPECT_FLOAT_EQ(n.points[3].z(), 4.0f);
  EXPECT_FALSE(is_finite_point(n.points[4]));  // NaN and negative depths are missing
  EXPECT_FALSE(is_finite_point(n.points[5]));
  const std::uint16_t mm[2] = {1000, 2500};
  write_file_atomic(path("m.npy"), npy("<u2", "(1, 2)", std::string(reinterpret_cast<const char*>(mm), 4)));
  EXPECT_FLOAT_EQ(load_cloud(path("m.npy"), o).points[1].z(), 2.5f);
  write_file_atomic(path("b.npy"), npy("<i8", "(1, 2)", std::string(16, '\0')));
  EXPECT_NE(input_error_of([&] { load_cloud(path("b.npy"), o); }).find("dtype"), std::string::npos);
  write_file_atomic(path("s.npy"), npy("<f4", "(2, 3, 4)", std::string(96, '\0')));
  EXPECT_NE(input_error_of([&] { load_cloud(path("s.npy"), o); }).find("shape"), std::string::npos);
  write_file_atomic(path("t.npy"), npy("<f4", "(2, 3)", std::string(20, '\0')));
  EXPECT_NE(input_error_of([&] { load_cloud(path("t.npy"), o); }).find("truncated"), std::string::npos);
}

TEST_F(CloudIo, PcdColoursAreReadFromRgbAndRgbaFields) {
  // Issue 17: PCL packs rgb into a float's bits (0x00RRGGBB) and writes rgba as a uint32.
  const std::uint32_t orange = 0x00ff8010, teal = 0xff2090a0;
  float orange_f;
  std::memcpy(&orange_f, &orange, 4);
  char text[64];
  std::snprintf(text, sizeof text, "%.9g", static_cast<double>(orange_f));
  const PointCloud a = parse_pcd(pcd_header("x y z rgb", "4 4 4 4", "F F F F", 1, 1, "ascii") + "1 2 3 " + text + "\n",
                                 "a.pcd");
  ASSERT_TRUE(a.has_colors());
  EXPECT_EQ(a.colors[0], (std::array<std::uint8_t, 3>{0xff, 0x80, 0x10}));
  std::string bin = pcd_header("x y z rgba", "4 4 4 4", "F F F U", 2, 1, "binary");
  for (std::uint32_t c : {orange, teal}) {
    const float p[3] = {0.1f, 0.2f, 0.3f};
    bin.append(reinterpret_cast<const char*>(p), 12);
    bin.append(reinterpret_cast<const char*>(&c), 4);
  }
  const PointCloud b = parse_pcd(bin, "b.pcd");
  ASSERT_TRUE(b.has_colors());
  EXPECT_EQ(b.colors[1], (std::array<std::uint8_t, 3>{0x20, 0x90, 0xa0}));
  // No colour field: no colours.
  EXPECT_FALSE(parse_pcd(pcd_header("x y z", "4 4 4", "F F F", 1, 1, "ascii") + "1 2 3\n", "c.pcd").has_colors());
}

TEST(PlyColours, ReadAsBytesFromIntegersOrUnitFloats) {
  // uchar red, green, blue as MeshLab writes them.
  const PointCloud a = parse_ply(
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"
      "0 0 0 255 128 0\n1 1 1 10 20 30\n",
      "rgb.ply");
  ASSERT_TRUE(a.has_colors());
  EXPECT_EQ(a.colors[0], (std::array<std::uint8_t, 3>{255, 128, 0}));
  EXPECT_EQ(a.colors[1], (std::array<std::uint8_t, 3>{10, 20, 30}));
  // Float channels in 0-1 (diffuse_*), out-of-range values clamped.
  const PointCloud b = parse_ply(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
      "property float diffuse_red\nproperty float diffuse_green\nproperty float diffuse_blue\nend_header\n"
      "0 0 0 1.0 0.5 7\n",
      "float.ply");
  ASSERT_TRUE(b.has_colors());
  EXPECT_EQ(b.colors[0], (std::array<std::uint8_t, 3>{255, 128, 255}));
  // One channel alone is no colour.
  const PointCloud c = parse_ply(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nend_header\n0 0 0 9\n",
      "red.ply");
  EXPECT_FALSE(c.has_colors());
}
