// A triangle mesh prepared for closest-point and signed-distance queries.
//
// The mesh's bounding-volume hierarchy (TriangleBvh) finds the closest triangle; the sign
// comes from angle-weighted pseudo-normals (Baerentzen & Aanaes, "Signed distance computation
// using the angle weighted pseudonormal", IEEE TVCG 2005), which is exact for closed,
// consistently oriented meshes. For open meshes (`closed()` false) the sign is the side of the
// nearest feature and only meaningful near the surface.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/geometry/closest_point.h"
#include "core/geometry/triangle_bvh.h"
#include "core/geometry/triangle_mesh.h"
#include "core/hand/surface_point.h"

namespace gengrasp {

class MeshSurface {
 public:
  // Builds the hierarchy and pseudo-normals; `mesh` should be welded and free of zero-area
  // triangles (weld_vertices, then remove_degenerate_triangles: mesh_topology.h).
  // With `distance_grid`, also samples the signed distance on a grid over the bounds (at
  // most 33 nodes per axis): queries then start from the nearest node's triangle, and
  // penetration_depth rejects points that are provably outside without a search (the signed
  // distance of a closed mesh is 1-Lipschitz). Costs about 36,000 queries to build.
  explicit MeshSurface(TriangleMesh mesh, bool distance_grid = false);

  const TriangleMesh& mesh() const { return bvh_.mesh(); }
  bool closed() const { return closed_; }
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  double area() const { return area_; }

  // Closest surface point to p (mesh frame), signed distance negative inside. Allocates nothing.
  SurfacePoint closest(const Eigen::Vector3d& p) const;

  // How deep p lies inside [m], 0 outside. Exact whenever the depth exceeds `known_depth`;
  // below it, any value in (0, depth] may come back for an inside point (a bound from the
  // distance grid, saving the search). So the result is > 0 exactly when p is inside, and
  // the maximum over points, passing the running maximum, is exact.
  double penetration_depth(const Eigen::Vector3d& p, double known_depth = 0.0) const;

  bool has_distance_grid() const { return !grid_sd_.empty(); }

  // Outward unit normal of triangle i.
  const Eigen::Vector3d& face_normal(int i) const { return face_normals_[i]; }

 private:
  void build_grid();
  // Closest point search starting from triangle `seed` (-1: none); the triangle found goes
  // to *triangle when given.
  SurfacePoint search(const Eigen::Vector3d& p, int seed, int* triangle) const;
  // Index of the grid node nearest to p; off the grid -1, or with `clamp` the nearest
  // border node. -1 without a grid.
  int nearest_node(const Eigen::Vector3d& p, bool clamp, Eigen::Vector3d* node_position) const;

  TriangleBvh bvh_;  // the mesh and its hierarchy
  std::vector<Eigen::Vector3d> face_normals_;
  std::vector<Eigen::Vector3d> edge_normals_;    // 3 per triangle: AB, BC, CA
  std::vector<Eigen::Vector3d> vertex_normals_;  // angle-weighted, per vertex
  Eigen::AlignedBox3d bounds_;
  double area_ = 0.0;
  bool closed_ = false;
  // Distance grid: node (i, j, k) at grid_origin_ + cell * (i, j, k), x fastest.
  Eigen::Vector3d grid_origin_ = Eigen::Vector3d::Zero();
  double grid_cell_ = 0.0;
  Eigen::Vector3i grid_dims_ = Eigen::Vector3i::Zero();
  std::vector<float> grid_sd_;
  std::vector<int> grid_triangle_;
};

}  // namespace gengrasp
