// Third-party data (the Allegro hand, PCL scans, YCB meshes) lives beside the
// repository in GENGRASP_SHARED_DIR: ../shared unless set with cmake -D, or at run
// time by the environment variable of that name. A clone on its own has none:
// tests that read it skip, saying what they needed.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace gengrasp::testdata {

inline std::string shared_data_dir() {
  const char* env = std::getenv("GENGRASP_SHARED_DIR");
  return env && *env ? std::string(env) : std::string(GENGRASP_SHARED_DIR);
}

inline std::string shared_path(const std::string& relative) { return shared_data_dir() + "/" + relative; }

inline const char* kAllegroUrdf = "assets/hands/allegro_right/allegro_hand_right.urdf";
inline const char* kMilkScan = "assets/scans/milk_cartoon_all_small_clorox.pcd";

}  // namespace gengrasp::testdata

// Skips the test (with the reason printed) when GENGRASP_SHARED_DIR/relative is absent.
#define GENGRASP_REQUIRE_SHARED(relative)                                               \
  do {                                                                                 \
    const std::string gengrasp_needed_ = ::gengrasp::testdata::shared_path(relative);     \
    if (!std::filesystem::exists(gengrasp_needed_))                                    \
      GTEST_SKIP() << "needs " << gengrasp_needed_ << " (third-party data, not here)"; \
  } while (false)
