// Loading views from files, whatever their format, and saving them as PCD.
//
// load_cloud dispatches on the extension (case-insensitive):
//   .pcd              PCD ascii / binary / binary_compressed (pcd_io.h)
//   .ply              PLY vertices, ascii / binary (ply_io.h)
//   .png              16-bit depth image, millimetres by default (depth_image.h)
//   .pfm, .npy        float depth image in metres (.npy also uint16 in mm)
//
// Sidecar files beside FILE = DIR/STEM.EXT (read when present and
// CloudLoadOptions::read_sidecars):
//   DIR/STEM.pose.json    camera pose X_WC, any format:
//                         {"X_WC": [x, y, z, qw, qx, qy, qz]}, or
//                         {"X_WC": [[4x4 row-major rigid matrix]]}, or
//                         {"p": [x, y, z], "q": [qw, qx, qy, qz]}.
//                         For PCD/PLY it replaces the VIEWPOINT (points are not
//                         moved: X_WC is the camera in the file's frame); for a
//                         depth image the back-projected points are moved into
//                         W by it.
//   DIR/STEM.camera.json  depth images: {"fx", "fy", "cx", "cy"} in pixels and
//                         optionally "depth_scale" (metres per PNG/uint16 unit).
// Options override sidecars. A depth image without intrinsics is an error.
#pragma once

#include <optional>
#include <string>

#include "core/cloud/depth_image.h"
#include "core/cloud/pcd_io.h"
#include "core/cloud/point_cloud.h"
#include "core/common/pose.h"

namespace gengrasp {

struct CloudLoadOptions {
  std::optional<CameraIntrinsics> intrinsics;  // depth images; overrides STEM.camera.json
  std::optional<Pose> X_WC;                    // camera pose; overrides sidecar and VIEWPOINT
  std::optional<double> depth_scale;           // metres per unit of 16-bit depth (default 0.001)
  DepthRange depth_range;                      // depth images: readings outside are missing
  bool read_sidecars = true;                   // look for STEM.pose.json / STEM.camera.json
  bool allow_empty = false;                    // a file with no points is an error unless set
};

// Loads a view. Throws InputError naming the file for a missing or unreadable
// file, an unknown extension, a malformed/truncated file, a depth image
// without intrinsics, or (unless allow_empty) a file with no points.
PointCloud load_cloud(const std::string& path, const CloudLoadOptions& options = {});

// Writes `cloud` as PCD, atomically (binary by default, VIEWPOINT = X_WC).
void save_pcd(const std::string& path, const PointCloud& cloud,
              const PcdWriteOptions& options = {});

// DIR/STEM + suffix for path DIR/STEM.EXT, e.g. ("a/v.png", ".pose.json") -> "a/v.pose.json".
std::string sidecar_path(const std::string& path, const std::string& suffix);

// Reads a camera pose file in any of the forms above. Throws InputError.
Pose read_pose_json(const std::string& path);

// Writes {"X_WC": [x, y, z, qw, qx, qy, qz]} atomically.
void save_pose_json(const std::string& path, const Pose& X_WC);

}  // namespace gengrasp
