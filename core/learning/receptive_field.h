// The contact receptive field of a hand link (Eq. 10, Kopicki 2019).
#pragma once

#include <Eigen/Core>

#include "core/common/pose.h"

namespace gengrasp {

class LinkSurface;

struct ReceptiveFieldParams {
  double delta = 0.01;   // cut-off distance from the link surface [m]
  double lambda = 50.0;  // falloff per squared metre; weights are nearly flat within delta
  // Points inside the link volume count (distance 0 to the surface is not
  // required): Golem does the same, and a noisy cloud often enters the link.
  bool count_inside = true;
};

// F_i(v) = exp(-lambda ||p - a||^2) if ||p - a|| < delta, else 0, where a is
// the closest point of the link's surface to p (Eq. 10). p_W is the feature
// position in the world, X_WL the link pose.
double receptive_field_weight(const LinkSurface& surface, const Pose& X_WL,
                              const Eigen::Vector3d& p_W, const ReceptiveFieldParams& params);

}  // namespace gengrasp
