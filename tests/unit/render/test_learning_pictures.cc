// Pictures of the project's objects (issue 9): a demonstration, a receptive
// field, cluster prototypes, a query density and ranked candidates, built from
// the learning tests' synthetic world (a two-finger gripper on a 6 cm cube)
// written to files and loaded back, then rendered headless and compared with
// screenshots/*.png.
//
// Refresh the goldens after an intended change of the pictures:
//   GENGRASP_UPDATE_GOLDENS=1 build-render2/tests/gengrasp_render_tests --gtest_filter='Pictures.*'
// (look at screenshots/picture_*.png before committing). On a mismatch the
// actual and diff images are written to render_snapshots/ of the working directory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <set>
#include <tuple>

#include "../expect_error.h"
#include "../golden_image.h"
#include "../learning/learning_fixture.h"
#include "core/cloud/cloud_io.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/inference/grasp_io.h"
#include "core/learning/model_io.h"
#include "render/builders/candidates_builder.h"
#include "render/builders/cluster_builder.h"
#include "render/builders/demo_builder.h"
#include "render/builders/query_builder.h"
#include "render/scene/primitives.h"
#include "render/text/bitmap_font.h"
#include "render/image/image_compare.h"
#include "render/image/png_io.h"
#include "render/osmesa/osmesa_renderer.h"

using namespace gengrasp;
using namespace gengrasp::render;
using namespace gengrasp::testing;
namespace fs = std::filesystem;

namespace {

// The synthetic world on disk: a demonstration folder, a model, a test view
// and a GRASPS.json, written once per test program.
struct Files {
  fs::path root;
  std::string demo_dir, model_path, test_cloud, grasps_json;
  GraspModel model;
};

std::string write_demo(const LearningWorld& w, const fs::path& root) {
  Demonstration d = w.demos[0];
  d.folder = (root / "cube-0").string();
  fs::create_directories(d.folder);
  const std::vector<Eigen::Vector3d> cameras = {{0.4, 0.3, 0.4}, {-0.4, -0.3, 0.4}};
  d.views.clear();
  for (std::size_t v = 0; v < cameras.size(); ++v) {
    const PointCloud c = cube_view(cameras[v]);
    const std::string path = (fs::path(d.folder) / ("view" + std::to_string(v) + ".pcd")).string();
    save_pcd(path, c);
    d.views.push_back({path, c.X_WC});
  }
  save_demonstration(d);
  return d.folder;
}

// Five candidates around the demonstrated grasp, ranked, as `plan` writes them.
std::string write_grasps(const LearningWorld& w, const fs::path& root, const std::string& cloud) {
  nlohmann::json cands = nlohmann::json::array();
  for (int r = 0; r < 5; ++r) {
    const double yaw = 0.35 * r;
    const Pose X_WH = make_pose(Eigen::Vector3d(0.01 * r, -0.005 * r, 0.07 + 0.012 * r),
                                Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
    cands.push_back({{"rank", r + 1},
                     {"log_likelihood", -3.5 - 2.25 * r},
                     {"wrist", pose_to_json(X_WH)},
                     {"joints", {{"ja", 0.01 - 0.002 * r}, {"jb", 0.01}}}});
  }
  const nlohmann::json j = {{"format", "gengrasp-grasps"},
                            {"version", 1},
                            {"candidates", cands},
                            {"hand", {{"urdf", w.hand.source_path()}}},
                            {"cloud", {{"path", cloud}, {"camera", pose_to_json(load_cloud(cloud).X_WC)}}}};
  const std::string path = (root / "GRASPS.json").string();
  write_file_atomic(path, j.dump(2));
  return path;
}

Files& files() {
  static Files f = [] {
    Files out;
    out.root = fs::temp_directory_path() / ("gg_render_pictures_" + std::to_string(::getpid()));
    fs::remove_all(out.root);
    fs::create_directories(out.root);
    const LearningWorld w = make_learning_world(2);
    out.demo_dir = write_demo(w, out.root);
    out.model_path = (out.root / "model.ggm").string();
    save_grasp_model(out.model_path, learn_grasp_model_from_views(w.hand, w.demos, w.views, gripper_params("A4")));
    out.model = load_grasp_model(out.model_path);
    out.test_cloud = (out.root / "test_view.pcd").string();
    save_pcd(out.test_cloud, cube_on_table_view({0.4, 0.3, 0.4}));
    out.grasps_json = write_grasps(w, out.root, out.test_cloud);
    return out;
  }();
  return f;
}

using gengrasp::testing::expect_matches_golden;
using gengrasp::testing::render_picture;

std::size_t count_points(const Node& node) {
  std::size_t n = 0;
  for (const Geometry& g : node.geometry)
    if (const auto* p = std::get_if<PointSet>(&g)) n += p->positions.size();
  return n;
}

std::set<std::string> legend_texts(const Picture& pic) {
  std::set<std::string> out;
  for (const LegendLine& l : pic.legend) out.insert(l.text);
  return out;
}

}  // namespace

TEST(Pictures, DemoShowsContactsColouredByLink) {
  const DemoInputs in = load_demo_inputs(files().demo_dir, 0);
  const Picture pic = make_demo_picture(in);
  const Node* contacts = pic.scene.root.find("contacts");
  ASSERT_NE(contacts, nullptr);
  ASSERT_GT(count_points(*contacts), 50u);
  // Both fingers touch the cube: their points carry their own, distinct colours.
  const auto& ps = std::get<PointSet>(contacts->geometry[0]);
  std::set<std::tuple<float, float, float>> colours;
  for (const Color& c : ps.colors) colours.insert({c.r, c.g, c.b});
  EXPECT_GE(colours.size(), 2u);
  EXPECT_TRUE(colours.count({link_color(1).r, link_color(1).g, link_color(1).b}));
  EXPECT_TRUE(colours.count({link_color(2).r, link_color(2).g, link_color(2).b}));
  ASSERT_NE(pic.scene.root.find("gripper/finger_a"), nullptr);
  expect_matches_golden(render_picture(pic, 480, 360), "picture_demo");
}

TEST(Pictures, DemoInputErrorsNameTheOption) {
  EXPECT_THROW_MESSAGE(load_demo_inputs(files().demo_dir, 5), InputError, "5 is not a view of");
  const DemoInputs in = load_demo_inputs(files().demo_dir, 1);
  try {
    make_receptive_field_picture(in, "thumb");
    FAIL() << "no error for an unknown link";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("finger_a"), std::string::npos) << e.what();
  }
}

