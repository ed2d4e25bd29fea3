// Bounding-volume hierarchy over a triangle mesh: nearest ray hits (the depth
// camera), crossings counts (inside tests), box queries (decomposition) and closest points
// (the hand's and the objects' signed distances, MeshSurface). The one hierarchy of the project.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <vector>

#include "core/geometry/closest_point.h"
#include "core/geometry/triangle_mesh.h"

namespace gengrasp {

class TriangleBvh {
 public:
  // Builds the hierarchy (median split on the longest axis, up to 4
  // triangles per leaf). The mesh is copied.
  explicit TriangleBvh(TriangleMesh mesh);

  struct Hit {
    double t = 0.0;                                  // distance along the (unit) direction
    int triangle = -1;                               // index into mesh().triangles
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit geometric normal of that triangle
  };

  // Nearest hit with 0 < t < t_max along origin + t * dir; false when none.
  // A triangle is hit from either side (no culling).
  bool intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max,
                 Hit* hit) const;

  // Distances (t > 0) of all hits along the ray, sorted.
  void all_hits(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                std::vector<double>* ts) const;

  // Inside test for a closed mesh: parity of crossings along three fixed
  // oblique directions, majority vote.
  bool contains(const Eigen::Vector3d& p) const;

  // The triangles whose bounds overlap the box (indices into mesh().triangles).
  void triangles_overlapping(const Eigen::AlignedBox3d& box, std::vector<int>* triangles) const;

  struct Closest {
    int triangle = -1;                                 // index into mesh().triangles; -1: empty mesh
    TriangleFeature feature = TriangleFeature::kFace;  // where on that triangle
    Eigen::Vector3d point = Eigen::Vector3d::Zero();   // the closest surface point
    double distance_squared = std::numeric_limits<double>::infinity();
  };

  // Closest point of the mesh to p. Among triangles at the same distance the lowest index wins,
  // so the answer does not depend on how the hierarchy split the mesh. `seed` (a triangle index,
  // -1 for none), when near p, prunes the search early. Allocates nothing.
  Closest closest(const Eigen::Vector3d& p, int seed = -1) const;

  const TriangleMesh& mesh() const { return mesh_; }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int first = 0;   // leaf: first triangle in order_; inner: index of the left child
    int count = 0;   // leaf: number of triangles; inner: 0 (right child follows left's subtree)
    int right = -1;  // inner: index of the right child
  };
  struct Tri {
    Eigen::Vector3d v0, e1, e2;
  };
  int build(int begin, int end, std::vector<Eigen::Vector3d>& centroids, int depth);
  template <typename Visit>
  void traverse(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max,
                Visit&& visit) const;

  TriangleMesh mesh_;
  std::vector<Tri> tris_;    // in mesh_'s triangle order
  std::vector<int> order_;   // leaf triangle indices
  std::vector<Node> nodes_;
};

}  // namespace gengrasp
