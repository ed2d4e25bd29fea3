#include "hardware/motion/grasp.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/common/json_input.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/inference/grasp_io.h"
#include "core/inference/ranked_grasp.h"

namespace gengrasp::motion {
namespace {

using nlohmann::json;

json read_json(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "grasp file not found");
  return read_json_file(path);
}

Eigen::VectorXd joint_values(const json& j, const std::string& key, const std::string& where,
                             const HandModel& hand) {
  const int n = hand.num_dof();
  Eigen::VectorXd q = reference_configuration(hand);  // unnamed joints: 0 within the limits
  if (j.is_array()) {
    if (static_cast<int>(j.size()) != n)
      throw InputError(where, "'" + key + "' has " + std::to_string(j.size()) + " joint values; hand '" +
                                  hand.name() + "' has " + std::to_string(n) + " actuated joints");
    for (int i = 0; i < n; ++i) {
      if (!j[i].is_number()) throw InputError(where, "'" + key + "' must hold numbers");
      q[i] = j[i].get<double>();
    }
  } else if (j.is_object()) {
    for (const auto& [name, value] : j.items()) {
      const int d = hand.dof_index(name);
      if (d < 0)
        throw InputError(where, "'" + key + "' names joint '" + name + "', which hand '" + hand.name() +
                                    "' does not actuate (a grasp for another hand?)");
      if (!value.is_number()) throw InputError(where, "'" + key + "." + name + "' must be a number");
      q[d] = value.get<double>();
    }
  } else {
    throw InputError(where, "'" + key + "' must be an object {joint: value} or an array");
  }
  // The pre-shape, grasp and squeeze of a hand-written grasp file lie within the limits (1e-6).
  for (int i = 0; i < n; ++i)
    if (!joint_value_in_range(hand, i, q[i], 1e-6))
      throw InputError(where, "'" + key + "': " + joint_range_message(hand, i, q[i]));
  return clamp_to_limits(hand, q);
}

Pose read_pose(const json& j, const std::string& where, const std::string& what) {
  return read_grasp_wrist(j, where + ": " + what);
}

Grasp grasp_from_json(const json& j, const std::string& where, const HandModel& hand) {
  if (!j.is_object()) throw InputError(where, "a grasp must be a JSON object");
  for (const auto& [key, value] : j.items())
    if (key != "hand" && key != "wrist_path" && key != "pregrasp" && key != "grasp" && key != "squeeze" &&
        key != "score" && key != "name")
      throw InputError(where, "'" + key + "' is not a known key of a grasp");
  if (j.contains("hand")) {
    if (!j["hand"].is_string()) throw InputError(where, "'hand' must be the hand's name");
    if (j["hand"].get<std::string>() != hand.name())
      throw InputError(where, "the grasp is for hand '" + j["hand"].get<std::string>() + "', not '" +
                                  hand.name() + "'");
  }
  Grasp g;
  g.where = where;
  if (!j.contains("wrist_path") || !j["wrist_path"].is_array() || j["wrist_path"].empty())
    throw InputError(where, "'wrist_path' must be a non-empty list of poses");
  for (size_t i = 0; i < j["wrist_path"].size(); ++i)
    g.wrist_path.push_back(read_pose(j["wrist_path"][i], where, "wrist_path[" + std::to_string(i) + "]"));
  if (!j.contains("grasp")) throw InputError(where, "'grasp' joint values are missing");
  g.grasp = joint_values(j["grasp"], "grasp", where, hand);
  // Without a pre-shape the fingers start relaxed (the hand's reference configuration).
  g.pregrasp = j.contains("pregrasp") ? joint_values(j["pregrasp"], "pregrasp", where, hand)
                                      : reference_configuration(hand);
  g.squeeze = j.contains("squeeze") ? joint_values(j["squeeze"], "squeeze", where, hand)
                                    : extrapolate_squeeze(hand, g.pregrasp, g.grasp);
  return g;
}

}  // namespace

