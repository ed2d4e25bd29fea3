#include <gtest/gtest.h>

#include <set>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../expect_error.h"
#include "../mujoco_warning_check.h"
#include "core/cloud/view_prep.h"
#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "core/inference/plan_params.h"
#include "hardware/camera/sim_capture.h"
#include "hardware/experiment/failure_class.h"
#include "hardware/motion/grasp.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/grasp_trial.h"
#include "hardware/sim/trial/physics_check.h"
#include "hardware/sim/trial/settle.h"
#include "hardware/sim/trial/view_proxy.h"
#include "sim_test_util.h"

using namespace gengrasp;
using namespace gengrasp::sim;

namespace {

const HandModel& five_finger() {
  static const HandModel hand = load_hand(test::source_dir() + "/assets/hands/five_finger/five_finger.urdf");
  return hand;
}

// A book-like box (2.5 x 5 x 14 cm, 0.2 kg) standing at the origin, and a
// power grasp that clamps it between the palm and the four curled fingers:
// palm 5 mm from its -x face, hand +x (palm normal) = world +x, hand +y
// (thumb side) = world +z, hand +z (fingers) = world -y; approached 10 cm
// along the palm normal. `shift_x` moves the whole grasp along world x.
Scene box_scene() {
  return parse_scene(R"({"object": {"procedural": "box", "params": {"size_x": 0.025, "size_y": 0.05, "size_z": 0.14},
                         "mass": 0.2}})",
                     "box.json", "/tmp");
}

std::string box_grasp_json(double shift_x) {
  const double x = -0.04 + shift_x;
  char text[1024];
  std::snprintf(text, sizeof text, R"({"hand": "five_finger",
    "wrist_path": [{"p": [%f, 0.10, 0.07], "q": [0.70710678, 0.70710678, 0, 0]},
                   {"p": [%f, 0.10, 0.07], "q": [0.70710678, 0.70710678, 0, 0]}],
    "pregrasp": {},
    "grasp": {"index_mcp": 0.5, "index_pip": 0.45, "middle_mcp": 0.5, "middle_pip": 0.45,
              "ring_mcp": 0.5, "ring_pip": 0.45, "little_mcp": 0.5, "little_pip": 0.45}})",
                x - 0.10, x);
  return text;
}

struct Fixture {
  Scene scene = box_scene();
  ObjectModel object = build_object(scene.object);
  SettledObject settled = settle_object(scene, object);
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

}  // namespace