TEST(Pictures, ReceptiveFieldColoursPointsByWeight) {
  const DemoInputs in = load_demo_inputs(files().demo_dir, 0);
  const Picture pic = make_receptive_field_picture(in, "finger_a");
  const Node* field = pic.scene.root.find("field");
  ASSERT_NE(field, nullptr);
  const std::size_t n = count_points(*field);
  EXPECT_GT(n, 20u);
  // The points in the field are exactly those with F_i > 0.
  const std::vector<double> w = field_weights(in.hand, in.ws, in.hand.link_index("finger_a"), in.cloud, {});
  EXPECT_EQ(n, static_cast<std::size_t>(std::count_if(w.begin(), w.end(), [](double x) { return x > 0; })));
  ASSERT_NE(pic.scene.root.find("finger_a"), nullptr);
  expect_matches_golden(render_picture(pic, 480, 360), "picture_receptive_field");
}

TEST(Pictures, ClustersOnePanelPerPrototype) {
  const GraspModel& model = files().model;
  ASSERT_GT(model.prototypes.size(), 1u);
  const HandModel hand = load_hand(gripper_urdf_path());
  const Picture pic = make_clusters_picture(model, &hand);
  for (std::size_t l = 0; l < model.prototypes.size(); ++l) {
    const Node* cell = pic.scene.root.find("cluster_" + std::to_string(l));
    ASSERT_NE(cell, nullptr) << l;
    const Node* ex = cell->find("content/exemplar");
    ASSERT_NE(ex, nullptr);
    const int e = model.prototypes[l].exemplar;
    EXPECT_EQ(count_points(*ex), model.contact_models[static_cast<std::size_t>(e)].patch.size());
    EXPECT_EQ(std::get<PointSet>(ex->geometry[0]).color, colors::kBlack);
  }
  const Picture one = make_clusters_picture(model, &hand, {1});
  EXPECT_EQ(one.scene.root.find("cluster_0"), nullptr);
  EXPECT_NE(one.scene.root.find("cluster_1"), nullptr);
  EXPECT_THROW_MESSAGE(make_clusters_picture(model, &hand, {99}), InputError, "99 is not a cluster of the model");
  expect_matches_golden(render_picture(pic, 640, 480), "picture_clusters");
}

