#include "core/cloud/features.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/parallel.h"
#include "core/cloud/spatial_grid.h"
#include "core/common/error.h"

namespace gengrasp {
namespace {

// Largest eigenpair of the symmetric 2x2 matrix [[a, b], [b, c]] (closed form).
void largest_eigen2(double a, double b, double c, double& lambda_max, double& lambda_min,
                    Eigen::Vector2d& v_max) {
  const double m = 0.5 * (a + c);
  const double r = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  lambda_max = m + r;
  lambda_min = m - r;
  const Eigen::Vector2d u1(lambda_max - c, b), u2(b, lambda_max - a);
  v_max = u1.squaredNorm() >= u2.squaredNorm() ? u1 : u2;
  const double n = v_max.norm();
  if (n < 1e-300) v_max = a >= c ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
  else v_max /= n;
}

// Per-thread scratch space.
struct Workspace {
  std::vector<int> neighbours;
};

// The feature of point i from its neighbours; false when they do not define one.
bool feature_at(const std::vector<Eigen::Vector3f>& pts, int i, const std::vector<int>& nb,
                const Eigen::Vector3d& viewpoint, double radius, SurfaceFeature& out) {
  const Eigen::Vector3d p = pts[i].cast<double>();
  // Normal by PCA: the direction of least variance of the neighbourhood.
  // Moments about p, in units of the radius, so the closed-form solver is well scaled.
  const double inv_r = 1.0 / radius;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int j : nb) mean += (pts[j].cast<double>() - p) * inv_r;
  mean /= static_cast<double>(nb.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (int j : nb) {
    const Eigen::Vector3d d = (pts[j].cast<double>() - p) * inv_r - mean;
    C.noalias() += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(C);
  if (es.info() != Eigen::Success) return false;
  const Eigen::Vector3d lambda = es.eigenvalues();  // ascending
  if (!(lambda[2] > 0) || lambda[1] < 1e-6 * lambda[2]) return false;  // a line, not a surface
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (n.dot(viewpoint - p) < 0) n = -n;
  const Eigen::Vector3d t1 = es.eigenvectors().col(2).normalized();
  const Eigen::Vector3d t2 = n.cross(t1);

  // Height field h(x, y) = a x^2 + b xy + c y^2 + d x + e y + f around p, in
  // units of the radius for conditioning.
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  for (int j : nb) {
    const Eigen::Vector3d d = (pts[j].cast<double>() - p) * inv_r;
    const double x = d.dot(t1), y = d.dot(t2), z = d.dot(n);
    Eigen::Matrix<double, 6, 1> row;
    row << x * x, x * y, y * y, x, y, 1.0;
    M.noalias() += row * row.transpose();
    rhs += row * z;
  }
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(M);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return false;
  const Eigen::Matrix<double, 6, 1> coef = ldlt.solve(rhs);
  if (!coef.allFinite() || ldlt.vectorD().minCoeff() <= 1e-12 * ldlt.vectorD().maxCoeff())
    return false;
  // Back to metres: second derivatives scale by 1/r, first derivatives not.
  const double haa = 2 * coef[0] * inv_r, hab = coef[1] * inv_r, hbb = 2 * coef[2] * inv_r;
  const double hx = coef[3], hy = coef[4];
  // Shape operator S = I^-1 II; with I = L L^T its eigenvalues are those of
  // L^-1 II L^-T. Negated: positive curvature bends away from the normal.
  const double w = std::sqrt(1 + hx * hx + hy * hy);
  Eigen::Matrix2d I;
  I << 1 + hx * hx, hx * hy, hx * hy, 1 + hy * hy;
  Eigen::Matrix2d II;
  II << haa / w, hab / w, hab / w, hbb / w;
  const Eigen::Matrix2d L = I.llt().matrixL();
  const Eigen::Matrix2d Linv = L.inverse();
  const Eigen::Matrix2d S = -(Linv * II * Linv.transpose());
  double k1, k2;
  Eigen::Vector2d v1;
  largest_eigen2(S(0, 0), 0.5 * (S(0, 1) + S(1, 0)), S(1, 1), k1, k2, v1);
  const Eigen::Vector2d u = Linv.transpose() * v1;  // tangent coordinates of the direction
  Eigen::Vector3d x = u[0] * (t1 + hx * n) + u[1] * (t2 + hy * n);
  x -= x.dot(n) * n;
  if (!(x.norm() > 1e-12)) x = t1;
  x.normalize();

  out.p = p;
  out.R.col(0) = x;
  out.R.col(1) = n.cross(x);
  out.R.col(2) = n;
  out.q = Eigen::Quaterniond(out.R).normalized();
  if (out.q.w() < 0) out.q.coeffs() *= -1.0;
  out.k1 = k1;
  out.k2 = k2;
  out.index = i;
  return std::isfinite(k1) && std::isfinite(k2) && out.q.coeffs().allFinite();
}

}  // namespace

const char* descriptor_name(DescriptorKind kind) {
  return kind == DescriptorKind::kFpfh ? "fpfh" : "curvature";
}

void SurfaceFeatures::descriptor_of(std::size_t i, float* out) const {
  if (descriptor == DescriptorKind::kFpfh) {
    std::copy(fpfh[i].begin(), fpfh[i].end(), out);
  } else {
    out[0] = static_cast<float>(points[i].k1);
    out[1] = static_cast<float>(points[i].k2);
  }
}

SurfaceFeatures compute_features(const PointCloud& cloud, const Eigen::Vector3d& viewpoint,
                                 const FeatureParams& params) {
  const std::string name = cloud.name();
  if (!(params.normal_radius > 0) || !(params.fpfh_radius > 0))
    throw InputError(name, "feature radii must be positive");
  const int min_nb = std::max(params.min_neighbours, 6);  // the height field has 6 unknowns
  std::size_t finite = 0;
  for (const auto& p : cloud.points) finite += is_finite_point(p);
  if (finite < static_cast<std::size_t>(min_nb))
    throw InputError(name, "the cloud has " + std::to_string(finite) +
                               " finite points; surface features need at least " +
                               std::to_string(min_nb) + " neighbours per point");
  SpatialGrid grid;
  grid.build(cloud.points, params.normal_radius);
  std::vector<int> finite_index;
  finite_index.reserve(finite);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (is_finite_point(cloud.points[i])) finite_index.push_back(static_cast<int>(i));
  std::vector<SurfaceFeature> all(finite_index.size());
  std::vector<char> ok(finite_index.size(), 0);
  auto work = [&](std::size_t begin, std::size_t end) {
    Workspace ws;
    for (std::size_t k = begin; k < end; ++k) {
      const int i = finite_index[k];
      grid.radius_search(cloud.points, cloud.points[i].cast<double>(), params.normal_radius,
                         ws.neighbours);
      if (ws.neighbours.size() < static_cast<std::size_t>(min_nb)) continue;
      ok[k] = feature_at(cloud.points, i, ws.neighbours, viewpoint, params.normal_radius, all[k]);
    }
  };
  parallel::for_chunks(all.size(), parallel::thread_count(params.threads, all.size()), work);
  // Keep the valid features, in the input's point order.
  std::size_t kept = 0;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (ok[k]) all[kept++] = all[k];
  all.resize(kept);
  SurfaceFeatures out;
  out.descriptor = params.descriptor;
  out.viewpoint = viewpoint;
  out.points = std::move(all);
  out.skipped = cloud.size() - out.points.size();
  if (out.points.empty()) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "no point has %d neighbours within %.3g m (of %zu finite points): the cloud is "
                  "too sparse for the normal radius, or not in metres (check the unit scale, "
                  "--scale)",
                  min_nb, params.normal_radius, finite);
    throw InputError(name, text);
  }
  if (params.descriptor == DescriptorKind::kFpfh) {
    std::vector<Eigen::Vector3f> pts, normals;
    pts.reserve(out.size());
    normals.reserve(out.size());
    for (const SurfaceFeature& f : out.points) {
      pts.push_back(f.p.cast<float>());
      normals.push_back(f.normal().cast<float>());
    }
    out.fpfh = compute_fpfh(pts, normals, params.fpfh_radius, params.threads);
  }
  return out;
}

SurfaceFeatures compute_features(const PointCloud& cloud, const FeatureParams& params) {
  return compute_features(cloud, cloud.viewpoint(), params);
}

PointCloud features_to_cloud(const SurfaceFeatures& features, const PointCloud& like) {
  PointCloud out;
  out.X_WC = like.X_WC;
  out.source = like.source;
  out.points.reserve(features.size());
  out.normals.reserve(features.size());
  for (const SurfaceFeature& f : features.points) {
    out.points.push_back(f.p.cast<float>());
    out.normals.push_back(f.normal().cast<float>());
  }
  make_unorganised(out);
  return out;
}

}  // namespace gengrasp