TEST(Grasp, HandOrientationOfTheTestGrasp) {
  // q = (cos 45, sin 45, 0, 0), 90 degrees about x: hand x = world +x, hand y = world +z, hand z = world -y.
  const motion::Grasp g = motion::parse_grasp(box_grasp_json(0), "g.json", five_finger());
  const Eigen::Matrix3d R = g.wrist_path[0].rotation();
  EXPECT_NEAR((R.col(0) - Eigen::Vector3d::UnitX()).norm(), 0, 1e-9);
  EXPECT_NEAR((R.col(1) - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-9);
  EXPECT_NEAR((R.col(2) + Eigen::Vector3d::UnitY()).norm(), 0, 1e-9);
  // Default squeeze: Eq. 25 continued 2 past the grasp (from the relaxed hand), within the limits.
  const int mcp = five_finger().dof_index("index_mcp");
  EXPECT_NEAR(g.squeeze[mcp], 0.5 + 2.0 * (0.5 - 0.0), 1e-9);
  EXPECT_NEAR(g.squeeze[five_finger().dof_index("thumb_mcp")], 0.0, 1e-9);
  EXPECT_EQ(g.squeeze, squeeze_configuration(five_finger(), g.grasp, g.pregrasp - g.grasp, -motion::kHandWrittenSqueezeFactor));
  EXPECT_EQ(ExpertParams{}.squeeze_gamma, kDefaultSqueezeGamma);
}

TEST(Grasp, BadGraspsAreInputErrors) {
  const HandModel& hand = five_finger();
  EXPECT_THROW_MESSAGE(motion::parse_grasp(R"({"hand": "allegro", "wrist_path": [{"p": [0,0,0]}], "grasp": {}})", "g", hand),
                       InputError, "allegro");
  EXPECT_THROW_MESSAGE(motion::parse_grasp(R"({"wrist_path": [{"p": [0,0,0]}], "grasp": {"joint_0.0": 0.1}})", "g", hand),
                       InputError, "joint_0.0");
  EXPECT_THROW_MESSAGE(motion::parse_grasp(R"({"wrist_path": [], "grasp": {}})", "g", hand), InputError, "wrist_path");
  EXPECT_THROW_MESSAGE(motion::parse_grasp(R"({"wrist_path": [{"p": [0,0,0]}], "grasp": [0.1, 0.2]})", "g", hand), InputError,
                       "has 2 joint values");
  EXPECT_THROW_MESSAGE(motion::parse_grasp(R"({"wrist_path": [{"p": [0,0,0]}], "grasp": {"index_mcp": 3.0}})", "g", hand),
                       InputError, "joint 'index_mcp' = 3 is far outside its limits");
  EXPECT_THROW_MESSAGE(motion::load_grasp("/nonexistent/g.json", hand), InputError, "/nonexistent/g.json");
  // A GRASPS.json is held to the rules every reader of it applies (read_grasps_file).
  const std::string path = (std::filesystem::temp_directory_path() / "gengrasp_test_grasps_v2.json").string();
  for (const auto& [text, says] : std::vector<std::pair<std::string, std::string>>{
           {R"({"format": "gengrasp-grasps", "version": 2, "candidates": []})", "a version other than 1"},
           {R"({"candidates": []})", "is not a GRASPS.json"},
           {R"({"format": "gengrasp-grasps", "version": 1, "candidates": [{"rank": "1"}]})", "has no candidate of rank 1"}}) {
    std::ofstream(path) << text;
    EXPECT_THROW_MESSAGE(motion::load_grasp(path, hand), InputError, says);
  }
  std::filesystem::remove(path);
}

TEST(Trial, PowerGraspLiftsTheBoxAndSurvivesThePushes) {
  Fixture& f = fixture();
  const motion::Grasp g = motion::parse_grasp(box_grasp_json(0), "g.json", five_finger());
  const auto t0 = std::chrono::steady_clock::now();
  const TrialOutcome o = run_trial(f.scene, f.object, f.settled, five_finger(), g, 1);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("trial_wall_s", std::to_string(secs));
  SCOPED_TRACE(outcome_json(o).dump(1));
  EXPECT_TRUE(o.lift_success);
  EXPECT_TRUE(o.robust_success);
  EXPECT_GT(o.object_rise_m, 0.15);
  EXPECT_LT(o.object_tilt_deg, 20.0);  // lifted upright, not tipped
  EXPECT_FALSE(o.tipped_over);
  EXPECT_LT(o.initial_penetration_m, 1e-3);
  EXPECT_FALSE(o.hand_table_contact);
  EXPECT_FALSE(o.links_in_contact.empty());
  EXPECT_GT(o.links_in_contact.size(), 2u);  // the palm and several fingers
  EXPECT_LT(o.push_displacement_m, 0.02);
  EXPECT_NEAR(o.simulated_time_s, 0.2 + 0.667 + 0.4 + 0.6 + 0.3 + 2 + 1 + 6, 0.01);  // open reach: + 0.4 s shaping
  EXPECT_TRUE(o.warnings.empty());
  // The motion is recorded every 0.1 s, phase by phase.
  ASSERT_GT(o.trace.size(), 100u);
  EXPECT_EQ(o.trace.front().phase, "pregrasp");
  EXPECT_EQ(o.trace.back().phase, "push-z");
}

TEST(Trial, PowerGraspHoldsWhenTheBoxIsPerturbed) {
  // Seeded perturbations of the box's pose (5 mm, about 3 degrees): still lifted.
  Fixture& f = fixture();
  const motion::Grasp g = motion::parse_grasp(box_grasp_json(0), "g.json", five_finger());
  TrialParams p;
  p.pose_jitter = 0.005;
  p.pushes = false;
  for (std::uint64_t seed : {1, 2}) {
    const TrialOutcome o = run_trial(f.scene, f.object, f.settled, five_finger(), g, seed, p);
    EXPECT_TRUE(o.lift_success) << "seed " << seed;
  }
}

TEST(Trial, SameGraspTenCentimetresAwayFails) {
  // Backed off 10 cm along the palm normal: the fingers close on air.
  Fixture& f = fixture();
  const motion::Grasp g = motion::parse_grasp(box_grasp_json(-0.10), "g.json", five_finger());
  const std::uint64_t printed = printed_mujoco_warnings();
  const TrialOutcome o = run_trial(f.scene, f.object, f.settled, five_finger(), g, 1);
  // What MuJoCo warned of is printed (and counted, for the tests' warning check) and in the outcome.
  EXPECT_EQ(printed_mujoco_warnings() > printed, !o.warnings.empty());
  EXPECT_FALSE(o.lift_success);
  EXPECT_FALSE(o.robust_success);
  EXPECT_TRUE(o.links_in_contact.empty());
  EXPECT_LT(o.object_rise_m, 0.01);
  // The pushes on the untouched box blow MuJoCo up at the 4 ms step (bad qacc, after which it
  // resets the state): the trial is run again from the start at 2 ms, which holds.
  ASSERT_FALSE(o.warnings.empty());
  EXPECT_NE(o.warnings.front().find("blew up at timestep 0.004 s"), std::string::npos) << o.warnings.front();
  EXPECT_DOUBLE_EQ(o.timestep_s, 0.002);
  EXPECT_FALSE(o.unstable);
  EXPECT_EQ(outcome_json(o)["timestep_s"].get<double>(), 0.002);
  // Without reruns the blown-up trial is flagged: its outcome means nothing.
  TrialParams once;
  once.unstable_retries = 0;
  const TrialOutcome blown = run_trial(f.scene, f.object, f.settled, five_finger(), g, 1, once);
  EXPECT_TRUE(blown.unstable);
  EXPECT_DOUBLE_EQ(blown.timestep_s, 0.004);
  EXPECT_EQ(failure_class(blown), "simulation unstable");
}

TEST(Trial, SameSeedSameOutcome) {
  Fixture& f = fixture();
  const motion::Grasp g = motion::parse_grasp(box_grasp_json(0), "g.json", five_finger());
  TrialParams p;
  p.pushes = false;
  const TrialOutcome a = run_trial(f.scene, f.object, f.settled, five_finger(), g, 3, p);
  const TrialOutcome b = run_trial(f.scene, f.object, f.settled, five_finger(), g, 3, p);
  EXPECT_EQ(outcome_json(a).dump(), outcome_json(b).dump());
}

TEST(Trial, AllegroHandBuildsAndRuns) {
  // Meshes become hull geoms; its URDF's unbalanced inertias are balanced and reported.
  const std::string urdf = test::shared_dir() + "/assets/hands/allegro_right/allegro_hand_right.urdf";
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "no ../shared Allegro hand";
  const HandModel allegro = load_hand(urdf);
  const motion::Grasp g = motion::parse_grasp(R"({"wrist_path": [{"p": [-0.3, 0.0, 0.2]}], "grasp": {}})", "g.json", allegro);
  TrialParams p;
  p.pushes = false;
  Fixture& f = fixture();
  const TrialOutcome o = run_trial(f.scene, f.object, f.settled, allegro, g, 0, p);
  EXPECT_FALSE(o.lift_success);
  EXPECT_LT(o.wrist_error_m, 0.01);
  bool balanced = false;
  for (const auto& w : o.warnings) balanced = balanced || w.find("link_1.0") != std::string::npos;
  EXPECT_TRUE(balanced);
}

TEST(Trial, RecordsTheHandAndObjectAtItsMomentsForTrialJson) {
  Fixture& f = fixture();
  const motion::Grasp g = motion::parse_grasp(box_grasp_json(0), "g.json", five_finger());
  TrialParams p;
  p.pushes = false;
  p.record_snapshots = true;
  const TrialOutcome o = run_trial(f.scene, f.object, f.settled, five_finger(), g, 1, p);
  ASSERT_EQ(o.snapshots.size(), 4u);  // no pushes: no "pushed"
  const char* moments[] = {"pregrasp", "grasp", "closed", "lifted"};
  for (int i = 0; i < 4; ++i) {
    const TrialSnapshot& s = o.snapshots[static_cast<std::size_t>(i)];
    EXPECT_EQ(s.moment, moments[i]);
    ASSERT_EQ(static_cast<int>(s.links.size()), five_finger().num_links());
    // The wrist link's pose is the wrist's.
    const auto& wrist = s.links[static_cast<std::size_t>(five_finger().wrist_link())];
    EXPECT_EQ(wrist.first, five_finger().link(five_finger().wrist_link()).name);
    EXPECT_TRUE(wrist.second.isApprox(s.X_WH, 1e-9));
    if (i > 0) {
      EXPECT_GT(s.time, o.snapshots[static_cast<std::size_t>(i - 1)].time);
    }
  }
  EXPECT_TRUE(o.snapshots[0].X_WO.isApprox(f.settled.X_WO, 1e-6));  // placed, not yet moved
  EXPECT_GT(o.snapshots[3].X_WO.translation().z() - o.snapshots[0].X_WO.translation().z(), 0.15);  // lifted
  EXPECT_GT(o.snapshots[2].hand_object_contacts, 0);
  // Without recording there are none (the default keeps outputs as they were).
  EXPECT_TRUE(run_trial(f.scene, f.object, f.settled, five_finger(), g, 1, TrialParams{}).snapshots.empty());

  // As TRIAL.json and back.
  const TrialRecord r = make_trial_record(o, f.scene, f.object, five_finger(), "hand.urdf");
  EXPECT_EQ(r.object_vertices.size(), f.object.visual.vertices.size());
  const TrialRecord back = parse_trial_record(trial_record_to_json(r).dump(), "t.json", "/data");
  EXPECT_EQ(back.hand_urdf, "/data/hand.urdf");
  EXPECT_EQ(back.hand_name, "five_finger");
  ASSERT_EQ(back.snapshots.size(), 4u);
  EXPECT_EQ(back.snapshots[3].moment, "lifted");
  EXPECT_TRUE(back.snapshots[3].X_WO.isApprox(o.snapshots[3].X_WO, 1e-6));
  EXPECT_EQ(back.object_faces, r.object_faces);
  EXPECT_NEAR(back.object_vertices[0].x(), r.object_vertices[0].x(), 1e-6);
  ASSERT_NE(find_snapshot(back, "closed"), nullptr);
  EXPECT_EQ(find_snapshot(back, "pushed"), nullptr);
}

// Frames for playback (`view trial`): every frame_period of simulated time, each phase named,
// and the contact forces the hand applies: while the object hangs still in the grip, they hold
// up its weight.
TEST(Trial, RecordsFramesWithTheContactForcesThatHoldTheObjectUp) {
  Fixture& f = fixture();
  const motion::Grasp g = motion::parse_grasp(box_grasp_json(0), "g.json", five_finger());
  TrialParams p;
  p.pushes = false;
  p.record_snapshots = true;
  p.frame_period = 0.05;
  const TrialOutcome o = run_trial(f.scene, f.object, f.settled, five_finger(), g, 1, p);
  ASSERT_TRUE(o.lift_success);
  ASSERT_GT(o.frames.size(), 50u);
  EXPECT_NEAR(o.frames.size() * 0.05, o.simulated_time_s, 0.1);
  std::set<std::string> phases;
  for (std::size_t i = 0; i < o.frames.size(); ++i) {
    phases.insert(o.frames[i].moment);
    // On the period's clock, to within a time step (4 ms).
    EXPECT_NEAR(o.frames[i].time, 0.05 * static_cast<double>(i), 0.0041) << i;
  }
  for (const char* phase : {"pregrasp", "reach", "hold"}) EXPECT_TRUE(phases.count(phase)) << phase;
  // While it hangs in the grip (the hold after the lift) the hand's forces on the object, averaged
  // over the frames, hold up its weight. (Each frame's are averaged over its period: instant by
  // instant MuJoCo's soft contacts chatter, by far less than a millimetre.)
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  int held = 0;
  for (const TrialSnapshot& s : o.frames) {
    if (s.moment != "hold") continue;
    ++held;
    for (const ContactForce& c : s.forces) total += c.f_W;
  }
  ASSERT_GE(held, 10);
  total /= held;
  const double weight = f.object.mass * 9.81;
  EXPECT_NEAR(total.z(), weight, 0.15 * weight);
  EXPECT_LT(total.head<2>().norm(), 0.25 * weight);
  // Frames go into TRIAL.json and back; without frame_period there are none.
  const TrialRecord back = parse_trial_record(
      trial_record_to_json(make_trial_record(o, f.scene, f.object, five_finger(), "hand.urdf")).dump(), "t.json", "/d");
  ASSERT_EQ(back.frames.size(), o.frames.size());
  EXPECT_EQ(back.frames.back().moment, o.frames.back().moment);
  EXPECT_EQ(back.frames[10].forces.size(), o.frames[10].forces.size());
  p.frame_period = 0.0;
  EXPECT_TRUE(run_trial(f.scene, f.object, f.settled, five_finger(), g, 1, p).frames.empty());
}

TEST(Trial, AMotionOfHoursIsRefusedNotRun) {
  // Issue 19: a joint at 2^31 rad, or a wrist path of kilometres, ran a trial until killed.
  const HandModel& hand = five_finger();
  EXPECT_THROW_MESSAGE(motion::parse_grasp(R"({"wrist_path": [{"p": [1e6, 0, 0]}], "grasp": {}})", "g", hand), InputError,
                       "m out");
  Fixture& f = fixture();
  motion::Grasp g = motion::parse_grasp(box_grasp_json(0), "g.json", hand);
  Pose far = g.wrist_path.front();
  far.translation().x() += 50.0;  // within the reader's bounds, but 50 m / 0.15 m/s of reach
  g.wrist_path.insert(g.wrist_path.begin(), far);
  try {
    run_trial(f.scene, f.object, f.settled, hand, g, 1);
    FAIL() << "ran a reach of minutes";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s of simulated time"), std::string::npos) << e.what();
  }
}

// The view's stand-in (view_proxy.h): the box as the default camera sees it.
namespace {

struct SeenBox {
  std::vector<Eigen::Vector3d> p_W;  // the object's points (above the table)
  Eigen::Vector4d table;             // the fitted plane
  Eigen::Vector3d camera;
};

const SeenBox& seen_box() {
  static const SeenBox s = [] {
    Fixture& f = fixture();
    const hardware::Capture cap = hardware::capture_view(f.scene, f.object, f.settled, 0);
    const PreparedView pv = prepare_view(cap.cloud);  // as the planner finds the object and the table
    SeenBox b;
    for (const Eigen::Vector3f& p : pv.object.points) b.p_W.push_back(p.cast<double>());
    b.table = pv.plane->coefficients;
    b.camera = cap.cloud.viewpoint();
    return b;
  }();
  return s;
}

}  // namespace

TEST(ViewProxy, IsBuiltFromTheViewAboveTheTableWithAGuessedBack) {
  const SeenBox& s = seen_box();
  ASSERT_GT(s.p_W.size(), 500u);
  EXPECT_GT(s.table[2], 0.99);  // the table, normal up
  ViewProxyParams patches;      // the stand-in of patches (a box's is its fitted box, below)
  patches.primitives = false;
  const ViewProxy proxy = make_view_proxy(s.p_W, s.table, s.camera, patches);
  EXPECT_GT(proxy.front_pieces, 4);
  EXPECT_GT(proxy.back_pieces, 4);
  EXPECT_EQ(proxy.object.pieces.size(), static_cast<std::size_t>(proxy.front_pieces + proxy.back_pieces));
  // The table frame: the table's top is z = 0; origin under the points.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : s.p_W) c += p;
  c /= static_cast<double>(s.p_W.size());
  const Eigen::Vector3d c_T = proxy.X_TW * c;
  EXPECT_NEAR(c_T.x(), 0, 1e-9);
  EXPECT_NEAR(c_T.y(), 0, 1e-9);
  EXPECT_NEAR(c_T.z(), c.z(), 0.005);  // the fitted table is within millimetres of z = 0
  for (const TriangleMesh& piece : proxy.object.pieces)
    for (const Eigen::Vector3d& v : piece.vertices) EXPECT_GT(v.z(), 0.0);
  // The box is 175 cm^3 (87 g at 500 kg/m^3; it weighs 200 g): the guess is its size's, within bounds.
  EXPECT_GT(proxy.object.mass, 0.05);
  EXPECT_LT(proxy.object.mass, 0.5);
  EXPECT_GT(proxy.object.inertia.trace(), 0.0);
  // Without the back: only what was seen.
  ViewProxyParams front_only = patches;
  front_only.back = false;
  EXPECT_EQ(make_view_proxy(s.p_W, s.table, s.camera, front_only).back_pieces, 0);
  // Too little to build on.
  EXPECT_THROW_MESSAGE(make_view_proxy({Eigen::Vector3d(0, 0, 0.05)}, Eigen::Vector4d(0, 0, 1, 0), s.camera), InputError,
                       "points");
}

// The book seen once (its front, side and top) is stood in for by its fitted box: one closed
// piece of the book's size, resting on the table.
TEST(ViewProxy, ABoxSeenOnceStandsInAsItsBox) {
  const SeenBox& s = seen_box();
  const ViewProxy proxy = make_view_proxy(s.p_W, s.table, s.camera);
  ASSERT_EQ(proxy.primitive.kind, PrimitiveFit::Kind::kBox);
  EXPECT_EQ(proxy.object.pieces.size(), 1u);
  Eigen::Vector3d sides = proxy.primitive.size;
  std::sort(sides.data(), sides.data() + 3);
  EXPECT_NEAR(sides[0], 0.025, 0.006);  // the book is 2.5 x 5 x 14 cm
  EXPECT_NEAR(sides[1], 0.05, 0.006);
  EXPECT_NEAR(sides[2], 0.14, 0.006);
  EXPECT_GT(proxy.primitive.inliers, 0.9);
  double lowest = INFINITY;
  for (const Eigen::Vector3d& v : proxy.object.pieces[0].vertices) lowest = std::min(lowest, v.z());
  EXPECT_NEAR(lowest, 0.0, 0.002);
}

// A ball seen once is stood in for by its fitted sphere (one smooth piece resting on the table,
// its mass the sphere's at the assumed density), not by facets of its seen half.
TEST(ViewProxy, ABallSeenOnceStandsInAsItsSphere) {
  const double r = 0.045, pi = 3.14159265358979323846;
  const Eigen::Vector3d c(0.3, 0.1, r), camera(0.9, -0.1, 0.5);
  std::vector<Eigen::Vector3d> p_W;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) {
      const double th = pi * (i + 0.5) / 60, ph = 2 * pi * (j + 0.5) / 60;
      const Eigen::Vector3d n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      const Eigen::Vector3d x = c + r * n;
      if (n.dot(camera - x) > 0 && x.z() > 0.01) p_W.push_back(x);
    }
  const Eigen::Vector4d table(0, 0, 1, 0);
  const ViewProxy proxy = make_view_proxy(p_W, table, camera);
  ASSERT_EQ(proxy.primitive.kind, PrimitiveFit::Kind::kSphere);
  ASSERT_EQ(proxy.object.pieces.size(), 1u);
  EXPECT_EQ(proxy.front_pieces, 1);
  EXPECT_EQ(proxy.back_pieces, 0);
  double z_lo = INFINITY, z_hi = -INFINITY;
  for (const Eigen::Vector3d& v : proxy.object.pieces[0].vertices) z_lo = std::min(z_lo, v.z()), z_hi = std::max(z_hi, v.z());
  EXPECT_NEAR(z_lo, 0.0, 0.001);
  EXPECT_NEAR(z_hi, 2 * r, 0.003);
  const ViewProxyParams defaults;
  EXPECT_NEAR(proxy.object.mass, defaults.density * 4.0 / 3.0 * pi * r * r * r, 0.01);
  // Without primitives: the patches of the seen half and its guessed back.
  ViewProxyParams patches;
  patches.primitives = false;
  const ViewProxy patched = make_view_proxy(p_W, table, camera, patches);
  EXPECT_EQ(patched.primitive.kind, PrimitiveFit::Kind::kNone);
  EXPECT_GT(patched.object.pieces.size(), 4u);
}

