// EXPECT_THROW_MESSAGE(statement, Type, needle): `statement` throws a `Type` whose what() contains
// `needle`, so a test of a refusal checks that it is the refusal meant (EXPECT_THROW passes for any
// error of the type, a wrong one included). Like every EXPECT_, it takes `<< context`.
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <string>

namespace gengrasp::expect_detail {

template <typename Type, typename Statement>
::testing::AssertionResult throws_message(Statement&& statement, const std::string& needle, const char* text,
                                          const char* type_name) {
  try {
    statement();
  } catch (const Type& error) {
    if (std::string(error.what()).find(needle) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << text << " threw \"" << error.what() << "\", not one saying \"" << needle
                                         << "\"";
  } catch (const std::exception& error) {
    return ::testing::AssertionFailure() << text << " threw another type than " << type_name << ": " << error.what();
  }
  return ::testing::AssertionFailure() << text << " threw nothing";
}

}  // namespace gengrasp::expect_detail

#define EXPECT_THROW_MESSAGE(statement, Type, needle) \
  EXPECT_TRUE(::gengrasp::expect_detail::throws_message<Type>([&] { statement; }, (needle), #statement, #Type))
