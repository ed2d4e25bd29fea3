// How deep the points of a point cloud lie inside the hand's contact links.
//
// The soft collision expert (method.md, Sec. 6.4, L_W of Eq. 36) asks this for one object
// cloud (about 15,000 points) and very many hand poses. The cloud is sorted once into a
// uniform grid; per hand pose, each link's bounding box in the world picks the grid cells
// to look at, a point is rejected by the link-frame box before any exact test, and only the
// survivors get the exact signed distance of link_surface.h.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"
#include "core/hand/link_surface.h"

namespace gengrasp {

struct PenetrationParams {
  double cell_size = 0.0075;  // grid cell edge [m]; grown when the grid would exceed max_cells
  int max_cells = 1 << 21;  // bound on the grid's memory (8 MB of offsets)
};

struct PenetrationResult {
  // Per contact link (order of HandModel::contact_links()): the largest depth [m] of any
  // cloud point inside that link (0 when none is) and how many points are inside.
  std::vector<double> link_depth;
  std::vector<int> link_points;
  double max_depth = 0.0;  // over all contact links [m]
  int deepest_link = -1;   // link index of the deepest point, -1 when no point is inside
  long points_tested = 0;  // points that reached a link-frame test (for tuning)
};

class PenetrationQuery {
 public:
  // p_WC: the cloud's points in the world. Keeps copies of the contact links' surfaces, so
  // the model need not outlive the query.
  PenetrationQuery(const HandModel& model, const std::vector<Eigen::Vector3d>& p_WC,
                   const PenetrationParams& params = {});

  // A result sized for this query (pass it to evaluate repeatedly).
  PenetrationResult make_result() const;

  // Depths for the hand pose in ws (after forward_kinematics). Allocates nothing when
  // `out` came from make_result. Thread-safe: const, one result per thread.
  void evaluate(const HandWorkspace& ws, PenetrationResult& out) const;

  // The deepest penetration [m] of any cloud point into any contact link for the hand
  // pose in ws, when it exceeds `above`; `above` otherwise. Only deeper points matter, so
  // each link is searched within its bounds shrunk by the depth found so far (a point
  // deeper than d inside a link lies at least d inside its bounding box). Stops as soon
  // as the depth reaches `give_up` (then *complete = false and the value is a lower
  // bound on the deepest penetration). The same depth as evaluate() when complete.
  double deepest(const HandWorkspace& ws, double above, double give_up, bool* complete) const;

  int num_points() const { return static_cast<int>(points_.size()); }
  double cell_size() const { return cell_; }

 private:
  struct LinkEntry {
    int link = -1;
    LinkSurface surface;
    Eigen::Vector3d center_L, half_L;  // link-frame bounds
  };
  // The grid cells [lo, hi] covering the world box of a link-frame box (centre
  // center_L, half extents half_L) at X_WL; false when it misses the grid.
  bool cell_range(const Pose& X_WL, const Eigen::Vector3d& center_L, const Eigen::Vector3d& half_L,
                  Eigen::Vector3i* lo, Eigen::Vector3i* hi) const;

  std::vector<LinkEntry> links_;
  std::vector<Eigen::Vector3d> points_;  // sorted by cell
  std::vector<int> cell_start_;          // points of cell c: [cell_start_[c], cell_start_[c+1])
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  double cell_ = 0.01;
};

}  // namespace gengrasp
