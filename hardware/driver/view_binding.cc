#include "hardware/driver/view_binding.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/triangle_bvh.h"
#include "core/hand/mesh_surface.h"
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
  std::vector<int> triangles;
  const double tol2 = params.tolerance * params.tolerance;
  for (std::size_t k = 0; k < finite.size(); k += step) {
    const Eigen::Vector3d p = view.points[finite[k]].cast<double>();
    ++m.points;
    const Eigen::AlignedBox3d box(p.array() - params.tolerance, p.array() + params.tolerance);
    bvh.triangles_overlapping(box, &triangles);
    bool near = false;
    for (int f : triangles) {
      const Eigen::Vector3i& t = bvh.mesh().triangles[static_cast<std::size_t>(f)];
      const auto& v = bvh.mesh().vertices;
      if ((p - closest_on_triangle(p, v[t[0]], v[t[1]], v[t[2]])).squaredNorm() <= tol2) {
        near = true;
        break;
      }
    }
    if (near || bvh.contains(p)) ++m.on_scene;
  }
  return m;
}

}  // namespace gengrasp::hardware