TEST(ViewProxy, AGraspThatHoldsTheBoxHoldsItsStandInAndOneThatMissesMissesIt) {
  const SeenBox& s = seen_box();
  const ViewProxy proxy = make_view_proxy(s.p_W, s.table, s.camera);
  TrialParams p;
  p.pushes = false;
  for (double shift : {0.0, -0.10}) {
    motion::Grasp g = motion::parse_grasp(box_grasp_json(shift), "g.json", five_finger());
    for (Pose& X : g.wrist_path) X = proxy.X_TW * X;
    const TrialOutcome o = run_trial(proxy.scene, proxy.object, proxy.settled, five_finger(), g, 1, p);
    SCOPED_TRACE("shift " + std::to_string(shift) + ": " + outcome_json(o).dump());
    EXPECT_EQ(o.lift_success, shift == 0.0);
  }
}

namespace {

// The box grasp (box_grasp_json) as a planner's candidate in the view's frame.
RankedGrasp ranked_box_grasp(double shift_x) {
  const motion::Grasp g = motion::parse_grasp(box_grasp_json(shift_x), "g.json", five_finger());
  RankedGrasp r;
  r.X_WH = g.wrist_path.back();
  r.q = g.grasp;
  r.trajectory = {{"pregrasp", g.wrist_path.front(), g.pregrasp},
                  {"grasp", g.wrist_path.back(), g.grasp},
                  {"squeeze", g.wrist_path.back(), g.squeeze}};
  return r;
}

PlanResult box_plan(const std::vector<double>& shifts) {
  const SeenBox& s = seen_box();
  PlanResult plan;
  for (const Eigen::Vector3d& p : s.p_W) plan.object.points.push_back(p.cast<float>());
  make_unorganised(plan.object);
  plan.table = PlaneFit{};
  plan.table->found = true;
  plan.table->coefficients = s.table;
  for (double x : shifts) plan.candidates.push_back(ranked_box_grasp(x));
  return plan;
}

}  // namespace

