#include "hardware/driver/view_binding.h"

#include <algorithm>
#include <cmath>

#include "hardware/camera/sim_capture.h"
#include "hardware/sim/triangle_bvh.h"

namespace gengrasp::hardware {

namespace {

// Squared distance from p to the triangle (a, b, c): the closest point by its Voronoi region
// (Ericson, Real-Time Collision Detection, 5.1.5).
double squared_distance_to_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).squaredNorm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).squaredNorm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).squaredNorm();
}

}  // namespace

ViewSceneMatch match_view_to_scene(const PointCloud& view, const sim::Scene& scene, const sim::ObjectModel& object,
                                   const Pose& X_WO, const ViewBindingParams& params) {
  const sim::TriangleBvh bvh(scene_surface(scene, object, X_WO));
  std::vector<std::size_t> finite;
  for (std::size_t i = 0; i < view.points.size(); ++i)
    if (view.points[i].allFinite()) finite.push_back(i);
  const std::size_t step = std::max<std::size_t>(1, finite.size() / std::max(1, params.max_points_checked));
  ViewSceneMatch m;
  std::vector<int> faces;
  const double tol2 = params.tolerance * params.tolerance;
  for (std::size_t k = 0; k < finite.size(); k += step) {
    const Eigen::Vector3d p = view.points[finite[k]].cast<double>();
    ++m.points;
    sim::Bounds box;
    box.lo = p.array() - params.tolerance;
    box.hi = p.array() + params.tolerance;
    faces.clear();
    bvh.faces_overlapping(box, &faces);
    bool near = false;
    for (int f : faces) {
      const Eigen::Vector3i& t = bvh.mesh().faces[static_cast<std::size_t>(f)];
      const auto& v = bvh.mesh().vertices;
      if (squared_distance_to_triangle(p, v[t[0]], v[t[1]], v[t[2]]) <= tol2) {
        near = true;
        break;
      }
    }
    if (near || bvh.contains(p)) ++m.on_scene;
  }
  return m;
}

}  // namespace gengrasp::hardware
