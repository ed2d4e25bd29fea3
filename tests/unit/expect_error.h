// EXPECT_THROW_MESSAGE(statement, Type, needle): `statement` throws a `Type` whose what() contains
// `needle`, so a test of a refusal checks that it is the refusal meant (EXPECT_THROW passes for any
// error of the type, a wrong one included).
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <string>

#define EXPECT_THROW_MESSAGE(statement, Type, needle)                                                  \
  do {                                                                                                 \
    try {                                                                                              \
      statement;                                                                                       \
      ADD_FAILURE() << #statement " threw nothing";                                                    \
    } catch (const Type& error_) {                                                                     \
      EXPECT_NE(std::string(error_.what()).find(needle), std::string::npos)                            \
          << #statement " threw \"" << error_.what() << "\", not one saying \"" << (needle) << "\"";   \
    } catch (const std::exception& error_) {                                                           \
      ADD_FAILURE() << #statement " threw another type than " #Type ": " << error_.what();            \
    }                                                                                                  \
  } while (0)
