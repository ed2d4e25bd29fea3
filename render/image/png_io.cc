#include "render/image/png_io.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace gengrasp::render {

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw InputError(path, "cannot write an empty or malformed image");
  const cv::Mat rgba(image.height, image.width, CV_8UC4, const_cast<std::uint8_t*>(image.rgba.data()));
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  std::vector<unsigned char> bytes;
  // Fixed compression settings: the same image always gives the same bytes.
  const std::vector<int> flags{cv::IMWRITE_PNG_COMPRESSION, 6};
  if (!cv::imencode(".png", bgr, bytes, flags)) throw InputError(path, "PNG encoding failed");
  write_file_atomic(path, std::string(bytes.begin(), bytes.end()));
}

Image read_png(const std::string& path) {
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw InputError(path, "cannot read image");
  cv::Mat rgba;
  cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
  Image out(rgba.cols, rgba.rows);
  for (int y = 0; y < rgba.rows; ++y)
    std::copy(rgba.ptr<std::uint8_t>(y), rgba.ptr<std::uint8_t>(y) + rgba.cols * 4, out.pixel(0, y));
  return out;
}

}  // namespace gengrasp::render
