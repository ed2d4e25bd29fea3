// Internal to hardware/sim: a loaded MuJoCo model and its data. Include only
// from .cc files; public headers stay free of MuJoCo.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "core/common/pose.h"

namespace gengrasp::sim {

// While one lives, MuJoCo's warnings on this thread are not printed (they are still recorded in
// each simulation's data: MjHandle::warnings). For trials whose warnings are reported otherwise
// (the physics check's stand-in trials).
class QuietMujocoWarnings {
 public:
  QuietMujocoWarnings();
  ~QuietMujocoWarnings();
  QuietMujocoWarnings(const QuietMujocoWarnings&) = delete;
  QuietMujocoWarnings& operator=(const QuietMujocoWarnings&) = delete;
};

class MjHandle {
 public:
  // Compiles MJCF text (through MuJoCo's virtual file system, no temporary
  // files). Throws InputError naming `where` with MuJoCo's message.
  MjHandle(const std::string& xml, const std::string& where);
  ~MjHandle();
  MjHandle(const MjHandle&) = delete;
  MjHandle& operator=(const MjHandle&) = delete;

  mjModel* m = nullptr;
  mjData* d = nullptr;

  // Ids by name; -1 when absent.
  int body(const std::string& name) const;
  int geom(const std::string& name) const;
  int joint(const std::string& name) const;
  int actuator(const std::string& name) const;

  // Pose of a body's frame in the world (after mj_forward / mj_step).
  Pose body_pose(int body_id) const;
  // Linear and angular speed of a free body (from its free joint's qvel).
  double linear_speed(int free_joint) const;
  double angular_speed(int free_joint) const;
  // Sets a free joint's pose (qpos) and zeroes its velocity.
  void set_free_pose(int free_joint, const Pose& X);

  // Warnings MuJoCo raised while this handle stepped (texts; empty when none).
  std::vector<std::string> warnings() const;
  // MuJoCo found a bad acceleration and reset the whole state (its "bad qacc" warning).
  bool blew_up() const;
};

}  // namespace gengrasp::sim
