#include "core/learning/receptive_field.h"

#include <cmath>

#include "core/hand/link_surface.h"

namespace gengrasp {

double receptive_field_weight(const LinkSurface& surface, const Pose& X_WL,
                              const Eigen::Vector3d& p_W, const ReceptiveFieldParams& params) {
  if (surface.empty()) return 0.0;
  const Eigen::Vector3d p_L = X_WL.inverse() * p_W;
  // Cheap rejection by the link's bounding sphere.
  if ((p_L - surface.sphere_center()).norm() > surface.sphere_radius() + params.delta) return 0.0;
  const SurfacePoint a = surface.closest(p_L);
  if (a.signed_distance < 0.0 && !params.count_inside) return 0.0;
  const double d = std::abs(a.signed_distance);
  if (d >= params.delta) return 0.0;
  return std::exp(-params.lambda * d * d);
}

}  // namespace gengrasp
