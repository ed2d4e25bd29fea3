// Settling: the object is dropped from the scene's pose onto the table and
// simulated until it rests, so that the camera and the hand see a physically
// possible pose.
#pragma once

#include "core/common/pose.h"
#include "hardware/sim/mujoco/mjcf.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"

namespace gengrasp::sim {

struct SettleParams {
  double max_time = 4.0;       // s of simulated time at most
  double max_drop_height = 1.0;  // m: the object's lowest point at most this far above the table
  double rest_time = 0.3;      // s the object must stay slow to count as resting
  double linear_speed = 0.003; // m/s below which the object is slow
  double angular_speed = 0.05; // rad/s below which the object is slow
  double penetration_tolerance = 0.002;  // m the initial pose may sink into the table
};

struct SettledObject {
  Pose X_WO = Pose::Identity();  // object pose on the table after settling
  double time = 0.0;             // simulated seconds it took
  bool at_rest = false;          // false when max_time passed first (still moving)
  double lowest_z = 0.0;         // lowest point of the collision pieces, m (about 0)
};

// Throws InputError naming the scene when the object's pose puts it inside
// the table (deeper than the tolerance) or not above the table top.
void check_placement(const Scene& scene, const ObjectModel& object, const SettleParams& params = {});

// Checks the placement, then simulates table and object (physics of
// `physics`) until the object rests. Deterministic. Throws InputError when
// the object rolls off the table.
SettledObject settle_object(const Scene& scene, const ObjectModel& object,
                            const PhysicsOptions& physics = {}, const SettleParams& params = {});

// Lowest z over the convex pieces of `object` at pose X_WO.
double lowest_point(const ObjectModel& object, const Pose& X_WO);

}  // namespace gengrasp::sim