TEST(PhysicsCheck, ChoosesTheFirstCandidateThatHoldsOnTheStandIn) {
  PhysicsCheckParams p;
  p.candidates = 3;
  p.held_wanted = 1;  // the first that held (the default looks for two)
  TrialParams tp;
  // Rank 1 closes on air 10 cm short of the box; rank 2 is the power grasp that holds it.
  const PhysicsCheck c = physics_check(box_plan({-0.10, 0.0, 0.0}), five_finger(), seen_box().camera, tp, p, 1);
  EXPECT_EQ(c.chosen, 1);
  EXPECT_TRUE(c.held);
  ASSERT_EQ(c.outcomes.size(), 2u);  // it stops at the first that held
  EXPECT_FALSE(c.outcomes[0].lift_success);
  EXPECT_TRUE(c.outcomes[1].robust_success);
  EXPECT_GT(c.proxy_mass, 0.0);
  // try_all runs every one; off (candidates = 0) keeps rank 1 and runs nothing.
  p.try_all = true;
  EXPECT_EQ(physics_check(box_plan({-0.10, 0.0, 0.0}), five_finger(), seen_box().camera, tp, p, 1).outcomes.size(), 3u);
  p.candidates = 0;
  const PhysicsCheck off = physics_check(box_plan({-0.10, 0.0}), five_finger(), seen_box().camera, tp, p, 1);
  EXPECT_EQ(off.chosen, 0);
  EXPECT_TRUE(off.outcomes.empty());
  // None holds: rank 1 stays.
  p.candidates = 2;
  const PhysicsCheck none = physics_check(box_plan({-0.10, -0.12}), five_finger(), seen_box().camera, tp, p, 1);
  EXPECT_EQ(none.chosen, 0);
  EXPECT_FALSE(none.held);
  // Without a table there is no stand-in: rank 1, nothing tried.
  PlanResult no_table = box_plan({-0.10, 0.0});
  no_table.table.reset();
  EXPECT_TRUE(physics_check(no_table, five_finger(), seen_box().camera, tp, p, 1).outcomes.empty());
}

