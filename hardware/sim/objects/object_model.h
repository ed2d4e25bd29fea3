// A graspable object for simulation: what a scene asks for (ObjectSpec) and
// what the simulator and the camera use (ObjectModel).
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/convex_decomposition.h"
#include "core/geometry/triangle_mesh.h"

namespace gengrasp::sim {

// Default density for objects without a known mass (kg/m^3), after
// simulation.md ("a density of about 400-600 kg/m^3").
constexpr double kDefaultDensity = 500.0;

// Contact friction of the object (and the table), after DexGraspBench.
struct Friction {
  double sliding = 0.6;     // tangential coefficient
  double torsional = 0.02;  // m
  double rolling = 0.0001;  // m
};

// An object as a scene file describes it. Exactly one of `mesh` and
// `procedural` is set; paths are absolute (resolved against the file's folder).
struct ObjectSpec {
  std::string where;       // file that described it, for messages
  std::string name;        // for messages and the MuJoCo model; from the file or procedural name
  std::string mesh;        // visual mesh (OBJ/STL/PLY)
  std::vector<std::string> collision;  // files of convex pieces (each split into connected pieces)
  std::string procedural;  // name of a procedural object (procedural_object.h)
  std::map<std::string, double> params;  // procedural parameters overriding the defaults
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // mesh units to metres, per axis
  std::optional<double> mass;      // kg
  std::optional<double> density;   // kg/m^3 (used when mass is absent)
  Friction friction;
  DecompositionParams decomposition;  // for meshes without convex pieces
};

struct ObjectModel {
  std::string name;
  TriangleMesh visual;               // surface the camera sees, object frame O
  std::vector<TriangleMesh> pieces;  // convex collision pieces (hull meshes), frame O
  double mass = 0.0;            // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // centre of mass in O
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about com, axes of O, kg m^2
  double volume = 0.0;          // m^3 of the solid
  Friction friction;
  bool decomposed = false;      // pieces came from convex_decomposition()
};

// Loads meshes, splits or makes convex pieces and computes the mass
// properties. Throws InputError naming the file for a missing or unreadable
// mesh, a mesh without a collision file that is not watertight, a collision
// file without solid pieces, or a non-positive mass or density.
ObjectModel build_object(const ObjectSpec& spec);

}  // namespace gengrasp::sim
