#include "hardware/gate/approval.h"

#include <cmath>
#include <filesystem>

#include "core/common/constant_time.h"
#include "core/common/json_input.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/hand/collision.h"
#include "core/inference/grasp_io.h"
#include "hardware/gate/approval_key.h"
#include "hardware/gate/gate_error.h"

namespace gengrasp::hardware {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {


std::string string_member(const json& j, const char* key, const std::string& where, const std::string& what) {
  const json& v = json_member(j, key, where, what);
  if (!v.is_string() || v.get<std::string>().empty())
    throw InputError(where, what + "." + key + " must be a non-empty string");
  return v.get<std::string>();
}

// Checks the record's fields once its hash matched (a record made by hand
// with a recomputed hash still has to be well formed).
void check_record_fields(const json& r, const std::string& path) {
  auto bad = [&](const std::string& what) { throw GateRefusal("bad_record", path, what); };
  try {
    string_member(json_member(r, "grasps", path, "the record"), "path", path, "grasps");
    string_member(r["grasps"], "hash", path, "grasps");
    string_member(json_member(r, "view", path, "the record"), "hash", path, "view");
    string_member(json_member(r, "hand", path, "the record"), "urdf", path, "hand");
    string_member(r["hand"], "hash", path, "hand");
    string_member(r, "grasp_hash", path, "the record");
    string_member(r, "operator", path, "the record");
    string_member(r, "approved_at", path, "the record");
    if (!json_member(r, "grasp", path, "the record").is_object()) bad("'grasp' must be an object");
    timing_from_json(json_member(r, "timing", path, "the record"), path);
    const json& rank = json_member(r, "rank", path, "the record");
    if (!rank.is_number_integer() || rank.get<int>() < 1) bad("'rank' must be an integer from 1");
    if (r.contains("controller")) {
      if (!r["controller"].is_string()) bad("'controller' must be a string");
      const std::string problem = controller_id_problem(r["controller"].get<std::string>());
      if (!problem.empty()) bad("'controller' " + problem);
    }
  } catch (const GateRefusal&) {
    throw;
  } catch (const InputError& e) {
    bad(std::string(e.what()).substr(path.size() + 2));
  }
}

json make_record(const ApprovalRequest& req, const ApprovalKey& key) {
  if (req.operator_name.empty())
    throw GateRefusal("bad_input", req.out_path, "no operator named (give --operator or set $USER)");
  if (!req.controller.empty()) {
    const std::string problem = controller_id_problem(req.controller);
    if (!problem.empty()) throw GateRefusal("bad_input", req.out_path, "--controller " + problem);
  }
  const json grasps = read_grasps_file(req.grasps_path);
  const json content = motion::grasp_content(grasps_candidate(grasps, req.rank, req.grasps_path));
  const std::string where = req.grasps_path + " (rank " + std::to_string(req.rank) + ")";
  if (!fs::is_regular_file(req.view_path)) throw InputError(req.view_path, "view file not found");
  const std::string view_hash = file_hash(req.view_path);
  const json& cloud = json_member(grasps, "cloud", req.grasps_path, "the grasps file");
  const std::string planned_view = string_member(cloud, "hash", req.grasps_path, "cloud");
  if (planned_view != view_hash)
    throw GateRefusal("stale_view", req.view_path,
                      "this view (hash " + view_hash + ") is not the one the grasps were planned on (" +
                          req.grasps_path + " names cloud " + cloud.value("path", std::string("?")) + ", hash " +
                          planned_view + ")");
  const json& hand_j = json_member(grasps, "hand", req.grasps_path, "the grasps file");
  const std::string urdf = string_member(hand_j, "urdf", req.grasps_path, "hand");
  const std::string hand_hash = string_member(hand_j, "hash", req.grasps_path, "hand");
  if (!fs::is_regular_file(urdf)) throw InputError(req.grasps_path, "names hand " + urdf + ", which is not there");
  if (file_hash(urdf) != hand_hash)
    throw GateRefusal("hand_changed", urdf,
                      "the hand's URDF changed since the grasps were planned (hash " + file_hash(urdf) + ", " +
                          req.grasps_path + " says " + hand_hash + ")");
  const HandModel hand = load_gate_hand(urdf);
  const motion::Grasp grasp = motion::grasp_from_candidate(content, hand, where);
  SafetyParams safety = req.safety;
  if (const auto plane = table_plane_of(grasps, req.grasps_path)) safety.table_plane = plane;
  if (req.check_safety) {
    const TimedTrajectory motion = time_parametrise(hand, grasp, req.timing);
    const SafetyReport s = check_safety(hand, HandCollision(hand), grasp, motion, safety);
    if (!s.ok) throw GateRefusal(s.reason, where, s.message);
  }
  json record = {{"format", kApprovalFormat},
                 {"version", kApprovalVersion},
                 {"grasps", {{"path", fs::absolute(req.grasps_path).string()}, {"hash", file_hash(req.grasps_path)}}},
                 {"rank", req.rank},
                 {"grasp", content},
                 {"grasp_hash", content_hash(content.dump())},
                 {"view", {{"path", fs::absolute(req.view_path).string()}, {"hash", view_hash}}},
                 {"plan", {{"model", grasps.value("model", json::object())}, {"hand", hand_j}, {"cloud", cloud}}},
                 {"hand", {{"urdf", urdf}, {"hash", hand_hash}, {"name", hand.name()}}},
                 {"timing", timing_to_json(req.timing)},
                 {"operator", req.operator_name},
                 {"approved_at", utc_timestamp()},
                 {"program", std::string("gengrasp ") + GENGRASP_VERSION}};
  if (safety.table_plane) {
    const Eigen::Vector4d& t = *safety.table_plane;
    record["table"] = {{"plane", {t[0], t[1], t[2], t[3]}}};
  }
  // Covered by record_hash and record_mac like every other field: a record edited to name
  // another controller (or none) does not verify.
  if (!req.controller.empty()) record["controller"] = req.controller;
  record["record_hash"] = approval_record_hash(record);
  record["record_mac"] = approval_record_mac(record, key);
  return record;
}

}  // namespace

std::string controller_id_problem(const std::string& id) {
  if (id.empty()) return "is empty (a controller id is 1 to 256 bytes)";
  if (id.size() > 256) return "is " + std::to_string(id.size()) + " bytes long (a controller id is at most 256)";
  for (const char c : id)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "holds a control character";
  return "";
}

std::string approved_controller(const json& record) {
  return record.is_object() && record.contains("controller") && record["controller"].is_string()
             ? record["controller"].get<std::string>()
             : std::string();
}

std::string approval_record_hash(const json& record) {
  json r = record;
  r.erase("record_hash");
  r.erase("record_mac");
  return content_hash(r.dump());
}

std::string approval_record_mac(const json& record, const ApprovalKey& key) {
  json r = record;
  r.erase("record_mac");
  return hmac_sha256_hex(key, r.dump());
}

HandModel load_gate_hand(const std::string& urdf) {
  HandLoadOptions o;
  o.load_visual_meshes = false;
  return load_hand(urdf, o);
}

json approve_grasp(const ApprovalRequest& req, const AuditLog& log) {
  json fields = {{"stage", "approve"},    {"grasps", req.grasps_path}, {"rank", req.rank},
                 {"view", req.view_path}, {"approval", req.out_path},  {"operator", req.operator_name}};
  if (!req.controller.empty()) fields["controller"] = req.controller;
  json record;
  json line = fields;
  try {
    if (fs::exists(req.out_path) && !req.overwrite)
      throw GateRefusal("exists", req.out_path, "an approval is already there (give --force to replace it)");
    const ApprovalKey key = load_approval_key(req.key_path, /*create=*/true);
    record = make_record(req, key);
    for (const char* k : {"record_hash", "grasp_hash", "approved_at"}) line[k] = record[k];
    line["view_hash"] = record["view"]["hash"];
    line["grasps_hash"] = record["grasps"]["hash"];
    // The audit line goes first: a kill between the two leaves a logged approval that is not
    // there, never an approval the log does not hold.
    write_file_atomic(req.out_path, record.dump(2) + "\n", [&] { log.append("approval", line); });
  } catch (const GateRefusal& e) {
    log_refusal(log, fields, e.reason(), e.what());
    throw;
  } catch (const InputError& e) {
    log_refusal(log, fields, "bad_input", e.what());
    throw;
  } catch (const json::exception& e) {
    const std::string what = req.grasps_path + ": a field of the wrong type: " + e.what();
    log_refusal(log, fields, "bad_input", what);
    throw InputError(what);
  }
  return record;
}

json read_approval(const std::string& path, const std::string& key_path) {
  if (!fs::is_regular_file(path)) throw GateRefusal("bad_record", path, "approval file not found");
  json r;
  try {
    r = read_json_file(path);
  } catch (const InputError& e) {
    throw GateRefusal("bad_record", path, std::string("not a complete, bounded JSON document (truncated?): ") + e.what());
  }
  if (!r.is_object() || r.value("format", std::string()) != kApprovalFormat)
    throw GateRefusal("unknown_version", path,
                      std::string("is not an approval record (format '") + kApprovalFormat + "')");
  if (!r.contains("version") || !r["version"].is_number() || r["version"] != kApprovalVersion)
    throw GateRefusal("unknown_version", path,
                      "is approval record version " + (r.contains("version") ? r["version"].dump() : "?") +
                          "; this gengrasp reads version " + std::to_string(kApprovalVersion));
  if (!r.contains("record_mac") || !r["record_mac"].is_string())
    throw GateRefusal("tampered", path, "the record has no record_mac (not made by approve on this machine)");
  ApprovalKey key;
  try {
    key = load_approval_key(key_path, /*create=*/false);
  } catch (const InputError& e) {
    throw GateRefusal("no_key", path, std::string("cannot authenticate the record: ") + e.what());
  }
  if (!constant_time_equal(approval_record_mac(r, key), r["record_mac"].get<std::string>()))
    throw GateRefusal("tampered", path,
                      "the record's record_mac does not verify with this machine's approval key (" + key.path +
                          "): edited, forged, or approved on another machine");
  if (!r.contains("record_hash") || !r["record_hash"].is_string())
    throw GateRefusal("tampered", path, "the record has no record_hash");
  const std::string computed = approval_record_hash(r);
  if (computed != r["record_hash"].get<std::string>())
    throw GateRefusal("tampered", path,
                      "the record's fields do not match its record_hash (edited by hand or damaged): stored " +
                          r["record_hash"].get<std::string>() + ", computed " + computed);
  check_record_fields(r, path);
  return r;
}

}  // namespace gengrasp::hardware