// By default it looks for two that hold and takes the one the pushes moved less there.
TEST(PhysicsCheck, OfTheFirstTwoThatHoldItChoosesTheOneThePushesMoveLeast) {
  PhysicsCheckParams p;
  p.candidates = 4;
  TrialParams tp;
  // Rank 1 misses; ranks 2-4 are the power grasp, half a centimetre either way for ranks 3 and 4:
  // ranks 2 and 4 hold, rank 4 moved less by the pushes.
  const PlanResult plan = box_plan({-0.10, 0.0, -0.005, 0.005});
  const PhysicsCheck c = physics_check(plan, five_finger(), seen_box().camera, tp, p, 1);
  ASSERT_EQ(c.outcomes.size(), 4u);
  ASSERT_TRUE(c.outcomes[1].robust_success && !c.outcomes[2].robust_success && c.outcomes[3].robust_success);
  ASSERT_LT(c.outcomes[3].push_displacement_m, c.outcomes[1].push_displacement_m);
  EXPECT_TRUE(c.held);
  EXPECT_EQ(c.chosen, 3);
  // With one wanted, the first that held.
  p.held_wanted = 1;
  EXPECT_EQ(physics_check(plan, five_finger(), seen_box().camera, tp, p, 1).chosen, 1);
}

TEST(PhysicsCheck, WhenNoneOfTheBestHoldsItTriesTheBestOfEachOtherDemonstration) {
  PhysicsCheckParams p;
  p.candidates = 2;
  p.other_demonstrations = 1;
  TrialParams tp;
  // Ranks 1-2 (demonstration "a") miss; rank 3 would hold but is "a" again, so it is passed
  // over for rank 4, the best of "b".
  PlanResult plan = box_plan({-0.10, -0.10, 0.0, 0.0});
  for (std::size_t i = 0; i < plan.candidates.size(); ++i) plan.candidates[i].demonstration = i < 3 ? "a" : "b";
  const PhysicsCheck c = physics_check(plan, five_finger(), seen_box().camera, tp, p, 1);
  EXPECT_TRUE(c.held);
  EXPECT_EQ(c.chosen, 3);
  EXPECT_EQ(c.tried, (std::vector<int>{0, 1, 3}));
  // With other_demonstrations = 0 (the default) nothing beyond the best two is tried.
  p.other_demonstrations = 0;
  const PhysicsCheck top = physics_check(plan, five_finger(), seen_box().camera, tp, p, 1);
  EXPECT_FALSE(top.held);
  EXPECT_EQ(top.chosen, 0);
  EXPECT_EQ(top.tried, (std::vector<int>{0, 1}));
}

