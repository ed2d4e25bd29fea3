#include "core/hand/shape.h"

#include <cmath>
#include <limits>

#include "core/hand/primitive_distance.h"

namespace gengrasp {

const char* shape_type_name(ShapeType type) {
  switch (type) {
    case ShapeType::kBox: return "box";
    case ShapeType::kCylinder: return "cylinder";
    case ShapeType::kSphere: return "sphere";
    case ShapeType::kMesh: return "mesh";
  }
  return "?";
}

SurfacePoint closest_on_shape(const Shape& shape, const Eigen::Vector3d& p_SQ) {
  switch (shape.type) {
    case ShapeType::kBox: return closest_on_box(0.5 * shape.box_size, p_SQ);
    case ShapeType::kCylinder: return closest_on_cylinder(shape.radius, 0.5 * shape.length, p_SQ);
    case ShapeType::kSphere: return closest_on_sphere(shape.radius, p_SQ);
    case ShapeType::kMesh:
      if (shape.mesh) return shape.mesh->closest(p_SQ);
      return SurfacePoint{};
  }
  return SurfacePoint{};
}

double signed_distance_to_shape(const Shape& shape, const Eigen::Vector3d& p_SQ) {
  switch (shape.type) {
    case ShapeType::kBox: return signed_distance_box(0.5 * shape.box_size, p_SQ);
    case ShapeType::kCylinder:
      return signed_distance_cylinder(shape.radius, 0.5 * shape.length, p_SQ);
    case ShapeType::kSphere: return p_SQ.norm() - shape.radius;
    case ShapeType::kMesh: return closest_on_shape(shape, p_SQ).signed_distance;
  }
  return std::numeric_limits<double>::infinity();
}

Eigen::AlignedBox3d shape_bounds(const Shape& shape) {
  switch (shape.type) {
    case ShapeType::kBox: return {-0.5 * shape.box_size, 0.5 * shape.box_size};
    case ShapeType::kCylinder: {
      const Eigen::Vector3d h(shape.radius, shape.radius, 0.5 * shape.length);
      return {-h, h};
    }
    case ShapeType::kSphere: {
      const Eigen::Vector3d h = Eigen::Vector3d::Constant(shape.radius);
      return {-h, h};
    }
    case ShapeType::kMesh:
      if (shape.mesh) return shape.mesh->bounds();
      return Eigen::AlignedBox3d();
  }
  return Eigen::AlignedBox3d();
}

Eigen::AlignedBox3d shape_bounds_in_link(const Shape& shape) {
  Eigen::AlignedBox3d out;
  if (shape.type == ShapeType::kMesh) {
    if (shape.mesh)
      for (const Eigen::Vector3d& v : shape.mesh->mesh().vertices) out.extend(shape.X_LS * v);
    return out;
  }
  if (shape.type == ShapeType::kSphere) {
    const Eigen::Vector3d c = shape.X_LS.translation();
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(shape.radius);
    return {c - h, c + h};
  }
  const Eigen::AlignedBox3d box = shape_bounds(shape);
  for (int i = 0; i < 8; ++i)
    out.extend(shape.X_LS * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  return out;
}

double shape_area(const Shape& shape) {
  switch (shape.type) {
    case ShapeType::kBox: {
      const Eigen::Vector3d& s = shape.box_size;
      return 2.0 * (s.x() * s.y() + s.y() * s.z() + s.z() * s.x());
    }
    case ShapeType::kCylinder:
      return 2.0 * M_PI * shape.radius * (shape.length + shape.radius);
    case ShapeType::kSphere: return 4.0 * M_PI * shape.radius * shape.radius;
    case ShapeType::kMesh: return shape.mesh ? shape.mesh->area() : 0.0;
  }
  return 0.0;
}

}  // namespace gengrasp
