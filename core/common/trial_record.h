// TRIAL.json: a simulated grasp trial recorded at named moments, so that it can
// be drawn (`gengrasp render trial`) without simulating again.
//
// Written by `gengrasp sim trial ... --record TRIAL.json` (hardware/sim), read
// by the trial picture (render/builders/trial_builder.h). JSON, world frame,
// metres, poses {"p": [x, y, z], "q": [w, x, y, z]}:
//   {
//     "format": "gengrasp-trial", "version": 1,
//     "hand": {"name": "five_finger", "urdf": "PATH"},   // relative: to the file's folder
//     "object": {"name": "bottle",
//                "vertices": [[x, y, z], ...],            // visual mesh, object frame O
//                "faces": [[i, j, k], ...]},              // counter-clockwise from outside
//     "table": {"size": [sx, sy], "center": [cx, cy], "thickness": t},  // top at z = 0
//     "outcome": {"lift_success": false, "robust_success": false, "object_rise_m": 0.0, ...},
//     "snapshots": [{"moment": "pregrasp", "t": 0.0, "wrist": POSE, "object": POSE,
//                    "contacts": 0, "links": {"palm": POSE, ...},   // X_WL per link
//                    "forces": [[px, py, pz, fx, fy, fz], ...]}, ...],  // optional
//     "frames": [SNAPSHOT, ...]   // optional: the whole trial for playback, "moment" the phase
//   }
// Moments, in order: pregrasp (placed, at rest), grasp (end of the reach),
// closed (end of closing and gripping), lifted (end of the hold), pushed
// (after the six pushes, when they ran). Frames are taken every frame period
// of simulated time; their "forces" are, per hand link touching the object, the
// force it applies to the object (N, world frame) averaged over the period and
// the force-weighted mean of its contact points.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/common/pose.h"

namespace gengrasp {

// A hand-object contact (a link's, in frames) and the force the hand applies to the object there.
struct ContactForce {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  // N
};

struct TrialSnapshot {
  std::string moment;                 // pregrasp, grasp, closed, lifted, pushed
  double time = 0.0;                  // s of simulated time
  Pose X_WH = Pose::Identity();  // wrist reached
  Pose X_WO = Pose::Identity();       // object
  int hand_object_contacts = 0;       // contact points between hand and object
  std::vector<std::pair<std::string, Pose>> links;  // X_WL of every hand link (read back sorted by name)
  std::vector<ContactForce> forces;   // when recorded
};

struct TrialRecord {
  std::string path;       // the file it was read from ("" when built in memory)
  std::string hand_name;  // HandModel::name()
  std::string hand_urdf;  // absolute after loading (relative paths resolved)
  std::string object_name;
  std::vector<Eigen::Vector3d> object_vertices;  // visual mesh in the object frame O
  std::vector<Eigen::Vector3i> object_faces;
  Eigen::Vector2d table_size{1.2, 0.8};
  Eigen::Vector2d table_center = Eigen::Vector2d::Zero();
  double table_thickness = 0.04;
  // A summary of "outcome" (the whole outcome is kept in the file).
  bool lift_success = false;
  bool robust_success = false;
  double object_rise_m = 0.0;
  std::vector<TrialSnapshot> snapshots;
  std::vector<TrialSnapshot> frames;  // the whole trial, in time order (empty when not recorded)
};

// The record as TRIAL.json (without "outcome": the writer adds the full one).
// hand_urdf is written as given.
nlohmann::json trial_record_to_json(const TrialRecord& record);

// Parses TRIAL.json text; relative hand paths are resolved against `base_dir`.
// Throws InputError naming `where` and the field when anything is missing or wrong
// (format, version, a face index out of range, a pose that is not rigid, no snapshot).
TrialRecord parse_trial_record(const std::string& text, const std::string& where,
                               const std::string& base_dir);
// Reads TRIAL.json; throws InputError naming the file.
TrialRecord load_trial_record(const std::string& path);

// The snapshot named `moment`, or nullptr.
const TrialSnapshot* find_snapshot(const TrialRecord& record, const std::string& moment);

}  // namespace gengrasp