TEST(PhysicsCheck, WithACapPerDemonstrationOtherTypesAreTriedFirst) {
  PhysicsCheckParams p;
  p.candidates = 2;
  p.held_wanted = 1;
  p.per_demonstration = 1;
  TrialParams tp;
  // Ranks 1-2 are "a" (rank 1 misses, rank 2 would hold); rank 3 is "b" and holds: with one of
  // each demonstration among the two tried, rank 2 waits and rank 3 is tried second.
  PlanResult plan = box_plan({-0.10, 0.0, 0.0});
  plan.candidates[0].demonstration = plan.candidates[1].demonstration = "a";
  plan.candidates[2].demonstration = "b";
  const PhysicsCheck c = physics_check(plan, five_finger(), seen_box().camera, tp, p, 1);
  EXPECT_EQ(c.tried, (std::vector<int>{0, 2}));
  EXPECT_EQ(c.chosen, 2);
  // No cap (the default): rank order.
  p.per_demonstration = 0;
  EXPECT_EQ(physics_check(plan, five_finger(), seen_box().camera, tp, p, 1).tried, (std::vector<int>{0, 1}));
  // Too few other types: the waiting ones fill the ten in rank order.
  p.per_demonstration = 1;
  p.candidates = 3;
  p.try_all = true;
  EXPECT_EQ(physics_check(plan, five_finger(), seen_box().camera, tp, p, 1).tried, (std::vector<int>{0, 2, 1}));
}

