// Ranked grasp candidates from a GRASPS.json (core/inference/grasp_io.h): the
// test cloud, the best grasp opaque and the next few translucent, each hand in
// its own colour with its rank, and a legend of ranks and likelihoods.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/cloud/point_cloud.h"
#include "core/common/pose.h"
#include "core/hand/hand_model.h"
#include "core/inference/grasp_io.h"
#include "render/builders/picture.h"

namespace gengrasp::render {

// The candidates as core reads them back (core/inference/grasp_io.h: read_grasps), under the
// names the pictures and the viewer use.
using CandidateWaypoint = TrajectoryPoint;       // "pregrasp", "grasp", "squeeze"
using CandidateLinkTerm = GraspRecordLink;       // one link's query term of Eq. 36 and its prototype
using CandidateExperts = GraspRecordExperts;     // log L_W, log L_C, log L_Q of Eq. 36 (Kopicki 2019)
using Candidate = GraspRecord;

struct CandidateInputs {
  std::string path;  // the GRASPS.json
  HandModel hand;
  PointCloud cloud;  // "cloud.path" with its camera pose "cloud.camera"
  std::vector<Candidate> candidates;  // sorted by rank
  // GRASPS.json's "table" when it holds one (found by the view's plane fit, or given): the
  // plane n.p + d = 0 (unit n towards the object) and where it came from ("view", "given").
  std::optional<Eigen::Vector4d> table_plane;
  std::string table_source;
};

// Reads GRASPS.json, its hand ("hand.urdf") and cloud ("cloud.path"); paths
// that are not absolute are taken relative to the file's folder. Throws
// InputError naming the file and the field when anything is wrong.
CandidateInputs load_candidate_inputs(const std::string& grasps_json);

// The candidates of `j` (a parsed GRASPS.json) for `hand`, sorted by rank: core's read_grasps.
std::vector<Candidate> parse_candidates(const nlohmann::json& j, const HandModel& hand, const std::string& where);

struct CandidateStyle {
  int count = 4;                 // translucent candidates after the best
  float others_opacity = 0.3f;
  float point_size = 3.0f;
  bool draw_table = true;        // GRASPS.json's table: the plane, its points and the object's
};

// The cloud and the best `1 + count` candidates: node "candidate_R" per rank R holding the
// hand; the best opaque, the rest translucent. With GRASPS.json's table (and draw_table): the
// plane translucent (node "table"), its points tan and the points above it blue (the object
// cluster), the camera upright along the table's normal; otherwise the cloud grey.
Picture make_candidates_picture(const CandidateInputs& in, const CandidateStyle& style = {});

}  // namespace gengrasp::render
