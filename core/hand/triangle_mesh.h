// Triangle meshes: plain data plus the few whole-mesh operations the hand layer needs.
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
};

// Axis-aligned bounds of the vertices (empty box for an empty mesh).
Eigen::AlignedBox3d mesh_bounds(const TriangleMesh& mesh);

// Total triangle area [m^2].
double mesh_area(const TriangleMesh& mesh);

// Signed enclosed volume [m^3]; positive for a closed mesh with outward triangles.
double mesh_volume(const TriangleMesh& mesh);

// Merges vertices at identical positions (STL files repeat them per triangle), drops
// triangles that repeat a vertex or have zero area, and drops unused vertices.
TriangleMesh weld_vertices(const TriangleMesh& mesh);

// True when every edge is used by exactly two triangles, once in each direction: a closed,
// consistently oriented surface, for which inside/outside is well defined.
bool is_closed(const TriangleMesh& mesh);

// X_AB * mesh_B: the mesh's vertices moved from frame B into frame A.
TriangleMesh transform_mesh(const Pose& X_AB, const TriangleMesh& mesh_B);

// Reverses every triangle's winding (after a mirroring scale, for instance).
void flip_winding(TriangleMesh& mesh);

// Closed box mesh with edge lengths `size` [m], centred at the origin (12 triangles).
TriangleMesh make_box_mesh(const Eigen::Vector3d& size);

}  // namespace gengrasp
