#include "core/cloud/cloud_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/common/json_input.h"
#include "core/cloud/ply_io.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace gengrasp {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

nlohmann::json read_json(const std::string& path) {
  return read_json_file(path);
}

std::vector<double> numbers(const nlohmann::json& j, const std::string& path, const char* key) {
  std::vector<double> v;
  if (!j.is_array()) throw InputError(path, std::string("'") + key + "' must be an array");
  for (const auto& x : j) {
    if (x.is_array()) {
      for (const auto& y : x) {
        if (!y.is_number()) throw InputError(path, std::string("'") + key + "' holds a non-number");
        v.push_back(y.get<double>());
      }
    } else if (x.is_number()) {
      v.push_back(x.get<double>());
    } else {
      throw InputError(path, std::string("'") + key + "' holds a non-number");
    }
  }
  for (double d : v)
    if (!std::isfinite(d)) throw InputError(path, std::string("'") + key + "' holds a non-finite value");
  return v;
}

Pose pose_from_values(const std::vector<double>& v, const std::string& path) {
  if (v.size() == 16) {
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) M(r, c) = v[r * 4 + c];
    if (!is_rigid(M, 1e-4)) throw InputError(path, "X_WC is not a rigid transform");
    Pose X = Pose::Identity();
    // Re-orthonormalise the rotation read with limited precision.
    X.linear() = Eigen::Quaterniond(Eigen::Matrix3d(M.topLeftCorner<3, 3>())).normalized().toRotationMatrix();
    X.translation() = M.topRightCorner<3, 1>();
    return X;
  }
  if (v.size() != 7) throw InputError(path, "X_WC needs 7 values (x y z qw qx qy qz) or a 4x4 matrix");
  const double qn = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (qn < 1e-9) throw InputError(path, "X_WC has a zero quaternion");
  return make_pose(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
}

bool exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

PointCloud load_depth(const std::string& path, const std::string& ext,
                      const CloudLoadOptions& options, const Pose& X_WC) {
  std::optional<CameraIntrinsics> K = options.intrinsics;
  std::optional<double> scale = options.depth_scale;
  const std::string camera_path = sidecar_path(path, ".camera.json");
  if (options.read_sidecars && exists(camera_path)) {
    if (!K) K = read_intrinsics_json(camera_path);
    const nlohmann::json j = read_json(camera_path);
    if (!scale && j.contains("depth_scale")) {
      if (!j["depth_scale"].is_number()) throw InputError(camera_path, "'depth_scale' must be a number");
      scale = j["depth_scale"].get<double>();
    }
  }
  if (!K)
    throw InputError(path, "a depth image needs camera intrinsics fx, fy, cx, cy: write " +
                               camera_path + " or pass them (gengrasp: --intrinsics fx,fy,cx,cy)");
  const double metres_per_unit = scale.value_or(0.001);
  DepthImage image = ext == ".png"   ? read_depth_png(path, metres_per_unit)
                     : ext == ".pfm" ? read_depth_pfm(path)
                                     : read_depth_npy(path, metres_per_unit);
  return depth_to_cloud(image, *K, X_WC, path, options.depth_range);
}

}  // namespace

std::string sidecar_path(const std::string& path, const std::string& suffix) {
  std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

Pose read_pose_json(const std::string& path) {
  const nlohmann::json j = read_json(path);
  if (!j.is_object()) throw InputError(path, "a pose file must be a JSON object");
  if (j.contains("X_WC")) return pose_from_values(numbers(j["X_WC"], path, "X_WC"), path);
  if (j.contains("p") && j.contains("q")) {
    std::vector<double> v = numbers(j["p"], path, "p");
    const std::vector<double> q = numbers(j["q"], path, "q");
    if (v.size() != 3 || q.size() != 4) throw InputError(path, "'p' needs 3 values and 'q' 4 (w x y z)");
    v.insert(v.end(), q.begin(), q.end());
    return pose_from_values(v, path);
  }
  throw InputError(path, "a pose file needs \"X_WC\" or \"p\" and \"q\"");
}

void save_pose_json(const std::string& path, const Pose& X_WC) {
  const auto a = pose_to_array(X_WC);
  nlohmann::json j;
  j["X_WC"] = std::vector<double>(a.begin(), a.end());
  write_file_atomic(path, j.dump(2) + "\n");
}

PointCloud load_cloud(const std::string& path, const CloudLoadOptions& options) {
  if (!exists(path)) throw InputError(path, "no such file");
  const std::string ext = lower_extension(path);
  std::optional<Pose> X_WC = options.X_WC;
  const std::string pose_path = sidecar_path(path, ".pose.json");
  if (!X_WC && options.read_sidecars && exists(pose_path)) X_WC = read_pose_json(pose_path);
  PointCloud cloud;
  if (ext == ".pcd") {
    cloud = read_pcd(path);
  } else if (ext == ".ply") {
    cloud = read_ply(path);
  } else if (ext == ".png" || ext == ".pfm" || ext == ".npy") {
    cloud = load_depth(path, ext, options, X_WC.value_or(Pose::Identity()));
  } else {
    throw InputError(path, "unknown point cloud format '" + ext +
                               "' (expected .pcd, .ply, or a depth image .png, .pfm, .npy)");
  }
  if (X_WC) cloud.X_WC = *X_WC;
  cloud.source = path;
  if (cloud.empty() && !options.allow_empty) throw InputError(path, "the cloud has no points");
  return cloud;
}

void save_pcd(const std::string& path, const PointCloud& cloud, const PcdWriteOptions& options) {
  write_file_atomic(path, encode_pcd(cloud, options));
}

}  // namespace gengrasp
