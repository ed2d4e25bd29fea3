// Mesh topology: welding shared vertices, closedness, and splitting a mesh into its pieces.
#pragma once

#include <algorithm>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace gengrasp {

// Merges vertices closer than `tolerance` [m] (exactly equal positions when 0: mesh files
// repeat the same numbers for a shared vertex), keeping each first occurrence in order, and
// drops triangles that then repeat a vertex. Vertices no triangle uses are kept.
TriangleMesh weld_vertices(const TriangleMesh& mesh, double tolerance = 0.0);

// Drops triangles of zero area and the vertices no triangle uses (a welded STL's leftovers).
TriangleMesh remove_degenerate_triangles(const TriangleMesh& mesh);

// Closedness: a mesh is watertight when every edge is shared by exactly two triangles that
// traverse it in opposite directions.
struct EdgeReport {
  int edges = 0;              // distinct edges
  int boundary_edges = 0;     // edges used by one triangle
  int nonmanifold_edges = 0;  // edges used by three or more triangles
  int misoriented_edges = 0;  // edges traversed twice in the same direction
  bool watertight() const { return bad() == 0; }
  int bad() const { return boundary_edges + nonmanifold_edges + misoriented_edges; }
  // Watertight but for a few stray defects (at most 0.05% of the edges, and
  // at most 32), as scanned meshes often have; the inside is still well defined.
  bool nearly_watertight() const { return bad() <= std::min(32, edges / 2000); }
};
EdgeReport check_edges(const TriangleMesh& mesh);

// A closed, consistently oriented surface (watertight and not empty), for which inside and
// outside are well defined.
bool is_closed(const TriangleMesh& mesh);

// The mesh split into its connected pieces, each with its own compact vertex
// list, ordered by their lowest triangle index (deterministic). Two triangles belong
// to the same piece when they share an edge that no other triangle uses and they
// are not back to back (opposite normals): so convex hulls that touch at a
// vertex, along an edge or face to face (as V-HACD writes them, welded) stay
// apart.
std::vector<TriangleMesh> connected_components(const TriangleMesh& mesh);

}  // namespace gengrasp
