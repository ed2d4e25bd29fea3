#include "core/hand/penetration.h"

#include "core/common/check.h"

#include <algorithm>
#include <cmath>

namespace gengrasp {

PenetrationQuery::PenetrationQuery(const HandModel& model, const std::vector<Eigen::Vector3d>& p_WC,
                                   const PenetrationParams& params) {
  for (int link : model.contact_links()) {
    LinkEntry e;
    e.link = link;
    e.surface = model.surface(link);
    e.center_L = e.surface.bounds().center();
    e.half_L = 0.5 * e.surface.bounds().sizes();
    links_.push_back(std::move(e));
  }
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : p_WC)
    if (p.allFinite()) box.extend(p);
  if (box.isEmpty()) return;

  // Grid over the cloud's bounds, coarsened until it fits max_cells.
  cell_ = params.cell_size > 0.0 ? params.cell_size : 0.01;
  const Eigen::Vector3d extent = box.sizes();
  for (;;) {
    const Eigen::Array3d d = (extent / cell_).array().floor() + 1.0;
    if (d.prod() <= std::max(1, params.max_cells)) {
      dims_ = d.cast<int>().matrix();
      break;
    }
    cell_ *= 1.25;
  }
  origin_ = box.min();
  const int ncells = dims_.x() * dims_.y() * dims_.z();
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    Eigen::Vector3i c = ((p - origin_) / cell_).array().floor().cast<int>();
    c = c.cwiseMax(0).cwiseMin(dims_ - Eigen::Vector3i::Ones());
    return (c.z() * dims_.y() + c.y()) * dims_.x() + c.x();
  };
  // Counting sort of the points by cell.
  std::vector<int> cell_index;
  cell_index.reserve(p_WC.size());
  cell_start_.assign(ncells + 1, 0);
  for (const Eigen::Vector3d& p : p_WC) {
    if (!p.allFinite()) continue;
    const int c = cell_of(p);
    cell_index.push_back(c);
    ++cell_start_[c + 1];
  }
  for (int c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  points_.resize(cell_index.size());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  size_t k = 0;
  for (const Eigen::Vector3d& p : p_WC) {
    if (!p.allFinite()) continue;
    points_[fill[cell_index[k++]]++] = p;
  }
}

PenetrationResult PenetrationQuery::make_result() const {
  PenetrationResult r;
  r.link_depth.assign(links_.size(), 0.0);
  r.link_points.assign(links_.size(), 0);
  return r;
}

bool PenetrationQuery::cell_range(const Pose& X_WL, const Eigen::Vector3d& center_L, const Eigen::Vector3d& half_L,
                                  Eigen::Vector3i* lo, Eigen::Vector3i* hi) const {
  // The box in the world: centre and half extents |R| h.
  const Eigen::Vector3d c_W = X_WL * center_L;
  const Eigen::Vector3d h_W = X_WL.linear().cwiseAbs() * half_L;
  // Clamped in floating point first, so a hand far from the cloud cannot overflow.
  const Eigen::Vector3i last = dims_ - Eigen::Vector3i::Ones();
  const Eigen::Array3d top = last.cast<double>().array() + 1.0;
  *lo = ((c_W - h_W - origin_) / cell_).array().floor().max(-1.0).min(top).cast<int>().matrix().cwiseMax(0);
  *hi = ((c_W + h_W - origin_) / cell_).array().floor().max(-1.0).min(top).cast<int>().matrix().cwiseMin(last);
  return !(lo->array() > hi->array()).any();
}

void PenetrationQuery::evaluate(const HandWorkspace& ws, PenetrationResult& out) const {
  if (out.link_depth.size() != links_.size()) out = make_result();
  out.max_depth = 0.0;
  out.deepest_link = -1;
  out.points_tested = 0;
  std::fill(out.link_depth.begin(), out.link_depth.end(), 0.0);
  std::fill(out.link_points.begin(), out.link_points.end(), 0);
  if (points_.empty()) return;
  for (size_t li = 0; li < links_.size(); ++li) {
    const LinkEntry& e = links_[li];
    if (e.surface.empty()) continue;
    GENGRASP_CHECK(e.link < static_cast<int>(ws.X_WL.size()), "the workspace is not of this query's hand");
    const Pose& X_WL = ws.X_WL[e.link];
    Eigen::Vector3i lo, hi;
    if (!cell_range(X_WL, e.center_L, e.half_L, &lo, &hi)) continue;
    const Eigen::Matrix3d R_LW = X_WL.linear().transpose();
    const Eigen::Vector3d p_LW = -(R_LW * X_WL.translation());
    double depth = 0.0;
    int inside = 0;
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y) {
        // Cells lo.x..hi.x of this row hold one contiguous run of points.
        const int row = (z * dims_.y() + y) * dims_.x();
        const int begin = cell_start_[row + lo.x()], end = cell_start_[row + hi.x() + 1];
        for (int i = begin; i < end; ++i) {
          const Eigen::Vector3d p_L = R_LW * points_[i] + p_LW;
          if (((p_L - e.center_L).cwiseAbs() - e.half_L).maxCoeff() > 0.0) continue;
          ++out.points_tested;
          const double d = e.surface.penetration_depth(p_L, depth);
          if (d > 0.0) {
            ++inside;
            depth = std::max(depth, d);
          }
        }
      }
    out.link_depth[li] = depth;
    out.link_points[li] = inside;
    if (depth > out.max_depth) {
      out.max_depth = depth;
      out.deepest_link = e.link;
    }
  }
}

double PenetrationQuery::deepest(const HandWorkspace& ws, double above, double give_up, bool* complete) const {
  double depth = std::max(0.0, above);
  *complete = true;
  if (points_.empty()) return above;
  // Bounds shrunk by d, with a nanometre to spare for rounding.
  auto shrunk = [](const LinkEntry& e, double d) { return (e.half_L - Eigen::Vector3d::Constant(d - 1e-9)).eval(); };
  // Raises `depth` by the points inside one link; true when it reached give_up.
  auto search = [&](const LinkEntry& e) {
    Eigen::Vector3d half = shrunk(e, depth);
    if (half.minCoeff() <= 0.0) return false;  // too thin to hold a point deeper than `depth`
    const Pose& X_WL = ws.X_WL[static_cast<std::size_t>(e.link)];
    Eigen::Vector3i lo, hi;
    if (!cell_range(X_WL, e.center_L, half, &lo, &hi)) return false;
    const Eigen::Matrix3d R_LW = X_WL.linear().transpose();
    const Eigen::Vector3d p_LW = -(R_LW * X_WL.translation());
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y) {
        const int row = (z * dims_.y() + y) * dims_.x();
        const int begin = cell_start_[row + lo.x()], end = cell_start_[row + hi.x() + 1];
        for (int i = begin; i < end; ++i) {
          const Eigen::Vector3d p_L = R_LW * points_[i] + p_LW;
          if (((p_L - e.center_L).cwiseAbs() - half).maxCoeff() > 0.0) continue;
          const double d = e.surface.penetration_depth(p_L, depth);
          if (d <= depth) continue;
          depth = d;
          if (depth >= give_up) return true;
          half = shrunk(e, depth);
          if (half.minCoeff() <= 0.0) return false;
        }
      }
    return false;
  };
  for (const LinkEntry& e : links_) {
    if (e.surface.empty() || !search(e)) continue;
    *complete = false;
    return depth;
  }
  return std::max(above, depth);
}

}  // namespace gengrasp
