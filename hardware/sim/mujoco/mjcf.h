// MJCF text for MuJoCo worlds: the physics options of simulation.md, the
// table, the object as a free body of convex mesh geoms, and room for a hand.
#pragma once

#include <string>
#include <vector>

#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"

namespace gengrasp::sim {

// Physics settings, after DexGraspBench (simulation.md).
struct PhysicsOptions {
  double timestep = 0.004;     // s
  double impratio = 10.0;      // friction-to-normal impedance ratio
  int noslip_iterations = 2;   // noslip solver passes (removes creep in grasps)
  bool elliptic_cones = true;  // elliptic friction cones
  double gravity = 9.81;       // m/s^2, along -z
  int condim = 4;              // contact dimensionality: normal, 2 tangential, torsional
  // s, contact stiffness (solref time constant): two timesteps, the stiffest
  // MuJoCo advises. With its default 0.02 s (and even 0.01 s) a box held by the
  // bundled hand crept down its fingers at about 1 cm/s under these settings;
  // at 0.008 s it stays put (measured, tests/unit/sim/test_trial.cc).
  double contact_timeconst = 0.008;
  // Contact points and constraint rows MuJoCo preallocates: a stand-in object of hundreds of
  // pieces (view_proxy.h) needs more than one object's handful of hulls.
  int max_contacts = 400;
  int max_constraints = 2000;
};

// Pieces of MJCF that a world is assembled from; each is the inside of its element.
struct MjcfParts {
  std::string asset;
  std::string worldbody;
  std::string contact;
  std::string equality;
  std::string actuator;
  std::string sensor;
  std::vector<std::string> notes;  // what the writer changed or noticed, for the user
};

// Names used in the generated models.
inline constexpr const char* kObjectBody = "object";
inline constexpr const char* kTableGeom = "table";

// Adds the table (its top, the plane z = 0) and the object, a free body at
// X_WO with its mass, centre of mass and inertia and one mesh geom per convex
// piece (named object_piece_N), to `parts`.
void add_table_and_object(const Scene& scene, const ObjectModel& object, const Pose& X_WO,
                          MjcfParts& parts);

// The complete MJCF document.
std::string assemble_mjcf(const MjcfParts& parts, const PhysicsOptions& physics,
                          const std::string& model_name = "gengrasp");

// Number formatting for MJCF attributes: "%.9g" joined by spaces.
std::string mjcf_numbers(const double* values, int n);
std::string mjcf_vec(const Eigen::Vector3d& v);
// "w x y z" of the rotation of X.
std::string mjcf_quat(const Pose& X);

}  // namespace gengrasp::sim
