#include "hardware/gate/gate.h"

#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/hand/collision.h"
#include "core/inference/grasp_io.h"
#include "hardware/gate/approval.h"

namespace gengrasp::hardware {
namespace fs = std::filesystem;
using nlohmann::json;

GateTicket::GateTicket(GateTicket&& o) noexcept
    : valid_(o.valid_),
      hand_(std::move(o.hand_)),
      grasp_(std::move(o.grasp_)),
      timing_(o.timing_),
      motion_(std::move(o.motion_)),
      record_(std::move(o.record_)),
      approval_path_(std::move(o.approval_path_)),
      view_path_(std::move(o.view_path_)),
      safety_(std::move(o.safety_)),
      table_(std::move(o.table_)),
      log_(std::move(o.log_)) {
  o.valid_ = false;
}

GateTicket& GateTicket::operator=(GateTicket&& o) noexcept {
  if (this != &o) {
    valid_ = o.valid_;
    hand_ = std::move(o.hand_);
    grasp_ = std::move(o.grasp_);
    timing_ = o.timing_;
    motion_ = std::move(o.motion_);
    record_ = std::move(o.record_);
    approval_path_ = std::move(o.approval_path_);
    view_path_ = std::move(o.view_path_);
    safety_ = std::move(o.safety_);
    table_ = std::move(o.table_);
    log_ = std::move(o.log_);
    o.valid_ = false;
  }
  return *this;
}

json GateTicket::audit_fields() const {
  return {{"approval", approval_path_},
          {"record_hash", record_.value("record_hash", std::string())},
          {"grasp_hash", record_.value("grasp_hash", std::string())},
          {"rank", record_.value("rank", 0)},
          {"operator", record_.value("operator", std::string())},
          {"view", view_path_}};
}

void log_refusal(const AuditLog& log, json fields, const std::string& reason, const std::string& message) {
  fields["reason"] = reason;
  fields["message"] = message;
  try {
    log.append("refusal", fields);
  } catch (const InputError& e) {
    throw InputError(message + " (this refusal could not be logged: " + e.what() + ")");
  }
}

GateTicket Gate::check(const std::string& approval_path, const std::string& view_path,
                       const std::string& driver) const {
  const json fields = {{"stage", "execute"}, {"approval", approval_path}, {"view", view_path}, {"driver", driver}};
  try {
    return check_unlogged(approval_path, view_path);
  } catch (const GateRefusal& e) {
    hardware::log_refusal(log_, fields, e.reason(), e.what());
    throw;
  } catch (const InputError& e) {
    hardware::log_refusal(log_, fields, "bad_input", e.what());
    throw GateRefusal("bad_input", approval_path, e.what());
  } catch (const json::exception& e) {
    hardware::log_refusal(log_, fields, "bad_record", e.what());
    throw GateRefusal("bad_record", approval_path, std::string("a field of the wrong type: ") + e.what());
  }
}

void Gate::log_refusal(const std::string& approval_path, const std::string& driver, const std::string& reason,
                       const std::string& message) const {
  hardware::log_refusal(log_, {{"stage", "execute"}, {"approval", approval_path}, {"driver", driver}}, reason, message);
}

GateTicket Gate::check_unlogged(const std::string& approval_path, const std::string& view_path) const {
  // 1. The record: complete, known, intact.
  const json record = read_approval(approval_path, params_.key_path);
  const int rank = record["rank"].get<int>();

  // 2. The grasp to move is the grasp approved.
  const std::string grasps_path = record["grasps"]["path"].get<std::string>();
  if (!fs::is_regular_file(grasps_path))
    throw GateRefusal("unapproved", approval_path, "the grasps file it approves, " + grasps_path + ", is not there");
  const std::string grasps_hash = file_hash(grasps_path);
  if (grasps_hash != record["grasps"]["hash"].get<std::string>())
    throw GateRefusal("unapproved", approval_path,
                      grasps_path + " changed since the approval (hash " + grasps_hash + ", approved " +
                          record["grasps"]["hash"].get<std::string>() + "): its grasps are not approved");
  const json grasps = read_grasps_file(grasps_path);
  const json content = motion::grasp_content(grasps_candidate(grasps, rank, grasps_path));
  const std::string grasp_hash = content_hash(content.dump());
  if (grasp_hash != record["grasp_hash"].get<std::string>() || content != record["grasp"])
    throw GateRefusal("unapproved", approval_path,
                      "the grasp of rank " + std::to_string(rank) + " in " + grasps_path + " (hash " + grasp_hash +
                          ") is not the grasp approved (hash " + record["grasp_hash"].get<std::string>() + ")");

  // 3. The view now is the view approved.
  if (!fs::is_regular_file(view_path)) throw GateRefusal("stale_view", view_path, "view file not found");
  const std::string view_hash = file_hash(view_path);
  if (view_hash != record["view"]["hash"].get<std::string>())
    throw GateRefusal("stale_view", view_path,
                      "this view (hash " + view_hash + ") is not the view approved in " + approval_path + " (" +
                          record["view"].value("path", std::string("?")) + ", hash " +
                          record["view"]["hash"].get<std::string>() + "): the approval is stale");

  // 4. The hand is the hand planned for.
  const std::string urdf = record["hand"]["urdf"].get<std::string>();
  if (!fs::is_regular_file(urdf)) throw GateRefusal("hand_changed", urdf, "the approved hand's URDF is not there");
  const std::string hand_hash = file_hash(urdf);
  if (hand_hash != record["hand"]["hash"].get<std::string>())
    throw GateRefusal("hand_changed", urdf,
                      "the hand's URDF changed since the approval (hash " + hand_hash + ", approved " +
                          record["hand"]["hash"].get<std::string>() + ")");

  GateTicket t;
  t.hand_ = std::make_shared<const HandModel>(load_gate_hand(urdf));
  const std::string where = grasps_path + " (rank " + std::to_string(rank) + ")";
  t.grasp_ = motion::grasp_from_candidate(content, *t.hand_, where);
  t.timing_ = timing_from_json(record["timing"], approval_path);
  t.motion_ = time_parametrise(*t.hand_, t.grasp_, t.timing_);

  // 5. Safe to move.
  // The table: the one the (hash-checked) GRASPS.json records, which the record must name too, so
  // that a record without it (an older program's, or edited) cannot fall back to z = 0.
  SafetyParams safety = params_.safety;
  std::optional<Eigen::Vector4d> planned, approved;
  try {
    planned = table_plane_of(grasps, grasps_path);
    approved = table_plane_of(record, approval_path);
  } catch (const InputError& e) {
    throw GateRefusal("bad_record", approval_path, e.what());
  }
  if (planned.has_value() != approved.has_value() ||
      (planned && (*planned - *approved).cwiseAbs().maxCoeff() > 1e-9))
    throw GateRefusal("unapproved", approval_path,
                      "the table it was approved against is not the table " + grasps_path + " records");
  safety.table_plane = planned;
  t.table_ = planned;
  t.safety_ = check_safety(*t.hand_, HandCollision(*t.hand_), t.grasp_, t.motion_, safety);
  if (!t.safety_.ok) throw GateRefusal(t.safety_.reason, where, t.safety_.message);

  t.record_ = record;
  t.approval_path_ = approval_path;
  t.view_path_ = view_path;
  t.log_ = log_;
  t.valid_ = true;
  return t;
}

}  // namespace gengrasp::hardware
