// PCD files (Point Cloud Library format, v0.5-0.7), read and written without
// pcl_io (which links VTK).
//
// Reading: header keywords VERSION, FIELDS, SIZE, TYPE, COUNT (default 1),
// WIDTH, HEIGHT (default 1), VIEWPOINT (tx ty tz qw qx qy qz; default
// identity), POINTS and DATA ascii | binary | binary_compressed (LZF).
// Fields x, y, z are required; normal_x/y/z are read when all three exist;
// any other field (rgb, rgba, curvature, padding "_", ...) is skipped. Fields
// of any numeric TYPE/SIZE are converted to float. Binary data is
// little-endian, as PCL writes it. Organised clouds keep WIDTH x HEIGHT and
// their NaNs. VIEWPOINT becomes PointCloud::X_WC (see point_cloud.h).
// Every malformed, truncated or inconsistent file throws InputError naming
// the file and the problem.
#pragma once

#include <string>

#include "core/cloud/point_cloud.h"

namespace gengrasp {

enum class PcdEncoding { kAscii, kBinary, kBinaryCompressed };

struct PcdWriteOptions {
  PcdEncoding encoding = PcdEncoding::kBinary;  // DATA binary by default
  bool write_normals = true;                    // normal_x/y/z when the cloud has normals
};

// Parses the bytes of a PCD file; `name` is used in messages.
PointCloud parse_pcd(const std::string& bytes, const std::string& name);

// Reads a PCD file (whole file in memory).
PointCloud read_pcd(const std::string& path);

// The bytes of a PCD file holding `cloud`: fields x y z (+ normals),
// WIDTH/HEIGHT as in the cloud, VIEWPOINT from X_WC.
std::string encode_pcd(const PointCloud& cloud, const PcdWriteOptions& options = {});

}  // namespace gengrasp
