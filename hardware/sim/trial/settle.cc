#include "hardware/sim/trial/settle.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "hardware/sim/mujoco/mujoco_handle.h"

namespace gengrasp::sim {

double lowest_point(const ObjectModel& object, const Pose& X_WO) {
  double z = 1e300;
  for (const auto& piece : object.pieces) z = std::min(z, lowest_z(piece, X_WO));
  return z;
}

void check_placement(const Scene& scene, const ObjectModel& object, const SettleParams& params) {
  const double z = lowest_point(object, scene.X_WO);
  if (z < -params.penetration_tolerance)
    throw InputError(scene.path, "object pose puts it " + std::to_string(-z * 1000) +
                                     " mm inside the table (its lowest point must be at z >= 0)");
  // Dropped from higher than this it would fall for seconds and bounce off the table.
  if (!std::isfinite(z) || z > params.max_drop_height)
    throw InputError(scene.path, "object pose puts its lowest point " + std::to_string(z) +
                                     " m above the table (at most " + std::to_string(params.max_drop_height) + " m)");
  const Eigen::Vector3d c = scene.X_WO * object.com;
  const Eigen::Vector2d d = (c.head<2>() - scene.table.center).cwiseAbs();
  if ((d.array() > 0.5 * scene.table.size.array()).any())
    throw InputError(scene.path, "object's centre of mass is not above the table top");
}

SettledObject settle_object(const Scene& scene, const ObjectModel& object, const PhysicsOptions& physics,
                            const SettleParams& params) {
  check_placement(scene, object, params);
  MjcfParts parts;
  add_table_and_object(scene, object, scene.X_WO, parts);
  MjHandle world(assemble_mjcf(parts, physics, "settle"), scene.path);
  const int body = world.body(kObjectBody);
  const int joint = world.joint("object_free");
  mj_forward(world.m, world.d);
  SettledObject out;
  double slow_since = -1.0;
  // Counted in steps, not simulated time: MuJoCo resets the time to 0 when the simulation
  // becomes unstable, and a loop on time alone would never end.
  const long max_steps = static_cast<long>(std::ceil(params.max_time / world.m->opt.timestep)) + 1;
  for (long step = 0; step < max_steps && world.d->time < params.max_time; ++step) {
    mj_step(world.m, world.d);
    const bool slow = world.linear_speed(joint) < params.linear_speed &&
                      world.angular_speed(joint) < params.angular_speed;
    if (!slow) {
      slow_since = -1.0;
    } else if (slow_since < 0) {
      slow_since = world.d->time;
    } else if (world.d->time - slow_since >= params.rest_time) {
      out.at_rest = true;
      break;
    }
  }
  out.X_WO = world.body_pose(body);
  out.time = world.d->time;
  out.lowest_z = lowest_point(object, out.X_WO);
  const Eigen::Vector2d c = (out.X_WO * object.com).head<2>() - scene.table.center;
  if ((c.cwiseAbs().array() > 0.5 * scene.table.size.array()).any())
    throw InputError(scene.path, "object rolled off the table while settling");
  return out;
}

}  // namespace gengrasp::sim
