// Triangle meshes for simulation: loading (OBJ/STL/PLY through assimp),
// welding, closedness checks, connected components and mass properties.
//
// Faces are counter-clockwise seen from outside (outward normals). Public
// header: Eigen and std only.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "core/common/pose.h"

namespace gengrasp::sim {

struct TriMesh {
  std::vector<Eigen::Vector3d> vertices;  // metres, in the mesh's own frame
  std::vector<Eigen::Vector3i> faces;     // vertex indices, counter-clockwise from outside

  bool empty() const { return faces.empty(); }
};

// Axis-aligned bounds of the vertices.
struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
  void add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool valid() const { return (hi.array() >= lo.array()).all(); }
  Eigen::Vector3d size() const { return hi - lo; }
  Eigen::Vector3d center() const { return 0.5 * (lo + hi); }
};

// Loads every mesh of an OBJ, STL or PLY file (node transforms applied),
// triangulated, with coincident vertices welded. `scale` multiplies the
// coordinates (file units to metres). Throws InputError naming the file when
// it is missing, unreadable or holds no triangles.
TriMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

// Merges vertices closer than `tolerance` (exact duplicates when 0) and drops
// faces that become degenerate.
TriMesh weld_vertices(const TriMesh& mesh, double tolerance = 0.0);

// Appends `b` to `a` (no welding).
void append_mesh(TriMesh& a, const TriMesh& b);

// Every vertex moved by X (X * v).
TriMesh transformed(const TriMesh& mesh, const Pose& X);

Bounds bounds(const TriMesh& mesh);
Bounds bounds(const std::vector<Eigen::Vector3d>& points);

// Closedness: a mesh is watertight when every edge is shared by exactly two
// faces that traverse it in opposite directions.
struct EdgeReport {
  int edges = 0;              // distinct edges
  int boundary_edges = 0;     // edges used by one face
  int nonmanifold_edges = 0;  // edges used by three or more faces
  int misoriented_edges = 0;  // edges traversed twice in the same direction
  bool watertight() const {
    return bad() == 0;
  }
  int bad() const { return boundary_edges + nonmanifold_edges + misoriented_edges; }
  // Watertight but for a few stray defects (at most 0.05% of the edges, and
  // at most 32), as scanned meshes often have; the inside is still well defined.
  bool nearly_watertight() const { return bad() <= std::min(32, edges / 2000); }
};
EdgeReport check_edges(const TriMesh& mesh);

// The mesh split into its connected pieces, each with its own compact vertex
// list, ordered by their lowest face index (deterministic). Two faces belong
// to the same piece when they share an edge that no other face uses and they
// are not back to back (opposite normals): so convex hulls that touch at a
// vertex, along an edge or face to face (as V-HACD writes them, welded) stay
// apart.
std::vector<TriMesh> connected_components(const TriMesh& mesh);

// Volume, centre of mass and inertia of a closed mesh of uniform density.
// reference: D. Eberly, "Polyhedral Mass Properties (Revisited)", 2002
// (divergence theorem over the faces' tetrahedra).
struct MassProperties {
  double volume = 0.0;                                     // m^3 (signed: < 0 when inside out)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();           // centre of mass, mesh frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       // about com, for density 1 (kg m^2 per kg/m^3)
};
MassProperties mass_properties(const TriMesh& mesh);

// Mass properties of several solids of the same density taken together
// (pieces are assumed not to overlap much).
MassProperties combine(const std::vector<MassProperties>& parts);

// Lowest z of the mesh's vertices after moving it by X.
double lowest_z(const TriMesh& mesh, const Pose& X);

}  // namespace gengrasp::sim
