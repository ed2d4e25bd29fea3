// Primitive shapes as triangle meshes, in their own frame (URDF conventions:
// box, sphere and cylinder centred at the origin, cylinder along z).
#pragma once

#include <Eigen/Core>

#include "core/common/pose.h"
#include "render/scene/arrow.h"
#include "render/scene/coordinate_frame.h"
#include "render/scene/display_mesh.h"

namespace gengrasp::render {

struct Tessellation {
  int slices = 32;  // around the axis (>= 3)
  int stacks = 16;  // from pole to pole of a sphere (>= 2)
};

// Box of full side lengths `size`, flat normals.
DisplayMesh make_box(const Eigen::Vector3d& size, const Color& color = colors::kGrey);
DisplayMesh make_sphere(double radius, const Color& color = colors::kGrey,
                         const Tessellation& t = {});
// Closed cylinder along z from -length/2 to +length/2.
DisplayMesh make_cylinder(double radius, double length, const Color& color = colors::kGrey,
                           const Tessellation& t = {});
// Cylinder of `length` along z with hemispherical caps (total length + 2 radius).
DisplayMesh make_capsule(double radius, double length, const Color& color = colors::kGrey,
                          const Tessellation& t = {});
// Closed cone along z: base disc at z = 0, apex at z = length.
DisplayMesh make_cone(double radius, double length, const Color& color = colors::kGrey,
                       const Tessellation& t = {});

// An arrow's shaft and head as one mesh.
DisplayMesh make_arrow_mesh(const Arrow& arrow, const Tessellation& t = {});
// A coordinate frame's three arrows (x red, y green, z blue) with vertex colours.
DisplayMesh make_frame_mesh(const CoordinateFrame& frame, const Tessellation& t = {});

// The mesh with vertices and normals moved by X_AB (mesh given in B, result in A); the
// arguments in the order of core's transform_mesh(X, mesh) (core/geometry/triangle_mesh.h).
DisplayMesh transform_mesh(const Pose& X_AB, const DisplayMesh& mesh_B);

}  // namespace gengrasp::render
