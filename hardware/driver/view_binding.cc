#include "hardware/driver/view_binding.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/triangle_bvh.h"
#include "hardware/camera/sim_capture.h"

namespace gengrasp::hardware {

ViewSceneMatch match_view_to_scene(const PointCloud& view, const sim::Scene& scene, const sim::ObjectModel& object,
                                   const Pose& X_WO, const ViewBindingParams& params) {
  const TriangleBvh bvh(scene_surface(scene, object, X_WO));
  std::vector<std::size_t> finite;
  for (std::size_t i = 0; i < view.points.size(); ++i)
    if (view.points[i].allFinite()) finite.push_back(i);
  const std::size_t step = std::max<std::size_t>(1, finite.size() / std::max(1, params.max_points_checked));
  ViewSceneMatch m;
  const double tol2 = params.tolerance * params.tolerance;
  for (std::size_t k = 0; k < finite.size(); k += step) {
    const Eigen::Vector3d p = view.points[finite[k]].cast<double>();
    ++m.points;
    const bool near = bvh.closest(p).distance_squared <= tol2;
    if (near || bvh.contains(p)) ++m.on_scene;
  }
  return m;
}

}  // namespace gengrasp::hardware
