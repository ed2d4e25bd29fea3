#include "core/hand/link_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gengrasp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A unit vector uniform on the sphere.
Eigen::Vector3d random_direction(Rng& rng) {
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
  } while (v.squaredNorm() < 1e-24);
  return v.normalized();
}

// One area-uniform sample of a shape's surface, in the shape frame.
SurfaceSample sample_shape(const Shape& s, Rng& rng) {
  SurfaceSample out;
  switch (s.type) {
    case ShapeType::kSphere: {
      out.n = random_direction(rng);
      out.p = s.radius * out.n;
      break;
    }
    case ShapeType::kBox: {
      const Eigen::Vector3d& e = s.box_size;
      const double areas[3] = {e.y() * e.z(), e.z() * e.x(), e.x() * e.y()};
      double u = rng.uniform() * (areas[0] + areas[1] + areas[2]);
      int k = 0;
      while (k < 2 && u >= areas[k]) u -= areas[k++];
      const double side = rng.uniform() < 0.5 ? -1.0 : 1.0;
      for (int i = 0; i < 3; ++i) out.p[i] = (rng.uniform() - 0.5) * e[i];
      out.p[k] = 0.5 * side * e[k];
      out.n = Eigen::Vector3d::Zero();
      out.n[k] = side;
      break;
    }
    case ShapeType::kCylinder: {
      const double r = s.radius, h = s.length;
      const double side_area = 2.0 * M_PI * r * h, cap_area = M_PI * r * r;
      const double u = rng.uniform() * (side_area + 2.0 * cap_area);
      const double phi = 2.0 * M_PI * rng.uniform();
      if (u < side_area) {
        out.n = Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
        out.p = r * out.n + Eigen::Vector3d(0.0, 0.0, (rng.uniform() - 0.5) * h);
      } else {
        const double zs = u < side_area + cap_area ? 1.0 : -1.0;
        const double rho = r * std::sqrt(rng.uniform());
        out.p = Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), 0.5 * zs * h);
        out.n = Eigen::Vector3d(0.0, 0.0, zs);
      }
      break;
    }
    case ShapeType::kMesh: break;  // sampled by the caller with a triangle table
  }
  return out;
}

// Cumulative triangle areas for area-uniform mesh sampling.
std::vector<double> triangle_cdf(const TriangleMesh& m) {
  std::vector<double> cdf(m.triangles.size());
  double acc = 0.0;
  for (size_t i = 0; i < m.triangles.size(); ++i) {
    const Eigen::Vector3i& t = m.triangles[i];
    const Eigen::Vector3d& a = m.vertices[t[0]];
    acc += 0.5 * (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a).norm();
    cdf[i] = acc;
  }
  return cdf;
}

SurfaceSample sample_mesh(const MeshSurface& mesh, const std::vector<double>& cdf, Rng& rng) {
  SurfaceSample out;
  const double u = rng.uniform() * cdf.back();
  const size_t i = std::min<size_t>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin(),
                                    cdf.size() - 1);
  const Eigen::Vector3i& t = mesh.mesh().triangles[i];
  double r1 = rng.uniform(), r2 = rng.uniform();
  if (r1 + r2 > 1.0) {
    r1 = 1.0 - r1;
    r2 = 1.0 - r2;
  }
  const auto& V = mesh.mesh().vertices;
  out.p = V[t[0]] + r1 * (V[t[1]] - V[t[0]]) + r2 * (V[t[2]] - V[t[0]]);
  out.n = mesh.face_normal(static_cast<int>(i));
  return out;
}

}  // namespace

LinkSurface::LinkSurface(const std::vector<Shape>& shapes) {
  for (const Shape& s : shapes) {
    if (!s.has_geometry()) continue;
    shapes_.push_back(s);
    parts_.push_back(Part{s.X_LS.inverse(), shape_bounds(s)});
    bounds_.extend(shape_bounds_in_link(s));
    area_ += shape_area(s);
  }
  if (shapes_.empty()) return;
  sphere_center_ = bounds_.center();
  // Radius: farthest corner of each shape's own bounds, seen from the centre.
  for (size_t i = 0; i < shapes_.size(); ++i)
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner =
          shapes_[i].X_LS * parts_[i].box_S.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
      sphere_radius_ = std::max(sphere_radius_, (corner - sphere_center_).norm());
    }
}

