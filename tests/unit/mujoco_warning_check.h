// Included by one source file of each test program that simulates: every test of the program fails
// on a MuJoCo warning it printed (an unstable simulation, a contact buffer overflow, ...) unless it
// is listed below with the reason, as MuJoCo's own tests fail on any warning. A listener notes the
// warnings printed during each test; the environment's tear-down fails for them, naming the tests
// (ctest runs each test in its own process, so the failure is that test's).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "hardware/sim/mujoco/mujoco_warnings.h"

namespace gengrasp::mujoco_check {

// Tests known to print a warning, with why.
inline const std::set<std::string>& tests_expected_to_warn() {
  static const std::set<std::string> names = {
      // The fingers close on air 10 cm short of the box and the pushes on the box make the
      // simulation unstable (QACC) at the 4 ms step: the trial runs again at 2 ms (grasp_trial.h),
      // and once more without reruns to see the blown-up outcome flagged.
      "Trial.SameGraspTenCentimetresAwayFails",
      // Provokes a warning on purpose, to see where it goes.
      "MuJoCo.WarningsGoToStderrNotALogFileInTheWorkingDirectory",
  };
  return names;
}

inline std::vector<std::string>& tests_that_warned() {
  static std::vector<std::string> names;
  return names;
}

class MujocoWarningListener : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo&) override { before_ = sim::printed_mujoco_warnings(); }
  void OnTestEnd(const ::testing::TestInfo& t) override {
    const std::string name = std::string(t.test_suite_name()) + "." + t.name();
    if (sim::printed_mujoco_warnings() > before_ && !tests_expected_to_warn().count(name))
      tests_that_warned().push_back(name);
  }
  std::uint64_t before_ = 0;
};

class MujocoWarningEnvironment : public ::testing::Environment {
  void TearDown() override {
    for (const std::string& name : tests_that_warned())
      ADD_FAILURE() << name << " printed a MuJoCo warning (see its output); fix the simulation or list the test in "
                    << "tests/unit/mujoco_warning_check.h with the reason";
  }
};

inline const bool mujoco_warning_check_registered = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new MujocoWarningListener);
  ::testing::AddGlobalTestEnvironment(new MujocoWarningEnvironment);
  return true;
}();

}  // namespace gengrasp::mujoco_check
