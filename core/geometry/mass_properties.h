// Volume, centre of mass and inertia of closed triangle meshes.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace gengrasp {

// Volume, centre of mass and inertia of a closed mesh of uniform density.
// reference: D. Eberly, "Polyhedral Mass Properties (Revisited)", 2002
// (divergence theorem over the triangles' tetrahedra).
struct MassProperties {
  double volume = 0.0;                                // m^3 (signed: < 0 when inside out)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // centre of mass, mesh frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about com, for density 1 (kg m^2 per kg/m^3)
};
MassProperties mass_properties(const TriangleMesh& mesh);

// Mass properties of several solids of the same density taken together
// (pieces are assumed not to overlap much).
MassProperties combine(const std::vector<MassProperties>& parts);

}  // namespace gengrasp
