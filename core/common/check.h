// Checks that stay on (issue 20). assert() vanishes in Release and in the sanitizer build
// (-DNDEBUG), so a wrong argument size reached forward kinematics unchecked. These stay in
// every build, cheap enough for hot paths (one predictable branch), after Pinocchio's
// PINOCCHIO_CHECK_ARGUMENT_SIZE and Drake's DRAKE_DEMAND. A failed check is a program error,
// not an input error: it throws std::logic_error naming the file, the line and the condition
// (exit 1), never InputError (exit 2), so it is not mistaken for a user's mistake.
#pragma once

#include <cstddef>
#include <string>

namespace gengrasp::detail {

[[noreturn]] void check_failed(const char* condition, const std::string& message, const char* file, int line);
[[noreturn]] void size_check_failed(long long size, long long expected, const char* what, const char* file, int line);

}  // namespace gengrasp::detail

// GENGRASP_CHECK(condition, message): an invariant or a precondition.
#define GENGRASP_CHECK(condition, message)                                            \
  do {                                                                                \
    if (!(condition)) ::gengrasp::detail::check_failed(#condition, message, __FILE__, __LINE__); \
  } while (false)

// GENGRASP_CHECK_ARGUMENT_SIZE(size, expected, what): an argument's size, both printed.
#define GENGRASP_CHECK_ARGUMENT_SIZE(size, expected, what)                                              \
  do {                                                                                                  \
    if (static_cast<long long>(size) != static_cast<long long>(expected))                               \
      ::gengrasp::detail::size_check_failed(static_cast<long long>(size), static_cast<long long>(expected), \
                                            what, __FILE__, __LINE__);                                  \
  } while (false)
