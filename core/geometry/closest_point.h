// The closest point of a triangle to a point, and which of its features (face, edge, vertex)
// that point lies on: the building block of the mesh's closest-point and signed-distance
// queries (TriangleBvh::closest, MeshSurface).
#pragma once

#include <Eigen/Core>

namespace gengrasp {

// Which feature of a triangle a closest point lies on.
enum class TriangleFeature { kFace, kVertexA, kVertexB, kVertexC, kEdgeAB, kEdgeBC, kEdgeCA };

// Closest point of triangle (a, b, c) to p, and the feature it lies on (Voronoi regions).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                    TriangleFeature* feature = nullptr);

}  // namespace gengrasp
