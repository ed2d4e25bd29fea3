// The approval record: an operator's decision that one grasp of a GRASPS.json
// may move the hand, for one view. Format (JSON, see hardware/gate/README.md):
//
// {
//   "format": "gengrasp-approval", "version": 2,
//   "grasps": {"path": ABS, "hash": H},          // the GRASPS.json, its FNV-1a content hash
//   "rank": N,                                   // the candidate approved
//   "grasp": {"wrist": ..., "joints": ..., "trajectory": [...]},  // that candidate's motion
//   "grasp_hash": H,                             // content_hash(grasp.dump())
//   "view": {"path": ABS, "hash": H},            // the view the grasp is for (GRASPS.json's cloud)
//   "plan": {"model": ..., "hand": ..., "cloud": ...},  // as GRASPS.json names them
//   "hand": {"urdf": ABS, "hash": H, "name": NAME},
//   "timing": {...},                             // timed_trajectory.h: how the motion is timed
//   "table": {"plane": [a, b, c, d]},            // only when GRASPS.json has a table (fitted or
//                                                //   given): the gate checks the motion against it
//   "controller": ID,                            // only with approve --controller: the one bridge
//                                                //   controller it may run on (its hello's id)
//   "operator": WHO, "approved_at": ISO-8601 UTC, "program": "gengrasp VERSION",
//   "record_hash": H,                            // content_hash of all the fields but these two
//   "record_mac": M                              // HMAC-SHA-256 of all the fields but this one
// }
//
// Both are over the record dumped compactly with sorted keys. record_hash (FNV-1a, no
// secret) names the record in the audit log and on the bridge; record_mac, keyed with the
// operator machine's approval key (approval_key.h), is what makes a record authentic: a
// record edited and re-hashed by hand is refused.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/hand/hand_model.h"
#include "hardware/gate/approval_key.h"
#include "hardware/gate/audit_log.h"
#include "hardware/gate/safety.h"
#include "hardware/gate/timed_trajectory.h"
#include "hardware/motion/grasp.h"

namespace gengrasp::hardware {

inline constexpr const char* kApprovalFormat = "gengrasp-approval";
inline constexpr int kApprovalVersion = 2;  // 2: record_mac (version 1 records are refused)

struct ApprovalRequest {
  std::string grasps_path;    // GRASPS.json (core/inference/grasp_io.h)
  int rank = 1;               // candidate, from 1
  std::string view_path;      // the view the operator approves it for
  std::string out_path;       // APPROVAL.json written
  std::string operator_name;  // who approves
  TrajectoryTiming timing;    // recorded in the approval; the drivers move by it
  SafetyParams safety;        // checked at approval already (the gate checks again)
  bool check_safety = true;   // off only in tests that need an unsafe approval to refuse at the gate
  std::string key_path;       // the approval key (approval_key.h; empty: the default place)
  bool overwrite = false;     // replace an approval already at out_path (--force)
  std::string controller;     // the bridge controller it may run on (--controller; empty: any
                              //   whose hand is the approved hand; the simulation only when empty)
};

// "" when `id` can name a controller (1 to 256 bytes, no control characters); otherwise what is
// wrong. The same rule holds for --controller and for the id a controller's hello gives.
std::string controller_id_problem(const std::string& id);

// The controller an approval record is bound to ("controller"), or "" when it names none.
std::string approved_controller(const nlohmann::json& record);

// Hash of a record's fields other than "record_hash" and "record_mac": the record's name in
// audit lines and on the bridge (not a secret, not an authentication).
std::string approval_record_hash(const nlohmann::json& record);
// HMAC-SHA-256 under `key` of the record's fields other than "record_mac" (approval_key.h).
std::string approval_record_mac(const nlohmann::json& record, const ApprovalKey& key);

// Reading and checking a GRASPS.json: read_grasps_file (core/inference/grasp_io.h).
// Its candidates: grasps_candidate (there too) and motion::grasp_content (hardware/motion/grasp.h).

// The table plane of a GRASPS.json or an approval record: table_plane_of (core/inference/grasp_io.h).
// Loads the hand a record or GRASPS.json names (collision geometry only).
HandModel load_gate_hand(const std::string& urdf);

// Makes, checks and writes the approval record (atomically); appends an
// "approval" line to `log`, or a "refusal" line and throws GateRefusal when the
// grasp cannot be approved (file missing or malformed, rank out of range, view
// other than the one planned on, hand changed, unsafe motion).
nlohmann::json approve_grasp(const ApprovalRequest& request, const AuditLog& log);

// Reads an approval record and checks that it is complete, of a known format
// and version, authentic (record_mac verifies with the key at `key_path`, which is never
// created here) and intact (record_hash). Throws GateRefusal naming the file (bad_record,
// unknown_version, no_key, tampered); it does not log (the gate does).
nlohmann::json read_approval(const std::string& path, const std::string& key_path = "");

}  // namespace gengrasp::hardware
