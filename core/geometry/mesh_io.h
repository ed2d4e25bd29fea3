// Reading triangle meshes from files (STL, OBJ, PLY, DAE and whatever else assimp reads): the
// one loader of the hand's link meshes and the simulator's object meshes.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/geometry/triangle_mesh.h"

namespace gengrasp {

// Reads every triangle of the file's scene with the node transforms applied, multiplies the
// vertices by `scale` (URDF's per-axis `scale`; a mirroring scale flips the winding) and
// welds shared vertices (exactly equal positions; zero-area triangles and unused vertices are
// kept, so a closed mesh with slivers stays closed: the hand's link surfaces drop them with
// remove_degenerate_triangles, mesh_topology.h, as their normals need). COLLADA files are
// turned z-up following their <up_axis> (a Y_UP file's y becomes z) and scaled by their
// <unit meter>; other formats are taken as written.
// Throws InputError naming the file when it cannot be read or holds no triangles.
TriangleMesh load_triangle_mesh(const std::string& path,
                                const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace gengrasp
