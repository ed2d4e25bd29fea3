// Golden-image comparison for snapshot tests: per-channel tolerance and a
// required fraction of matching pixels; on failure the actual image and a
// difference image are written beside the report.
#pragma once

#include <string>

namespace gengrasp::render {

struct ImageCompareParams {
  int channel_tolerance = 16;        // |a - b| allowed per 8-bit channel
  double min_matching_fraction = 0.995;  // fraction of pixels within tolerance
};

struct ImageCompareResult {
  bool loaded = false;        // both images could be read
  bool same_size = false;
  double matching_fraction = 0.0;
  int max_channel_difference = 0;
  bool passed = false;
  std::string message;        // why it failed, naming the files
};

// Compares two PNG (or any OpenCV-readable) images. When `diff_path` is not
// empty and the comparison fails, writes a difference image there.
ImageCompareResult compare_images(const std::string& actual_path, const std::string& golden_path,
                                  const ImageCompareParams& params = {},
                                  const std::string& diff_path = "");

}  // namespace gengrasp::render
