// Helpers shared by the gate, driver and bridge tests: a fresh folder per
// test, the bundled five_finger hand, a GRASPS.json holding a power grasp of
// a book-sized box (the simulated trial's test grasp, which lifts) and a view.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../test_files.h"
#include "core/common/atomic_file.h"
#include "core/hand/hand_model.h"
#include "core/inference/grasp_io.h"
#include "hardware/motion/grasp.h"

namespace gengrasp::hardware::test {

using ::gengrasp::test_files::TempDir;  // tests/unit/test_files.h

inline std::string source_dir() { return GENGRASP_SOURCE_DIR; }
inline std::string five_finger_urdf() { return source_dir() + "/assets/hands/five_finger/five_finger.urdf"; }

inline const HandModel& five_finger() {
  static const HandModel hand = load_hand(five_finger_urdf());
  return hand;
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::vector<nlohmann::json> read_jsonl(const std::string& path) {
  std::ifstream in(path);
  std::vector<nlohmann::json> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// Lines of `event` (and `reason`, when given) in an audit log.
inline int count_events(const std::string& log, const std::string& event, const std::string& reason = "") {
  int n = 0;
  for (const auto& j : read_jsonl(log))
    if (j.value("event", "") == event && (reason.empty() || j.value("reason", "") == reason)) ++n;
  return n;
}

inline nlohmann::json joints_json(const HandModel& hand, const Eigen::VectorXd& q) {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < hand.num_dof(); ++i) j[hand.dof_names()[static_cast<size_t>(i)]] = q[i];
  return j;
}

// The three configurations and two wrist poses of a test grasp.
struct TestGrasp {
  Pose X_pre = Pose::Identity(), X_grasp = Pose::Identity();
  Eigen::VectorXd pregrasp, grasp, squeeze;
};

// The book grasp: palm 5 mm from the box's -x face, approached 10 cm along
// the palm normal, four fingers curled (hardware/sim tests' grasp).
inline TestGrasp book_grasp(const HandModel& hand) {
  TestGrasp g;
  g.X_pre = make_pose(-0.14, 0.10, 0.07, 0.70710678, 0.70710678, 0, 0);
  g.X_grasp = make_pose(-0.04, 0.10, 0.07, 0.70710678, 0.70710678, 0, 0);
  g.pregrasp = reference_configuration(hand);
  g.grasp = g.pregrasp;
  for (const char* f : {"index", "middle", "ring", "little"}) {
    g.grasp[hand.dof_index(std::string(f) + "_mcp")] = 0.5;
    g.grasp[hand.dof_index(std::string(f) + "_pip")] = 0.45;
  }
  g.squeeze = motion::extrapolate_squeeze(hand, g.pregrasp, g.grasp);
  return g;
}

// A grasp that does not move the fingers at all (fast to time: any timing is
// within the velocity limits), 10 cm above the table.
inline TestGrasp still_grasp(const HandModel& hand) {
  TestGrasp g;
  g.X_pre = make_pose(-0.14, 0.10, 0.10, 0.70710678, 0.70710678, 0, 0);
  g.X_grasp = make_pose(-0.12, 0.10, 0.10, 0.70710678, 0.70710678, 0, 0);
  g.pregrasp = g.grasp = g.squeeze = reference_configuration(hand);
  return g;
}

// A GRASPS.json candidate (core/inference/grasp_io.h) for a test grasp.
inline nlohmann::json candidate_json(const HandModel& hand, const TestGrasp& g, int rank) {
  nlohmann::json traj = nlohmann::json::array();
  traj.push_back({{"label", "pregrasp"}, {"wrist", pose_to_json(g.X_pre)}, {"joints", joints_json(hand, g.pregrasp)}});
  traj.push_back({{"label", "grasp"}, {"wrist", pose_to_json(g.X_grasp)}, {"joints", joints_json(hand, g.grasp)}});
  traj.push_back({{"label", "squeeze"}, {"wrist", pose_to_json(g.X_grasp)}, {"joints", joints_json(hand, g.squeeze)}});
  return {{"rank", rank},
          {"log_likelihood", -1.0 * rank},
          {"wrist", pose_to_json(g.X_grasp)},
          {"joints", joints_json(hand, g.grasp)},
          {"trajectory", traj}};
}

// Writes a GRASPS.json with `grasps` ranked from 1, planned for `urdf` on the
// view at `view` (which must exist: its hash goes in).
inline void write_grasps(const std::string& path, const std::string& urdf, const std::string& view,
                         const std::vector<TestGrasp>& grasps, const HandModel& hand) {
  nlohmann::json cands = nlohmann::json::array();
  for (size_t i = 0; i < grasps.size(); ++i) cands.push_back(candidate_json(hand, grasps[i], static_cast<int>(i) + 1));
  const nlohmann::json j = {
      {"format", "gengrasp-grasps"},
      {"version", 1},
      {"candidates", cands},
      {"model", {{"path", "/nowhere/model.ggm"}, {"hash", "0000000000000000"}, {"variant", "A4"}}},
      {"hand", {{"urdf", urdf}, {"hash", file_hash(urdf)}, {"dof_names", hand.dof_names()}}},
      {"cloud", {{"path", view}, {"hash", file_hash(view)}, {"camera", pose_to_json(Pose::Identity())}}}};
  write_text(path, j.dump(2));
}

// A stand-in view file: the gate only hashes views.
inline void write_view(const std::string& path, const std::string& tag) {
  write_text(path, "# .PCD v0.7 - gate test view " + tag +
                       "\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                       "COUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n0 0 0.1\n");
}

// The book scene of the simulation tests.
inline void write_book_scene(const std::string& path) {
  write_text(path, R"({"object": {"procedural": "box", "params": {"size_x": 0.025, "size_y": 0.05, "size_z": 0.14},
                       "mass": 0.2}, "seed": 1})");
}

}  // namespace gengrasp::hardware::test
