// Test helpers for errors that must say what is wrong.
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

// Expects `statement` to throw std::invalid_argument whose message contains `part`.
#define EXPECT_INVALID_ARGUMENT(statement, part)                                  \
  do {                                                                            \
    try {                                                                         \
      statement;                                                                  \
      ADD_FAILURE() << #statement " did not throw";                               \
    } catch (const std::invalid_argument& e) {                                    \
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what(); \
    }                                                                             \
  } while (false)
