// One piece of a link's geometry: a URDF box, cylinder, sphere or mesh, placed in the link.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "core/common/pose.h"
#include "core/hand/mesh_surface.h"
#include "core/hand/surface_point.h"

namespace gengrasp {

enum class ShapeType { kBox, kCylinder, kSphere, kMesh };

// "box", "cylinder", "sphere", "mesh".
const char* shape_type_name(ShapeType type);

struct Shape {
  ShapeType type = ShapeType::kBox;
  Pose X_LS = Pose::Identity();                         // shape frame S in the link frame L
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();   // kBox: edge lengths [m]
  double radius = 0.0;                                  // kCylinder, kSphere [m]
  double length = 0.0;                                  // kCylinder: along z, centred [m]
  std::string mesh_uri;                                 // kMesh: filename as written
  std::string mesh_path;                                // kMesh: resolved file, "" if missing
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones(); // kMesh: URDF `scale`
  std::shared_ptr<const MeshSurface> mesh;              // kMesh: scaled, in S; null if missing

  // False only for a mesh whose file was not found (loaded with allow_missing_meshes).
  bool has_geometry() const { return type != ShapeType::kMesh || mesh != nullptr; }
};

// Closest point of the shape's surface to p_SQ (in the shape frame); negative inside.
SurfacePoint closest_on_shape(const Shape& shape, const Eigen::Vector3d& p_SQ);

// Signed distance only; for meshes the same cost as closest_on_shape.
double signed_distance_to_shape(const Shape& shape, const Eigen::Vector3d& p_SQ);

// Tight axis-aligned bounds in the shape frame (empty for a missing mesh).
Eigen::AlignedBox3d shape_bounds(const Shape& shape);

// Axis-aligned bounds in the link frame.
Eigen::AlignedBox3d shape_bounds_in_link(const Shape& shape);

// Surface area [m^2].
double shape_area(const Shape& shape);

}  // namespace gengrasp
