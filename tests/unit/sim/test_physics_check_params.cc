// The physics check's parameters (--check-set) have ranges like every other parameter set.
#include <gtest/gtest.h>

#include "../expect_error.h"
#include "core/common/error.h"
#include "core/common/param_fields.h"
#include "hardware/sim/trial/physics_check.h"

using namespace gengrasp;

TEST(PhysicsCheckParams, TheDefaultsLieInTheirRangesAndAZeroDensityIsRefused) {
  sim::PhysicsCheckParams check;
  EXPECT_NO_THROW(apply_fields_json(sim::physics_check_fields(check), fields_to_json(sim::physics_check_fields(check)),
                                    "defaults"));
  EXPECT_THROW_MESSAGE(apply_field_assignment(sim::physics_check_fields(check), "proxy.density=0"), InputError,
                       "proxy.density");
}
