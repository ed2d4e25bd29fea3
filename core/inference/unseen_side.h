// The object's unseen side, guessed for the collision expert: a single view
// shows only the front of the object, so a path through its back would cost
// nothing (Eq. 35 sees only observed points). Many household objects are
// near-symmetric about a vertical axis (bottles, cans, balls, bowls, boxes),
// so the visible points are mirrored through such an axis placed behind them
// (in the spirit of Bohg et al. 2011, "Mind the gap"). The mirrored points
// serve only the collision expert, never the query densities.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace gengrasp {

// The visible points p_WO reflected through the vertical axis (along `up`, the
// table's unit normal) through a: p' = p + 2 ((a - p) - ((a - p) . up) up).
// The axis lies behind the points' centroid c, seen from p_WCamera, by
// (2 / pi) R along the horizontal viewing direction, R being half the points'
// horizontal extent across that direction (a cylinder of radius R puts the
// centroid of its visible half 2R / pi in front of its axis). Empty for fewer
// than 10 points or a camera straight above the centroid.
std::vector<Eigen::Vector3d> mirror_unseen_side(const std::vector<Eigen::Vector3d>& p_WO,
                                                const Eigen::Vector3d& p_WCamera, const Eigen::Vector3d& up);

}  // namespace gengrasp
