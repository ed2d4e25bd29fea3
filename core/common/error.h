// Errors caused by user input (files, options). Internal invariants use assert.
//
// Every loader throws InputError with a message that names the file and what
// is wrong; the program prints it and exits non-zero, never crashes.
#pragma once

#include <stdexcept>
#include <string>

namespace gengrasp {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  // "FILE: what" — the conventional form of a loader's message.
  InputError(const std::string& file, const std::string& what)
      : std::runtime_error(file + ": " + what) {}
};

}  // namespace gengrasp
