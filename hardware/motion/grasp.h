// A grasp to try in simulation: the wrist's path and three hand
// configurations (method.md: pre-grasp, grasp; the squeeze is the
// hand-configuration model extrapolated past the grasp).
//
// JSON, world frame (metres, quaternions w x y z):
//   {
//     "hand": "five_finger",              // the hand it was planned for (HandModel::name());
//                                         //   optional, checked when given
//     "wrist_path": [{"p": [x, y, z], "q": [w, x, y, z]}, ...],
//                                         // first the pre-grasp, last the grasp; >= 1 pose
//     "pregrasp": {"index_mcp": 0.1, ...} // joint values by actuated joint name (unnamed: 0,
//                                         //   clamped into the limits),
//                                         //   or arrays in the hand's dof order; optional,
//                                         //   default: relaxed (reference configuration)
//     "grasp": {...},                     // required
//     "squeeze": {...}                    // optional; default: grasp + 2 (grasp - pregrasp),
//                                         //   clamped to the joint limits
//   }
// A file may hold one grasp, or {"grasps": [grasp, ...]} ranked best first,
// or be a GRASPS.json of `gengrasp plan` (its "candidates" by "rank").
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/common/pose.h"
#include "core/hand/hand_model.h"

namespace gengrasp::motion {

// What a grasp read from a file may hold: kMaxGraspCoordinate, kMaxWrappingJointValue,
// kJointLimitSlack (core/inference/grasp_io.h, the one reader of GRASPS.json).

struct Grasp {
  std::string where;              // file (and rank) it came from, for messages
  std::vector<Pose> wrist_path;   // X_WH waypoints, pre-grasp first, grasp last
  Eigen::VectorXd pregrasp;       // joint values, size hand.num_dof()
  Eigen::VectorXd grasp;
  Eigen::VectorXd squeeze;
};

// Reads grasp `rank` (1 = the first) of a grasp file for `hand`: a GRASPS.json (checked as
// read_grasps_file checks it, its candidate as read_grasp_motion reads it: core/inference/
// grasp_io.h), a hand-written {"grasps": [...]} list or one hand-written grasp. Throws
// InputError naming the file for a missing file, bad JSON, a rank out of
// range, a grasp for another hand (name or joint names), joint values
// outside the limits (beyond 1e-6) or of the wrong count, an empty or
// non-rigid wrist path.
Grasp load_grasp(const std::string& path, const HandModel& hand, int rank = 1);

// The part of a GRASPS.json candidate that moves the hand: wrist, joints, trajectory.
nlohmann::json grasp_content(const nlohmann::json& candidate);

// A GRASPS.json candidate's grasp ({"wrist", "joints", "trajectory"}): wrist path = the trajectory's
// wrists up to its "grasp" point, pre-grasp = the first point's joints, grasp =
// the "grasp" point's joints (the candidate's "joints" without a trajectory),
// squeeze = the "squeeze" point's (or grasp + 2 (grasp - pregrasp), clamped: extrapolate_squeeze).
// Joint values are taken as they are (not clamped): the gate judges them. The candidate is read by
// core's read_grasp_motion (core/inference/grasp_io.h), as every reader of GRASPS.json does.
// Throws InputError naming `where` for a malformed grasp or one for another hand.
Grasp grasp_from_candidate(const nlohmann::json& content, const HandModel& hand, const std::string& where);

// As load_grasp, from JSON text of one grasp.
Grasp parse_grasp(const std::string& text, const std::string& where, const HandModel& hand);

// The squeeze of a hand-written grasp that gives none: factor 2 past the grasp. Not the planner's
// gamma (kDefaultSqueezeGamma, -1.0), because the delta differs: a hand-written grasp's pre-shape
// defaults to the relaxed hand, so grasp - pregrasp is the whole closing, while the planner's is
// the demonstrated approach delta. At factor 1 the bundled test power grasp lets the box slip.
constexpr double kHandWrittenSqueezeFactor = 2.0;

// grasp + factor (grasp - pregrasp), clamped to the limits: squeeze_configuration (Eq. 25) with
// gamma = -factor.
Eigen::VectorXd extrapolate_squeeze(const HandModel& hand, const Eigen::VectorXd& pregrasp,
                                    const Eigen::VectorXd& grasp, double factor = kHandWrittenSqueezeFactor);

}  // namespace gengrasp::motion

namespace gengrasp {
struct RankedGrasp;
}

namespace gengrasp::motion {

// A planned candidate's grasp: the trajectory's wrists except the squeeze as the path,
// its first point's joints as the pre-grasp, the candidate's joints as the grasp and the
// squeeze point's joints as the squeeze.
Grasp grasp_from_ranked(const RankedGrasp& candidate, const std::string& where);

}  // namespace gengrasp::motion
