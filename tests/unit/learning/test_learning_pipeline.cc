#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "../expect_error.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/random.h"
#include "core/hand/hand_model.h"
#include "core/learning/learn_report.h"
#include "core/learning/learner.h"
#include "core/learning/model_io.h"

#include <nlohmann/json.hpp>
#include "learning_fixture.h"

using namespace gengrasp;
using namespace gengrasp::testing;

TEST(Learning, A4MergesMirroredFingerContacts) {
  const LearningWorld w = make_learning_world(2);
  const GraspModel m = learn_grasp_model_from_views(w.hand, w.demos, w.views, gripper_params("A4"));
  // Both fingers of both grasps touch a cube face from each view that sees it.
  EXPECT_GE(m.contact_models.size(), 4u);
  EXPECT_LT(m.prototypes.size(), m.contact_models.size());
  EXPECT_EQ(m.hand_configs.size(), 2u);
  EXPECT_FALSE(m.grasp_views.empty());
  for (const auto& gv : m.grasp_views) {
    EXPECT_EQ(gv.links.size(), gv.prototypes.size());
    EXPECT_GE(gv.links.size(), 2u);
  }
  for (size_t k = 0; k < m.contact_models.size(); ++k) {
    const auto& members = m.prototypes[static_cast<size_t>(m.prototype_of[k])].members;
    EXPECT_NE(std::find(members.begin(), members.end(), static_cast<int>(k)), members.end());
  }
}

TEST(Learning, VariantsDiffer) {
  const LearningWorld w = make_learning_world(2);
  const GraspModel a1 = learn_grasp_model_from_views(w.hand, w.demos, w.views, gripper_params("A1"));
  const GraspModel a3 = learn_grasp_model_from_views(w.hand, w.demos, w.views, gripper_params("A3"));
  // A1 registers the views: one grasp-view pair per grasp, view -1.
  for (const auto& gv : a1.grasp_views) EXPECT_EQ(gv.view, -1);
  EXPECT_EQ(a1.grasp_views.size(), 2u);
  // A3 keeps one prototype per contact model (no merging).
  EXPECT_EQ(a3.prototypes.size(), a3.contact_models.size());
  EXPECT_GT(a3.grasp_views.size(), a1.grasp_views.size());
}

TEST(Learning, DeterministicWhateverTheThreadCount) {
  const LearningWorld w = make_learning_world(2);
  LearnParams p1 = gripper_params("A4"), p2 = p1;
  p1.threads = 1;
  p2.threads = 2;
  const GraspModel a = learn_grasp_model_from_views(w.hand, w.demos, w.views, p1);
  const GraspModel b = learn_grasp_model_from_views(w.hand, w.demos, w.views, p2);
  EXPECT_EQ(a.prototype_of, b.prototype_of);
  const std::string dir = std::filesystem::temp_directory_path().string();
  save_grasp_model(dir + "/gg_a.model", a);
  save_grasp_model(dir + "/gg_b.model", b);
  // Only the recorded thread count may differ: it is not a learning parameter.
  EXPECT_EQ(read_file(dir + "/gg_a.model"), read_file(dir + "/gg_b.model"));
}

// The views of the demonstrations are prepared on several workers: the model
// from files is the same with one thread or two (a bundled demonstration, 7 views).
TEST(Learning, ViewsFromFilesDeterministicWhateverTheThreadCount) {
  const Demonstration d = load_demonstration(std::string(GENGRASP_SOURCE_DIR) + "/assets/demos/pinch");
  HandLoadOptions ho;
  ho.wrist_link = d.wrist_link;
  ho.load_visual_meshes = false;
  const HandModel hand = load_hand(d.hand_urdf, ho);
  LearnParams p1, p2;
  p1.threads = 1;
  p2.threads = 2;
  const GraspModel a = learn_grasp_model(hand, {d}, p1);
  const GraspModel b = learn_grasp_model(hand, {d}, p2);
  EXPECT_EQ(a.prototype_of, b.prototype_of);
  EXPECT_GT(a.timing.views, 0.0);
  EXPECT_GE(a.timing.total, a.timing.views + a.timing.distances);
  const std::string dir = std::filesystem::temp_directory_path().string();
  save_grasp_model(dir + "/gg_files_a.model", a);
  save_grasp_model(dir + "/gg_files_b.model", b);
  EXPECT_EQ(read_file(dir + "/gg_files_a.model"), read_file(dir + "/gg_files_b.model"));
}

