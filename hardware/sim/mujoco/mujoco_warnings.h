// How many MuJoCo warnings this process has printed (outside QuietMujocoWarnings scopes; each is
// also recorded in its simulation's outcome). Tests fail on any they did not expect, as MuJoCo's
// own tests do (tests/unit/mujoco_warning_check.h).
#pragma once

#include <cstdint>

namespace gengrasp::sim {

std::uint64_t printed_mujoco_warnings();

}  // namespace gengrasp::sim
