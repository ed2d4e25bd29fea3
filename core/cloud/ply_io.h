// PLY files (Stanford polygon format), vertices only.
//
// Formats ascii 1.0, binary_little_endian 1.0 and binary_big_endian 1.0.
// The "vertex" element must have scalar properties x, y, z (any PLY numeric
// type: char/int8, uchar/uint8, short/int16, ushort/uint16, int/int32,
// uint/uint32, float/float32, double/float64); nx, ny, nz are read as normals
// when all three exist, red, green, blue (or diffuse_red, ...) as colours
// (integers 0-255, 16-bit integers scaled, floats 0-1); other properties, list properties and other elements
// (faces, ...) are skipped. The result is unorganised with X_WC = identity
// (load_cloud applies a pose sidecar). Malformed or truncated files throw
// InputError naming the file and the problem.
#pragma once

#include <string>

#include "core/cloud/point_cloud.h"

namespace gengrasp {

// Parses the bytes of a PLY file; `name` is used in messages.
PointCloud parse_ply(const std::string& bytes, const std::string& name);

// Reads a PLY file (whole file in memory).
PointCloud read_ply(const std::string& path);

}  // namespace gengrasp