// At the default size (960 x 720) with as many clusters as the study's ten-demonstration model
// (34), no two panels' label lines overlap and every panel is in the image.
TEST(Pictures, ClusterLabelsDoNotOverlapAtTheDefaultSize) {
  GraspModel model = files().model;
  const std::vector<ContactPrototype> some = model.prototypes;
  while (model.prototypes.size() < 34) model.prototypes.push_back(some[model.prototypes.size() % some.size()]);
  const HandModel hand = load_hand(gripper_urdf_path());
  const Picture pic = make_clusters_picture(model, &hand);
  const Camera cam = frame_picture(pic, 960, 720);
  struct Box { double x0, x1, y0, y1; };
  std::vector<Box> boxes;
  for (std::size_t l = 0; l < model.prototypes.size(); ++l) {
    const Node* cell = pic.scene.root.find("cluster_" + std::to_string(l));
    ASSERT_NE(cell, nullptr);
    const Node* label = cell->find("label");
    ASSERT_NE(label, nullptr);
    for (const Geometry& g : label->geometry) {
      const TextLabel& t = std::get<TextLabel>(g);
      const Eigen::Vector3d px = project_to_pixel(cam, cell->X_PN * t.position);
      const double w = text_width(t.text) * text_scale(t.pixel_height), h = t.pixel_height;
      const double y = px.y() - t.offset_y;  // offsets are upwards
      boxes.push_back({px.x() - w / 2, px.x() + w / 2, y - h, y});
      EXPECT_GE(boxes.back().x0, 0.0) << t.text;
      EXPECT_LE(boxes.back().x1, 960.0) << t.text;
      EXPECT_LE(boxes.back().y1, 720.0) << t.text;
      EXPECT_GE(boxes.back().y0, 16.0 + 22.0 * pic.legend.size()) << t.text << ": under the legend's band";
    }
  }
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const bool apart = boxes[i].x1 <= boxes[j].x0 || boxes[j].x1 <= boxes[i].x0 || boxes[i].y1 <= boxes[j].y0 ||
                         boxes[j].y1 <= boxes[i].y0;
      EXPECT_TRUE(apart) << "labels " << i << " and " << j << " overlap";
    }
}

// Every link of a hand with up to 27 links has a colour of its own.
TEST(Pictures, LinkColoursAreDistinct) {
  std::set<std::tuple<float, float, float>> seen;
  for (int l = 0; l < 27; ++l) {
    const Color c = link_color(l);
    seen.insert({c.r, c.g, c.b});
    EXPECT_NE(c, kCloudGrey);
  }
  EXPECT_EQ(seen.size(), 27u);
}

// A legend too tall for a band over the scene but narrow takes a column on the left: the scene
// is drawn right of it; a wide one keeps the band over the top.
TEST(Pictures, ATallNarrowLegendTakesAColumn) {
  Picture pic;
  pic.scene.root.add_child(Node("box")).add(make_box(Eigen::Vector3d(0.1, 0.1, 0.1), colors::kRed));
  for (int i = 0; i < 14; ++i) pic.legend.push_back({"link_" + std::to_string(i) + ": 12 points"});
  const Camera side = frame_picture(pic, 640, 480);
  EXPECT_GT(project_to_pixel(side, Eigen::Vector3d::Zero()).x(), 0.6 * 640);
  for (LegendLine& l : pic.legend) l.text += " and a much longer explanation";
  const Camera band = frame_picture(pic, 640, 480);
  EXPECT_NEAR(project_to_pixel(band, Eigen::Vector3d::Zero()).x(), 320.0, 2.0);
}

