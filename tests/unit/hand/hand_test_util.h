// Helpers shared by the hand tests: temporary folders, small files, the two hands' paths.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>

#include "core/common/error.h"
#include "../common/shared_data.h"
#include "../test_files.h"

namespace gengrasp::test {

using ::gengrasp::test_files::TempDir;  // tests/unit/test_files.h

inline std::string bundled_hand_path() {
  return std::string(GENGRASP_SOURCE_DIR) + "/assets/hands/five_finger/five_finger.urdf";
}

inline std::string allegro_path() {
  return testdata::shared_path(testdata::kAllegroUrdf);
}

// A URDF document around `body` (links and joints).
inline std::string robot(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + body + "</robot>\n";
}

// The message of the InputError `f` throws ("" when it does not throw one).
inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Unit cube [-0.5, 0.5]^3 as OBJ text (outward faces).
inline std::string cube_obj() {
  return "# unit cube\n"
         "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv -0.5 0.5 -0.5\nv 0.5 0.5 -0.5\n"
         "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv -0.5 0.5 0.5\nv 0.5 0.5 0.5\n"
         "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
}

}  // namespace gengrasp::test