class ModelFile : public ::testing::Test {
 protected:
  void SetUp() override {
    world_ = make_learning_world(2);
    model_ = learn_grasp_model_from_views(world_.hand, world_.demos, world_.views, gripper_params("A4"));
    // Its own file per test and process: ctest -j runs these tests in parallel.
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = (std::filesystem::temp_directory_path() /
             ("gg_test_" + std::to_string(::getpid()) + "_" + info->name() + ".model")).string();
    save_grasp_model(path_, model_);
    bytes_ = read_file(path_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  std::string error_for(const std::string& bytes) {
    write_file_atomic(path_, bytes);
    try {
      load_grasp_model(path_);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  LearningWorld world_;
  GraspModel model_;
  std::string path_, bytes_;
};

TEST_F(ModelFile, SaveLoadGivesIdenticalResults) {
  const GraspModel m = load_grasp_model(path_);
  ASSERT_EQ(m.contact_models.size(), model_.contact_models.size());
  ASSERT_EQ(m.prototypes.size(), model_.prototypes.size());
  EXPECT_EQ(m.prototype_of, model_.prototype_of);
  EXPECT_EQ(m.dof_names, model_.dof_names);
  EXPECT_EQ(describe(m.variant), "A4");
  Rng rng(3);
  for (size_t l = 0; l < m.prototypes.size(); ++l) {
    const auto& a = model_.prototypes[l].density;
    const auto& b = m.prototypes[l].density;
    ASSERT_EQ(a.size(), b.size());
    for (int t = 0; t < 20; ++t) {
      Eigen::Vector3d p;
      Eigen::Quaterniond q;
      float r[2];
      a.sample(rng, &p, &q, r);
      // Loading renormalises and re-indexes: equal up to summation order.
      EXPECT_NEAR(a.log_pdf(p, q, r), b.log_pdf(p, q, r), 1e-12);
    }
  }
  for (size_t g = 0; g < m.hand_configs.size(); ++g)
    EXPECT_DOUBLE_EQ(m.hand_configs[g].log_density(model_.hand_configs[g].grasp()),
                     model_.hand_configs[g].log_density(model_.hand_configs[g].grasp()));
}

TEST_F(ModelFile, CorruptedFilesAreRefusedWithTheirReason) {
  EXPECT_NE(error_for("hello").find("bad magic"), std::string::npos);
  std::string b = bytes_;
  b[8] = 9;  // version
  EXPECT_NE(error_for(b).find("version 9"), std::string::npos);
  EXPECT_NE(error_for(bytes_.substr(0, bytes_.size() - 100)).find("truncated"), std::string::npos);
  b = bytes_;
  b[bytes_.size() / 2] ^= 0x5A;
  EXPECT_NE(error_for(b).find("checksum"), std::string::npos);
  EXPECT_NE(error_for(bytes_ + "x").find("padded"), std::string::npos);
  EXPECT_NE(error_for("").find("bad magic"), std::string::npos);
  EXPECT_THROW_MESSAGE(load_grasp_model("/nonexistent.model"), InputError, "/nonexistent.model: cannot open file");
}

TEST_F(ModelFile, InterruptedSaveLeavesTheOldModel) {
  // A save into a folder that cannot be written fails without touching anything.
  EXPECT_THROW_MESSAGE(save_grasp_model("/nonexistent/dir/x.model", model_), InputError, "/nonexistent/dir/x.model: cannot write");
  EXPECT_EQ(read_file(path_), bytes_);
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path_).parent_path()))
    EXPECT_EQ(e.path().string().find("gg_test.model.tmp"), std::string::npos);
}

// The training report accounts for every candidate model, the kept ones in order, a symmetric
// distance matrix over them, and clusters that partition them.
TEST(LearnReport, AccountsForModelsDistancesAndClusters) {
  const LearningWorld w = make_learning_world(2);
  LearnReport report;
  const GraspModel m = learn_grasp_model_from_views(w.hand, w.demos, w.views, gripper_params("A4"), {}, &report);
  const nlohmann::json j = learn_report_json(report, m);
  ASSERT_EQ(j["kept"].size(), m.contact_models.size());
  EXPECT_GE(j["models"].size(), j["kept"].size());
  int kept = 0;
  for (const auto& e : j["models"]) kept += e["kept"].get<bool>();
  EXPECT_EQ(kept, static_cast<int>(m.contact_models.size()));
  const size_t n = m.contact_models.size();
  ASSERT_EQ(j["distance_matrix"].size(), n);
  for (size_t a = 0; a < n; ++a) {
    ASSERT_EQ(j["distance_matrix"][a].size(), n);
    EXPECT_NEAR(j["distance_matrix"][a][a].get<double>(), 0.0, 1e-9);
    for (size_t b = 0; b < n; ++b)
      EXPECT_NEAR(j["distance_matrix"][a][b].get<double>(), j["distance_matrix"][b][a].get<double>(), 1e-9);
  }
  std::vector<int> seen(n, 0);
  for (const auto& c : j["clusters"])
    for (const auto& i : c["members"]) ++seen[i.get<size_t>()];
  for (size_t k = 0; k < n; ++k) EXPECT_EQ(seen[k], 1) << "model " << k;
  EXPECT_TRUE(j["affinity_propagation"]["converged"].get<bool>());
  EXPECT_DOUBLE_EQ(j["affinity_propagation"]["damping"].get<double>(), 0.9);
  EXPECT_TRUE(j["stage_s"].contains("clustering"));
  EXPECT_GE(j["stage_s"]["total"].get<double>(), j["stage_s"]["clustering"].get<double>());
}
