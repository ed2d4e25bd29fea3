// Hand layer speed: forward kinematics per hand pose, the point-cloud penetration query per
// hand pose (about 15,000 object points near the hand), closest points and FCL self-collision.
// Run: gengrasp_bench --benchmark_filter=Hand --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/common/random.h"
#include "core/hand/collision.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"
#include "core/hand/penetration.h"

namespace {

using namespace gengrasp;

struct HandCase {
  HandModel model;
  Eigen::Vector3d object_center;  // in front of the palm, in the wrist frame
};

const HandCase& hand_case(const std::string& which) {
  static const HandCase five{
      load_hand(std::string(GENGRASP_SOURCE_DIR) + "/assets/hands/five_finger/five_finger.urdf"),
      Eigen::Vector3d(0.065, 0.0, 0.11)};
  static const HandCase allegro{
      load_hand(std::string(GENGRASP_SHARED_DIR) +
                "/assets/hands/allegro_right/allegro_hand_right.urdf"),
      Eigen::Vector3d(0.055, 0.0, 0.07)};
  return which == "five_finger" ? five : allegro;
}

// Hand configurations uniform within the limits.
std::vector<Eigen::VectorXd> configurations(const HandModel& m, int n, Rng& rng) {
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd q(m.num_dof());
    for (int i = 0; i < q.size(); ++i) q[i] = rng.uniform(m.lower_limits()[i], m.upper_limits()[i]);
    out.push_back(q);
  }
  return out;
}

// A can-sized object (cylinder r = 4 cm, 20 cm long, axis along the palm's y) as 15,000
// surface points around `center`.
std::vector<Eigen::Vector3d> object_cloud(const Eigen::Vector3d& center, int n, Rng& rng) {
  const double r = 0.04, h = 0.20;
  std::vector<Eigen::Vector3d> cloud;
  cloud.reserve(n);
  while (static_cast<int>(cloud.size()) < n) {
    const double u = rng.uniform() * (2 * M_PI * r * h + 2 * M_PI * r * r);
    const double phi = 2 * M_PI * rng.uniform();
    if (u < 2 * M_PI * r * h) {
      cloud.push_back(center + Eigen::Vector3d(r * std::cos(phi), rng.uniform(-h / 2, h / 2), r * std::sin(phi)));
    } else {
      const double rho = r * std::sqrt(rng.uniform());
      const double y = rng.uniform() < 0.5 ? -h / 2 : h / 2;
      cloud.push_back(center + Eigen::Vector3d(rho * std::cos(phi), y, rho * std::sin(phi)));
    }
  }
  return cloud;
}

void BM_HandForwardKinematics(benchmark::State& state, const std::string& which) {
  const HandModel& m = hand_case(which).model;
  Rng rng(1);
  const auto qs = configurations(m, 256, rng);
  HandWorkspace ws = make_workspace(m);
  const Pose X_W = make_pose(0.1, 0.2, 0.3, 0.9, 0.1, 0.2, 0.3);
  size_t k = 0;
  for (auto _ : state) {
    forward_kinematics(m, X_W, qs[k++ & 255], ws);
    benchmark::DoNotOptimize(ws.X_WL.back());
  }
  state.SetLabel(std::to_string(m.num_links()) + " links");
}
BENCHMARK_CAPTURE(BM_HandForwardKinematics, five_finger, std::string("five_finger"));
BENCHMARK_CAPTURE(BM_HandForwardKinematics, allegro, std::string("allegro"));

// The query alone per hand pose (forward kinematics done beforehand), and both together.
void BM_HandPenetration(benchmark::State& state, const std::string& which, bool with_fk) {
  const HandCase& c = hand_case(which);
  const HandModel& m = c.model;
  Rng rng(2);
  const auto cloud = object_cloud(c.object_center, 15000, rng);
  const PenetrationQuery query(m, cloud);
  const auto qs = configurations(m, 64, rng);
  std::vector<HandWorkspace> poses(qs.size(), make_workspace(m));
  for (size_t i = 0; i < qs.size(); ++i) forward_kinematics(m, Pose::Identity(), qs[i], poses[i]);
  PenetrationResult result = query.make_result();
  HandWorkspace ws = make_workspace(m);
  size_t k = 0;
  long tested = 0, penetrating = 0;
  for (auto _ : state) {
    const size_t i = k++ & 63;
    if (with_fk) {
      forward_kinematics(m, Pose::Identity(), qs[i], ws);
      query.evaluate(ws, result);
    } else {
      query.evaluate(poses[i], result);
    }
    tested += result.points_tested;
    penetrating += result.max_depth > 0;
    benchmark::DoNotOptimize(result.max_depth);
  }
  state.counters["points_tested"] = benchmark::Counter(static_cast<double>(tested), benchmark::Counter::kAvgIterations);
  state.counters["penetrating"] = benchmark::Counter(static_cast<double>(penetrating), benchmark::Counter::kAvgIterations);
  state.SetLabel(std::to_string(query.num_points()) + " points, " +
                 std::to_string(m.contact_links().size()) + " links");
}
BENCHMARK_CAPTURE(BM_HandPenetration, five_finger, std::string("five_finger"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_HandPenetration, allegro, std::string("allegro"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_HandPenetration, five_finger_with_fk, std::string("five_finger"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_HandPenetration, allegro_with_fk, std::string("allegro"), true)->Unit(benchmark::kMicrosecond);

// Building the query for a new cloud (once per object view).
void BM_HandPenetrationBuild(benchmark::State& state) {
  const HandCase& c = hand_case("five_finger");
  Rng rng(3);
  const auto cloud = object_cloud(c.object_center, 15000, rng);
  for (auto _ : state) {
    PenetrationQuery query(c.model, cloud);
    benchmark::DoNotOptimize(query.num_points());
  }
}
BENCHMARK(BM_HandPenetrationBuild)->Unit(benchmark::kMicrosecond);

// Receptive fields (Eq. 10): closest point of one link's surface, a primitive and a mesh link.
void BM_HandLinkClosestPoint(benchmark::State& state, const std::string& which, const std::string& link) {
  const HandModel& m = hand_case(which).model;
  const LinkSurface& s = m.surface(m.link_index(link));
  Rng rng(4);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 1024; ++i)
    points.push_back(s.sphere_center() + 1.5 * s.sphere_radius() *
                                             Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(s.closest(points[k++ & 1023]));
}
BENCHMARK_CAPTURE(BM_HandLinkClosestPoint, five_finger_distal, std::string("five_finger"), std::string("index_distal"));
BENCHMARK_CAPTURE(BM_HandLinkClosestPoint, allegro_tip_mesh, std::string("allegro"), std::string("link_3.0_tip"));

void BM_HandSelfCollision(benchmark::State& state, const std::string& which) {
  const HandModel& m = hand_case(which).model;
  const HandCollision collision(m);
  Rng rng(5);
  const auto qs = configurations(m, 64, rng);
  std::vector<HandWorkspace> poses(qs.size(), make_workspace(m));
  for (size_t i = 0; i < qs.size(); ++i) forward_kinematics(m, Pose::Identity(), qs[i], poses[i]);
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(collision.self_collision(poses[k++ & 63]));
  state.SetLabel(std::to_string(collision.self_pairs().size()) + " pairs");
}
BENCHMARK_CAPTURE(BM_HandSelfCollision, five_finger, std::string("five_finger"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_HandSelfCollision, allegro, std::string("allegro"))->Unit(benchmark::kMicrosecond);

}  // namespace
