#include "render/image/image_compare.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace gengrasp::render {

ImageCompareResult compare_images(const std::string& actual_path, const std::string& golden_path,
                                  const ImageCompareParams& params, const std::string& diff_path) {
  ImageCompareResult r;
  const cv::Mat a = cv::imread(actual_path, cv::IMREAD_COLOR);
  const cv::Mat g = cv::imread(golden_path, cv::IMREAD_COLOR);
  if (a.empty() || g.empty()) {
    r.message = (a.empty() ? actual_path : golden_path) + ": cannot read image";
    return r;
  }
  r.loaded = true;
  if (a.size() != g.size()) {
    r.message = actual_path + ": size " + std::to_string(a.cols) + "x" + std::to_string(a.rows) +
                " differs from golden " + golden_path + " (" + std::to_string(g.cols) + "x" +
                std::to_string(g.rows) + ")";
    return r;
  }
  r.same_size = true;
  cv::Mat diff;
  cv::absdiff(a, g, diff);
  std::vector<cv::Mat> channels;
  cv::split(diff, channels);
  cv::Mat max_diff = cv::max(channels[0], cv::max(channels[1], channels[2]));
  double max_value = 0;
  cv::minMaxLoc(max_diff, nullptr, &max_value);
  r.max_channel_difference = static_cast<int>(max_value);
  const int within = cv::countNonZero(max_diff <= params.channel_tolerance);
  r.matching_fraction = static_cast<double>(within) / static_cast<double>(a.total());
  r.passed = r.matching_fraction >= params.min_matching_fraction;
  if (!r.passed) {
    r.message = actual_path + ": " + std::to_string(r.matching_fraction * 100.0) +
                "% of pixels match " + golden_path + " within " +
                std::to_string(params.channel_tolerance) + ", need " +
                std::to_string(params.min_matching_fraction * 100.0) + "%";
    if (!diff_path.empty()) {
      cv::Mat vis;
      cv::normalize(max_diff, vis, 0, 255, cv::NORM_MINMAX);
      cv::imwrite(diff_path, vis);
    }
  }
  return r;
}

}  // namespace gengrasp::render
