// Triangle meshes: the one mesh type of the hand, the simulator and the renderer's mesh building,
// plain data plus the whole-mesh operations they share. Topology (welding, closedness, pieces)
// is in mesh_topology.h, mass properties in mass_properties.h, reading files in mesh_io.h.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/common/pose.h"

namespace gengrasp {

// Vertices [m] and triangles (indices into vertices). Triangles wind counter-clockwise seen
// from outside, so (b - a) x (c - a) points out of the solid.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;

  bool empty() const { return triangles.empty(); }
};

// Axis-aligned bounds of the vertices (or points): Eigen's box, empty when there are none.
Eigen::AlignedBox3d bounds(const TriangleMesh& mesh);
Eigen::AlignedBox3d bounds(const std::vector<Eigen::Vector3d>& points);

// Total triangle area [m^2].
double mesh_area(const TriangleMesh& mesh);

// X_AB * mesh_B: the mesh's vertices moved from frame B into frame A (a mirroring X_AB also
// reverses the winding, so triangles keep facing out).
TriangleMesh transform_mesh(const Pose& X_AB, const TriangleMesh& mesh_B);

// Reverses every triangle's winding (after a mirroring scale, for instance).
void flip_winding(TriangleMesh& mesh);

// Appends `b` to `a` (b's indices shifted; no welding).
void append_mesh(TriangleMesh& a, const TriangleMesh& b);

// Closed box mesh with edge lengths `size` [m], centred at the origin (12 triangles).
TriangleMesh make_box_mesh(const Eigen::Vector3d& size);

// Lowest z of the mesh's vertices after moving it by X_WM.
double lowest_z(const TriangleMesh& mesh_M, const Pose& X_WM);

}  // namespace gengrasp
