// Reading GRASPS.json back (grasp_io.h): one set of rules for every reader.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/common/error.h"
#include "core/common/json_input.h"
#include "core/inference/grasp_io.h"

namespace gengrasp {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxEntries = 1000;  // links and waypoints: a hand has tens


double number_at(const json& j, const char* key, const std::string& at) {
  const json& v = json_member(j, key, at);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw InputError(at, std::string("\"") + key + "\" is not a finite number");
  return v.get<double>();
}

std::string string_at(const json& j, const char* key, const std::string& at) {
  const json& v = json_member(j, key, at);
  if (!v.is_string()) throw InputError(at, std::string("\"") + key + "\" is not a string");
  return v.get<std::string>();
}

int index_at(const json& j, const char* key, const std::string& at) {
  const json& v = json_member(j, key, at);
  if (!v.is_number_integer() || v.get<long long>() < -1 || v.get<long long>() > 1000000)
    throw InputError(at, std::string("\"") + key + "\" is not an index");
  return v.get<int>();
}

}  // namespace

Pose read_grasp_wrist(const json& j, const std::string& at) {
  if (!j.is_object() || !j.contains("p")) throw InputError(at, "needs \"p\" (and \"q\")");
  auto vec = [&](const char* key, int n) {
    const json& v = j.at(key);
    if (!v.is_array() || static_cast<int>(v.size()) != n)
      throw InputError(at, std::string(key) + " must be an array of " + std::to_string(n) + " numbers");
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) {
      if (!v[i].is_number()) throw InputError(at, std::string(key) + " must hold numbers");
      out[i] = v[i].get<double>();
    }
    if (!out.allFinite()) throw InputError(at, std::string(key) + " must be finite");
    return out;
  };
  const Eigen::VectorXd p = vec("p", 3);
  if (p.cwiseAbs().maxCoeff() > kMaxGraspCoordinate)
    throw InputError(at, "p lies " + std::to_string(p.cwiseAbs().maxCoeff()) + " m out (at most " +
                             std::to_string(kMaxGraspCoordinate) + " m from the origin in each axis)");
  Eigen::Vector4d q(1, 0, 0, 0);
  if (j.contains("q")) q = vec("q", 4);
  if (q.norm() < 1e-9) throw InputError(at, "q is a zero quaternion");
  return make_pose(Eigen::Vector3d(p), Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
}

namespace {

// {"NAME": rad, ...}: every actuated joint of `hand`, finite, near its limits; not clamped
// (the gate judges the values; a squeeze may be extrapolated past a limit).
Eigen::VectorXd joints_at(const json& j, const HandModel& hand, const std::string& at) {
  if (!j.is_object()) throw InputError(at, "must be an object {joint: value}");
  Eigen::VectorXd q(hand.num_dof());
  std::vector<bool> seen(static_cast<size_t>(hand.num_dof()), false);
  for (const auto& [name, value] : j.items()) {
    const int d = hand.dof_index(name);
    if (d < 0)
      throw InputError(at, "names joint '" + name + "', which hand '" + hand.name() +
                               "' does not actuate (a grasp for another hand?)");
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      throw InputError(at, "'" + name + "' must be a finite number");
    q[d] = value.get<double>();
    if (!joint_value_in_range(hand, d, q[d])) throw InputError(at, joint_range_message(hand, d, q[d]));
    seen[static_cast<size_t>(d)] = true;
  }
  for (int d = 0; d < hand.num_dof(); ++d)
    if (!seen[static_cast<size_t>(d)])
      throw InputError(at, "gives no value for joint '" + hand.dof_names()[static_cast<size_t>(d)] + "'");
  return q;
}

// The optional reasons of a candidate (experts, links, grasp view, seed link), checked when present.
void read_reasons(const json& c, const HandModel& hand, const std::string& at, GraspRecord& k) {
  if (c.contains("experts")) {
    const json& e = c["experts"];
    const std::string ea = at + ".experts";
    if (!e.is_object()) throw InputError(ea, "is not an object");
    GraspRecordExperts x;
    x.collision = number_at(e, "collision", ea);
    x.hand_config = number_at(e, "hand_config", ea);
    x.query = number_at(e, "query", ea);
    if (e.contains("query_exponent")) x.query_exponent = number_at(e, "query_exponent", ea);
    if (e.contains("max_penetration_m")) x.max_penetration_m = number_at(e, "max_penetration_m", ea);
    k.experts = x;
  }
  if (c.contains("grasp_view")) {
    const json& g = c["grasp_view"];
    const std::string ga = at + ".grasp_view";
    if (!g.is_object()) throw InputError(ga, "is not an object");
    k.demonstration = string_at(g, "demonstration", ga);
    k.view = index_at(g, "view", ga);
    k.grasp = index_at(g, "grasp", ga);
  }
  if (c.contains("seed_link")) k.seed_link = string_at(c, "seed_link", at);
  if (c.contains("links")) {
    const json& l = c["links"];
    if (!l.is_array() || l.size() > kMaxEntries) throw InputError(at + ".links", "is not an array of at most 1000 links");
    for (std::size_t i = 0; i < l.size(); ++i) {
      const std::string la = at + ".links[" + std::to_string(i) + "]";
      GraspRecordLink t;
      t.link = string_at(l[i], "link", la);
      if (hand.link_index(t.link) < 0) throw InputError(la, "names no link of hand '" + hand.name() + "': '" + t.link + "'");
      t.prototype = index_at(l[i], "prototype", la);
      t.log_query = number_at(l[i], "log_query", la);
      k.links.push_back(std::move(t));
    }
  }
}

}  // namespace