TEST(Pictures, QueryDensityKernelsAsArrows) {
  const GraspModel& model = files().model;
  const HandModel hand = load_hand(gripper_urdf_path());
  PlanParams p = query_picture_params();
  p.query.kernels = 300;
  const PointCloud view = load_cloud(files().test_cloud);
  const std::vector<QueryDensity> qds = compute_query_densities(model, view, p);
  ASSERT_EQ(qds.size(), model.prototypes.size());
  const int link = hand.link_index("finger_a");
  const int l = query_prototype(model, link, -1, qds);
  ASSERT_GE(l, 0);
  ASSERT_FALSE(qds[static_cast<std::size_t>(l)].empty());
  EXPECT_THROW_MESSAGE(query_prototype(model, link, 999, qds), InputError, "999 is not a grasp view");
  const Picture pic = make_query_picture(model, hand, link, view, qds[static_cast<std::size_t>(l)], -1);
  const Node* kernels = pic.scene.root.find("kernels");
  ASSERT_NE(kernels, nullptr);
  EXPECT_EQ(kernels->geometry.size(), qds[static_cast<std::size_t>(l)].density.size());
  EXPECT_NE(pic.scene.root.find("best_link"), nullptr);
  expect_matches_golden(render_picture(pic, 480, 360), "picture_query");
}

TEST(Pictures, CandidatesBestOpaqueOthersTranslucent) {
  const CandidateInputs in = load_candidate_inputs(files().grasps_json);
  ASSERT_EQ(in.candidates.size(), 5u);
  CandidateStyle style;
  style.count = 3;
  const Picture pic = make_candidates_picture(in, style);
  ASSERT_NE(pic.scene.root.find("candidate_1"), nullptr);
  ASSERT_NE(pic.scene.root.find("candidate_4"), nullptr);
  EXPECT_EQ(pic.scene.root.find("candidate_5"), nullptr);
  auto opacity = [&](const std::string& path) {
    const Node* n = pic.scene.root.find(path);
    return n ? std::get<render::DisplayMesh>(n->geometry.at(0)).opacity : -1.0f;
  };
  EXPECT_EQ(opacity("candidate_1/gripper/palm"), 1.0f);
  EXPECT_LT(opacity("candidate_2/gripper/palm"), 0.5f);
  EXPECT_TRUE(legend_texts(pic).count("#1  log L = -3.50  (best, opaque)"));
  expect_matches_golden(render_picture(make_candidates_picture(in), 480, 360), "picture_candidates");
}

TEST(Pictures, CandidatesFileErrorsNameTheFile) {
  const std::string bad = (files().root / "bad.json").string();
  write_file_atomic(bad, "{\"format\": \"something-else\"}");
  try {
    load_candidate_inputs(bad);
    FAIL() << "no error for a file of another format";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
  }
}

TEST(Pictures, SameInputsSamePixels) {
  const DemoInputs in = load_demo_inputs(files().demo_dir, 0);
  const Image a = render_picture(make_demo_picture(in), 200, 150);
  const Image b = render_picture(make_demo_picture(load_demo_inputs(files().demo_dir, 0)), 200, 150);
  EXPECT_TRUE(a == b);
}

TEST(Pictures, CandidatesDrawTheTableAndWhatStandsOnIt) {
  // Issue 17: with GRASPS.json's table, the picture shows the plane, its points and the points
  // above it (the object cluster) in their own colours, and says so in the legend.
  CandidateInputs in = load_candidate_inputs(files().grasps_json);
  EXPECT_EQ(make_candidates_picture(in).scene.root.find("table"), nullptr);  // none recorded
  double lowest = INFINITY;
  for (const auto& p : in.cloud.points)
    if (p.allFinite()) lowest = std::min(lowest, static_cast<double>(p.z()));
  in.table_plane = Eigen::Vector4d(0, 0, 1, -lowest);  // z = the lowest point: some points on it
  in.table_source = "given";
  const Picture pic = make_candidates_picture(in);
  ASSERT_NE(pic.scene.root.find("table"), nullptr);
  const Node* cloud = pic.scene.root.find("cloud");
  ASSERT_NE(cloud, nullptr);
  const auto& points = std::get<render::PointSet>(cloud->geometry.at(0));
  std::set<std::tuple<float, float, float>> colours;
  for (const auto& c : points.colors) colours.insert({c.r, c.g, c.b});
  EXPECT_GT(colours.size(), 2u);  // table tan, the object shaded blue
  EXPECT_TRUE(legend_texts(pic).count("table (given)"));
  EXPECT_EQ(pic.fit.up, Eigen::Vector3d::UnitZ());
  CandidateStyle plain;
  plain.draw_table = false;
  EXPECT_EQ(make_candidates_picture(in, plain).scene.root.find("table"), nullptr);
}