Grasp grasp_from_candidate(const json& content, const HandModel& hand, const std::string& where) {
  const GraspMotionRecord m = read_grasp_motion(content, hand, where);
  Grasp g;
  g.where = where;
  if (m.trajectory.empty()) {
    g.wrist_path = {m.X_WH};
    g.grasp = m.q;
    g.pregrasp = g.squeeze = g.grasp;
    return g;
  }
  int at_grasp = -1;
  for (size_t i = 0; i < m.trajectory.size(); ++i) {
    const std::string at = where + ".trajectory[" + std::to_string(i) + "]";
    const TrajectoryPoint& t = m.trajectory[i];
    if (at_grasp < 0) {
      g.wrist_path.push_back(t.X_WH);
      if (i == 0) g.pregrasp = t.q;
      if (t.label == "grasp") at_grasp = static_cast<int>(i), g.grasp = t.q;
    } else if (t.label == "squeeze" && g.squeeze.size() == 0) {
      if ((t.X_WH.translation() - g.wrist_path.back().translation()).norm() > 1e-6 ||
          !t.X_WH.rotation().isApprox(g.wrist_path.back().rotation(), 1e-6))
        throw InputError(at, "the squeeze moves the wrist; the hand squeezes at the grasp pose");
      g.squeeze = t.q;
    } else {
      throw InputError(at, "only one 'squeeze' point may follow the 'grasp' point (found '" + t.label + "')");
    }
  }
  if (at_grasp < 0) throw InputError(where, "the trajectory has no 'grasp' point");
  if (g.squeeze.size() == 0) g.squeeze = extrapolate_squeeze(hand, g.pregrasp, g.grasp);
  return g;
}

json grasp_content(const json& candidate) {
  json c = json::object();
  for (const char* key : {"wrist", "joints", "trajectory"})
    if (candidate.contains(key)) c[key] = candidate[key];
  return c;
}

Grasp load_grasp(const std::string& path, const HandModel& hand, int rank) {
  const json j = read_json(path);
  if (j.is_object() && (j.contains("candidates") || j.contains("format"))) {
    check_grasps_document(j, path);
    return grasp_from_candidate(grasp_content(grasps_candidate(j, rank, path)), hand,
                                path + " (rank " + std::to_string(rank) + ")");
  }
  if (j.is_object() && j.contains("grasps")) {
    const json& list = j["grasps"];
    if (!list.is_array() || list.empty()) throw InputError(path, "'grasps' must be a non-empty list");
    if (rank < 1 || rank > static_cast<int>(list.size()))
      throw InputError(path, "has no grasp of rank " + std::to_string(rank) + " (it holds " +
                                 std::to_string(list.size()) + ", ranked from 1)");
    return grasp_from_json(list[rank - 1], path + " (rank " + std::to_string(rank) + ")", hand);
  }
  if (rank != 1) throw InputError(path, "holds one grasp; rank " + std::to_string(rank) + " does not exist");
  return grasp_from_json(j, path, hand);
}

Grasp parse_grasp(const std::string& text, const std::string& where, const HandModel& hand) {
  const json j = parse_json_input(text, where);
  return interpret_json(where, [&] { return grasp_from_json(j, where, hand); });
}

Eigen::VectorXd extrapolate_squeeze(const HandModel& hand, const Eigen::VectorXd& pregrasp,
                                    const Eigen::VectorXd& grasp, double factor) {
  return squeeze_configuration(hand, grasp, pregrasp - grasp, -factor);
}

}  // namespace gengrasp::motion

namespace gengrasp::motion {

Grasp grasp_from_ranked(const RankedGrasp& g, const std::string& where) {
  if (g.trajectory.empty()) throw InputError(where, "candidate has no trajectory");
  Grasp s;
  s.where = where;
  for (const TrajectoryPoint& t : g.trajectory)
    if (t.label != "squeeze") s.wrist_path.push_back(t.X_WH);
  s.pregrasp = g.trajectory.front().q;
  s.grasp = g.q;
  s.squeeze = g.trajectory.back().q;
  return s;
}

}  // namespace gengrasp::motion
