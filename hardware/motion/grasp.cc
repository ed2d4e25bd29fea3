#include "hardware/motion/grasp.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/common/json_input.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/inference/planner.h"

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
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(q[i])) throw InputError(where, "'" + key + "' holds a non-finite value");
    if (hand.dof_wraps()[i] && std::abs(q[i]) > kMaxWrappingJointValue)
      throw InputError(where, "'" + key + "': joint '" + hand.dof_names()[i] + "' = " + std::to_string(q[i]) +
                                  " is more than two turns");
    if (!hand.dof_wraps()[i] && (q[i] < hand.lower_limits()[i] - 1e-6 || q[i] > hand.upper_limits()[i] + 1e-6))
      throw InputError(where, "'" + key + "': joint '" + hand.dof_names()[i] + "' = " + std::to_string(q[i]) +
                                  " is outside its limits [" + std::to_string(hand.lower_limits()[i]) + ", " +
                                  std::to_string(hand.upper_limits()[i]) + "]");
  }
  return clamp_to_limits(hand, q);
}

Pose read_pose(const json& j, const std::string& where, const std::string& what) {
  if (!j.is_object() || !j.contains("p")) throw InputError(where, what + " needs \"p\" (and \"q\")");
  auto vec = [&](const char* key, int n) {
    const json& v = j.at(key);
    if (!v.is_array() || static_cast<int>(v.size()) != n)
      throw InputError(where, what + "." + key + " must be an array of " + std::to_string(n) + " numbers");
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) {
      if (!v[i].is_number()) throw InputError(where, what + "." + key + " must hold numbers");
      out[i] = v[i].get<double>();
    }
    if (!out.allFinite()) throw InputError(where, what + "." + key + " must be finite");
    return out;
  };
  const Eigen::VectorXd p = vec("p", 3);
  if (p.cwiseAbs().maxCoeff() > kMaxGraspCoordinate)
    throw InputError(where, what + ".p lies " + std::to_string(p.cwiseAbs().maxCoeff()) + " m out (at most " +
                                std::to_string(kMaxGraspCoordinate) + " m from the origin in each axis)");
  Eigen::Vector4d q(1, 0, 0, 0);
  if (j.contains("q")) q = vec("q", 4);
  if (q.norm() < 1e-9) throw InputError(where, what + ".q is a zero quaternion");
  return make_pose(Eigen::Vector3d(p), Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
}

// A GRASPS.json candidate's joints: every actuated joint named, values as given.
Eigen::VectorXd candidate_joints(const json& j, const HandModel& hand, const std::string& where,
                                 const std::string& what) {
  if (!j.is_object()) throw InputError(where, what + " must be an object {joint: value}");
  Eigen::VectorXd q(hand.num_dof());
  std::vector<bool> seen(static_cast<size_t>(hand.num_dof()), false);
  for (const auto& [name, value] : j.items()) {
    const int d = hand.dof_index(name);
    if (d < 0)
      throw InputError(where, what + " names joint '" + name + "', which hand '" + hand.name() +
                                  "' does not actuate (a grasp for another hand?)");
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      throw InputError(where, what + "." + name + " must be a finite number");
    q[d] = value.get<double>();
    const double lo = hand.lower_limits()[d], hi = hand.upper_limits()[d];
    const bool out_of_range = hand.dof_wraps()[d] ? std::abs(q[d]) > kMaxWrappingJointValue
                                                  : q[d] < lo - kJointLimitSlack || q[d] > hi + kJointLimitSlack;
    if (out_of_range)
      throw InputError(where, what + "." + name + " = " + std::to_string(q[d]) + " is far outside the joint's limits [" +
                                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
    seen[static_cast<size_t>(d)] = true;
  }
  for (int d = 0; d < hand.num_dof(); ++d)
    if (!seen[static_cast<size_t>(d)])
      throw InputError(where, what + " gives no value for joint '" + hand.dof_names()[static_cast<size_t>(d)] + "'");
  return q;
}

const json& member(const json& j, const char* key, const std::string& where, const std::string& what) {
  if (!j.is_object() || !j.contains(key)) throw InputError(where, what + " has no '" + key + "'");
  return j[key];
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
  Grasp g;
  g.where = where;
  const json traj = content.value("trajectory", json::array());
  if (!traj.is_array()) throw InputError(where, "'trajectory' must be a list of points");
  if (traj.empty()) {
    g.wrist_path = {read_pose(member(content, "wrist", where, "the grasp"), where, "wrist")};
    g.grasp = candidate_joints(member(content, "joints", where, "the grasp"), hand, where, "joints");
    g.pregrasp = g.squeeze = g.grasp;
    return g;
  }
  int at_grasp = -1;
  for (size_t i = 0; i < traj.size(); ++i) {
    const std::string at = where + " trajectory[" + std::to_string(i) + "]";
    const std::string label = traj[i].is_object() ? traj[i].value("label", std::string()) : std::string();
    const Pose X = read_pose(member(traj[i], "wrist", at, "the point"), at, "wrist");
    const Eigen::VectorXd q = candidate_joints(member(traj[i], "joints", at, "the point"), hand, at, "joints");
    if (at_grasp < 0) {
      g.wrist_path.push_back(X);
      if (i == 0) g.pregrasp = q;
      if (label == "grasp") at_grasp = static_cast<int>(i), g.grasp = q;
    } else if (label == "squeeze" && g.squeeze.size() == 0) {
      if ((X.translation() - g.wrist_path.back().translation()).norm() > 1e-6 ||
          !X.rotation().isApprox(g.wrist_path.back().rotation(), 1e-6))
        throw InputError(at, "the squeeze moves the wrist; the hand squeezes at the grasp pose");
      g.squeeze = q;
    } else {
      throw InputError(at, "only one 'squeeze' point may follow the 'grasp' point (found '" + label + "')");
    }
  }
  if (at_grasp < 0) throw InputError(where, "the trajectory has no 'grasp' point");
  if (g.squeeze.size() == 0) g.squeeze = extrapolate_squeeze(hand, g.pregrasp, g.grasp);
  return g;
}

const json& grasps_candidate(const json& grasps, int rank, const std::string& path) {
  const json& list = grasps["candidates"];
  if (!list.is_array()) throw InputError(path, "'candidates' must be a list");
  for (const json& c : list)
    if (c.is_object() && c.value("rank", -1) == rank) return c;
  throw InputError(path, "has no candidate of rank " + std::to_string(rank) + " (it holds " +
                             std::to_string(list.size()) + ", ranked from 1)");
}

json grasp_content(const json& candidate) {
  json c = json::object();
  for (const char* key : {"wrist", "joints", "trajectory"})
    if (candidate.contains(key)) c[key] = candidate[key];
  return c;
}

int count_grasps(const std::string& path) {
  const json j = read_json(path);
  if (j.is_object() && j.contains("candidates")) return j["candidates"].is_array() ? static_cast<int>(j["candidates"].size()) : 0;
  if (j.is_object() && j.contains("grasps")) return j["grasps"].is_array() ? static_cast<int>(j["grasps"].size()) : 0;
  return 1;
}

Grasp load_grasp(const std::string& path, const HandModel& hand, int rank) {
  const json j = read_json(path);
  if (j.is_object() && j.contains("candidates"))
    return grasp_from_candidate(grasp_content(grasps_candidate(j, rank, path)), hand,
                                path + " (rank " + std::to_string(rank) + ")");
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
  return clamp_to_limits(hand, grasp + factor * (grasp - pregrasp));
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
