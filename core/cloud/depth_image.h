// Depth images and their back-projection into an organised point cloud.
//
// Formats read:
//  - PNG, 16-bit greyscale, one unit = `metres_per_unit` (default 1 mm, the
//    convention of Kinect/RealSense captures); 0 = no reading. Read with libpng.
//  - PFM ("Pf", one channel, 32-bit float, metres; the sign of the scale line
//    gives the byte order, rows stored bottom to top as the format defines).
//  - NumPy .npy (format 1.0-3.0, C order, shape (H, W) or (H, W, 1)), dtype
//    float32 or float64 in metres, or uint16 in units of `metres_per_unit`.
// Zero, negative, NaN and infinite depths are missing readings.
//
// A depth image alone has no geometry: back-projection needs the pinhole
// intrinsics fx, fy, cx, cy (pixels). u is the column, v the row, pixel
// centres at integer coordinates: p_C = z ((u - cx) / fx, (v - cy) / fy, 1)
// in the camera's optical frame (x right, y down, z forward).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/cloud/point_cloud.h"
#include "core/common/pose.h"

namespace gengrasp {

// The largest depth image read (a 4K depth camera has 8.3 million pixels).
constexpr std::uint32_t kMaxDepthImageSide = 16384;
constexpr std::size_t kMaxDepthImagePixels = std::size_t{32} << 20;

struct CameraIntrinsics {
  double fx = 0, fy = 0;  // focal lengths, pixels
  double cx = 0, cy = 0;  // principal point, pixels
  // Focal lengths positive and everything finite.
  bool valid() const;
};

struct DepthImage {
  std::uint32_t width = 0, height = 0;
  std::vector<float> depth;  // metres, row-major, width * height values
  float at(std::uint32_t u, std::uint32_t v) const { return depth[std::size_t(v) * width + u]; }
};

DepthImage read_depth_png(const std::string& path, double metres_per_unit = 0.001);
DepthImage read_depth_pfm(const std::string& path);
DepthImage read_depth_npy(const std::string& path, double metres_per_unit = 0.001);

// Writes a 16-bit greyscale PNG of round(depth / metres_per_unit), missing or
// out-of-range depths as 0 (atomically).
void save_depth_png(const std::string& path, const DepthImage& image,
                    double metres_per_unit = 0.001);

struct DepthRange {
  double min_depth = 0.0;                                       // metres; nearer is missing
  double max_depth = std::numeric_limits<double>::infinity();   // metres; farther is missing
};

// The organised cloud (width x height, NaN where there is no reading) of the
// image seen by a camera with intrinsics K at pose X_WC: p_W = X_WC * p_C.
// Throws InputError (naming `name`) for invalid intrinsics.
PointCloud depth_to_cloud(const DepthImage& image, const CameraIntrinsics& K, const Pose& X_WC,
                          const std::string& name, const DepthRange& range = {});

// "fx,fy,cx,cy" (command-line form). Throws InputError naming `what`.
CameraIntrinsics parse_intrinsics(const std::string& text, const std::string& what);

// {"fx": .., "fy": .., "cx": .., "cy": ..} (extra keys ignored). Throws InputError.
CameraIntrinsics read_intrinsics_json(const std::string& path);

}  // namespace gengrasp
