// The object's unseen side, guessed for the collision expert: a single view
// shows only the front of the object, so a path through its back would cost
// nothing (Eq. 35 sees only observed points). Many household objects are
// near-symmetric about a vertical axis (bottles, cans, balls, bowls, boxes),
// so the visible points are mirrored through such an axis placed behind them
// (in the spirit of Bohg et al. 2011, "Mind the gap"). The mirrored points
// serve only the collision expert, never the query densities.
#pragma once

#include <Eigen/Core>
#include <optional>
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

namespace gengrasp {

// A vertical axis (along `up`) the object is guessed to turn symmetrically
// about, for a stand-in's back (hardware/sim/trial/view_proxy.h); a point on it.
// Along the horizontal viewing direction: when the view shows the object's
// top (its highest band of `top_band` metres reaches over 1 cm deep, or lies
// over 1 cm behind the front-most point), the middle of that band (a box's top
// face, a can's lid, a bowl's rim, a lying bottle's ridge); otherwise R behind
// the front-most point, R half the width across the view (a cylinder seen
// from the side). Across: the middle of that width. Empty for fewer than 10
// points or a camera straight above them.
std::optional<Eigen::Vector3d> unseen_axis(const std::vector<Eigen::Vector3d>& p_W, const Eigen::Vector3d& p_WCamera,
                                           const Eigen::Vector3d& up, double top_band = 0.01);

// The points turned half a turn about the vertical axis through a: the
// horizontal offset from the axis is negated, the height kept.
std::vector<Eigen::Vector3d> turned_about_axis(const std::vector<Eigen::Vector3d>& p_W, const Eigen::Vector3d& a,
                                               const Eigen::Vector3d& up);

}  // namespace gengrasp