// Reserve candidates (PlanParams::reserve_max_contacts) are tried only once none of the best held.
TEST(PhysicsCheck, ReserveCandidatesAreTriedOnlyWhenNoneOfTheBestHeld) {
  PhysicsCheckParams p;
  p.candidates = 2;
  p.held_wanted = 1;
  TrialParams tp;
  // Ranks 1-2 miss the box; rank 3, a reserve candidate, holds it; rank 4 (not reserve) too.
  PlanResult plan = box_plan({-0.10, -0.12, 0.0, 0.0});
  plan.candidates[2].reserve = true;
  const PhysicsCheck c = physics_check(plan, five_finger(), seen_box().camera, tp, p, 1);
  EXPECT_EQ(c.tried, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(c.chosen, 2);
  EXPECT_TRUE(c.held);
  // A reserve candidate among the best is skipped: the best two are the others.
  p.candidates = 3;
  EXPECT_EQ(physics_check(plan, five_finger(), seen_box().camera, tp, p, 1).tried, (std::vector<int>{0, 1, 3}));
  // One of the best holds: the reserve is not tried. reserve = 0: never.
  PlanResult good = box_plan({0.0, -0.12, 0.0});
  good.candidates[2].reserve = true;
  p.candidates = 2;
  EXPECT_EQ(physics_check(good, five_finger(), seen_box().camera, tp, p, 1).tried, (std::vector<int>{0}));
  p.reserve = 0;
  const PhysicsCheck none = physics_check(plan, five_finger(), seen_box().camera, tp, p, 1);
  EXPECT_EQ(none.tried, (std::vector<int>{0, 1}));
  EXPECT_EQ(none.chosen, 0);
}

TEST(PhysicsCheck, ItsParametersAreNamedFields) {
  PhysicsCheckParams p;
  apply_field_assignment(physics_check_fields(p), "proxy.density=300");
  apply_field_assignment(physics_check_fields(p), "candidates=7");
  apply_field_assignment(physics_check_fields(p), "friction=0.45");
  EXPECT_EQ(p.friction, 0.45);
  EXPECT_THROW_MESSAGE(apply_field_assignment(physics_check_fields(p), "friction=5"), InputError, "friction");
  EXPECT_EQ(p.proxy.density, 300.0);
  EXPECT_EQ(p.candidates, 7);
  EXPECT_THROW_MESSAGE(apply_field_assignment(physics_check_fields(p), "proxy.densty=300"), InputError, "proxy.densty");
  EXPECT_EQ(fields_to_json(physics_check_fields(p))["proxy"]["density"], 300.0);
}