SurfacePoint LinkSurface::closest(const Eigen::Vector3d& p_LQ) const {
  SurfacePoint best;
  int best_i = -1;
  for (size_t i = 0; i < shapes_.size(); ++i) {
    const SurfacePoint sp = closest_on_shape(shapes_[i], parts_[i].X_SL * p_LQ);
    if (sp.signed_distance < best.signed_distance) {
      best = sp;
      best_i = static_cast<int>(i);
    }
  }
  if (best_i >= 0) {
    const Pose& X_LS = shapes_[best_i].X_LS;
    best.p = X_LS * best.p;
    best.n = X_LS.linear() * best.n;
  }
  return best;
}

double LinkSurface::signed_distance(const Eigen::Vector3d& p_LQ) const {
  double best = kInf;
  for (size_t i = 0; i < shapes_.size(); ++i)
    best = std::min(best, signed_distance_to_shape(shapes_[i], parts_[i].X_SL * p_LQ));
  return best;
}

double LinkSurface::penetration_depth(const Eigen::Vector3d& p_LQ, double known_depth) const {
  double depth = 0.0;
  for (size_t i = 0; i < shapes_.size(); ++i) {
    const Eigen::Vector3d p_S = parts_[i].X_SL * p_LQ;
    if (!parts_[i].box_S.contains(p_S)) continue;
    if (shapes_[i].type == ShapeType::kMesh) {
      depth = std::max(depth, shapes_[i].mesh->penetration_depth(p_S, std::max(depth, known_depth)));
      continue;
    }
    depth = std::max(depth, -signed_distance_to_shape(shapes_[i], p_S));
  }
  return depth;
}

std::vector<SurfaceSample> sample_surface(const LinkSurface& surface,
                                          const SurfaceSamplingParams& params, Rng& rng) {
  std::vector<SurfaceSample> out;
  const auto& shapes = surface.shapes();
  if (shapes.empty() || params.count <= 0) return out;
  std::vector<double> shape_cdf(shapes.size());
  std::vector<std::vector<double>> tri_cdf(shapes.size());
  double acc = 0.0;
  for (size_t i = 0; i < shapes.size(); ++i) {
    acc += shape_area(shapes[i]);
    shape_cdf[i] = acc;
    if (shapes[i].type == ShapeType::kMesh) tri_cdf[i] = triangle_cdf(shapes[i].mesh->mesh());
  }
  if (acc <= 0.0) return out;
  out.reserve(params.count);
  const long max_draws = static_cast<long>(params.count) * std::max(1, params.max_tries);
  for (long draw = 0; draw < max_draws && static_cast<int>(out.size()) < params.count; ++draw) {
    const double u = rng.uniform() * acc;
    const size_t i = std::min<size_t>(
        std::upper_bound(shape_cdf.begin(), shape_cdf.end(), u) - shape_cdf.begin(), shapes.size() - 1);
    const Shape& s = shapes[i];
    SurfaceSample sample = s.type == ShapeType::kMesh ? sample_mesh(*s.mesh, tri_cdf[i], rng)
                                                      : sample_shape(s, rng);
    sample.p = s.X_LS * sample.p;
    sample.n = s.X_LS.linear() * sample.n;
    sample.shape = static_cast<int>(i);
    if (params.drop_hidden && shapes.size() > 1) {
      bool hidden = false;
      for (size_t j = 0; j < shapes.size() && !hidden; ++j) {
        if (j == i) continue;
        hidden = signed_distance_to_shape(shapes[j], shapes[j].X_LS.inverse() * sample.p) < -1e-9;
      }
      if (hidden) continue;
    }
    out.push_back(sample);
  }
  return out;
}

}  // namespace gengrasp