json read_grasps_file(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "grasps file not found");
  const json j = read_json_file(path);
  check_grasps_document(j, path);
  return j;
}

void check_grasps_document(const json& j, const std::string& path) {
  // Checked by type before reading: json::value would throw a type error that names no key.
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() || j["format"] != "gengrasp-grasps")
    throw InputError(path, "is not a GRASPS.json (format 'gengrasp-grasps')");
  if (!j.contains("version") || !j["version"].is_number_integer())
    throw InputError(path, "\"version\" is missing or not an integer");
  if (j["version"] != 1) throw InputError(path, "is a grasps file of a version other than 1");
  if (!j.contains("candidates") || !j["candidates"].is_array()) throw InputError(path, "has no 'candidates' list");
}

const json& grasps_candidate(const json& grasps, int rank, const std::string& path) {
  const json& list = json_member(grasps, "candidates", path);
  if (!list.is_array()) throw InputError(path, "'candidates' must be a list");
  for (const json& c : list)
    if (c.is_object() && c.contains("rank") && c["rank"].is_number_integer() && c["rank"] == rank) return c;
  throw InputError(path, "has no candidate of rank " + std::to_string(rank) + " (it holds " +
                             std::to_string(list.size()) + ", ranked from 1)");
}

GraspMotionRecord read_grasp_motion(const json& c, const HandModel& hand, const std::string& where) {
  GraspMotionRecord m;
  m.X_WH = read_grasp_wrist(json_member(c, "wrist", where), where + ".wrist");
  m.q = joints_at(json_member(c, "joints", where), hand, where + ".joints");
  if (c.contains("trajectory")) {
    const json& t = c["trajectory"];
    if (!t.is_array() || t.size() > kMaxEntries)
      throw InputError(where + ".trajectory", "is not an array of at most 1000 waypoints");
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::string ta = where + ".trajectory[" + std::to_string(i) + "]";
      TrajectoryPoint w;
      w.label = string_at(t[i], "label", ta);
      w.X_WH = read_grasp_wrist(json_member(t[i], "wrist", ta), ta + ".wrist");
      w.q = joints_at(json_member(t[i], "joints", ta), hand, ta + ".joints");
      m.trajectory.push_back(std::move(w));
    }
  }
  return m;
}

std::vector<GraspRecord> read_grasps(const json& j, const HandModel& hand, const std::string& where) {
  const json& list = json_member(j, "candidates", where);
  if (!list.is_array()) throw InputError(where, "\"candidates\" is not an array");
  std::vector<GraspRecord> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = where + ": candidates[" + std::to_string(i) + "]";
    const json& c = list[i];
    GraspRecord k;
    const json& rank = json_member(c, "rank", at);
    const json& ll = json_member(c, "log_likelihood", at);
    if (!rank.is_number_integer() || !ll.is_number() || !std::isfinite(ll.get<double>()))
      throw InputError(at, "\"rank\" or \"log_likelihood\" is not a number");
    if (rank.get<long long>() < 1 || rank.get<long long>() > 1000000) throw InputError(at, "\"rank\" is not a rank (1, 2, ...)");
    k.rank = rank.get<int>();
    k.log_likelihood = ll.get<double>();
    GraspMotionRecord m = read_grasp_motion(c, hand, at);
    k.X_WH = m.X_WH;
    k.q = std::move(m.q);
    k.trajectory = std::move(m.trajectory);
    read_reasons(c, hand, at, k);
    if (c.contains("reserve")) {
      if (!c["reserve"].is_boolean()) throw InputError(at, "\"reserve\" is not true or false");
      k.reserve = c["reserve"].get<bool>();
    }
    out.push_back(std::move(k));
  }
  std::stable_sort(out.begin(), out.end(), [](const GraspRecord& a, const GraspRecord& b) { return a.rank < b.rank; });
  return out;
}

}  // namespace gengrasp
