// Binds a simulated execution to the view it was approved for (issue 19): the scene given to
// `execute --sim` must be the scene the view shows. A bottle's approval, run in the mug's scene,
// would move a hand the operator never saw the target of.
//
// A view belongs to a scene when most of its points lie on what the scene holds: inside the
// object (at its settled pose) or the table, or within `tolerance` of their surfaces. Depth
// noise and the camera's model stay well inside 1 cm; another object, moved or turned, does not.
#pragma once

#include "core/cloud/point_cloud.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"

namespace gengrasp::hardware {

struct ViewBindingParams {
  double tolerance = 0.01;        // m from the scene's surfaces
  double min_fraction = 0.9;      // of the view's finite points on the scene
  int max_points_checked = 5000;  // a regular subsample of larger views
};

struct ViewSceneMatch {
  int points = 0;     // finite points checked
  int on_scene = 0;   // of them, on the scene
  double fraction() const { return points > 0 ? static_cast<double>(on_scene) / points : 0.0; }
};

// How much of `view` (world frame) the scene explains with its object at X_WO.
ViewSceneMatch match_view_to_scene(const PointCloud& view, const sim::Scene& scene, const sim::ObjectModel& object,
                                   const Pose& X_WO, const ViewBindingParams& params = {});

}  // namespace gengrasp::hardware
