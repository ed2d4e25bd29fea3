#include "hardware/camera/depth_camera.h"

#include <cmath>
#include <limits>

namespace gengrasp::hardware {

double axial_sigma(const DepthNoise& noise, double z) {
  const double d = z - noise.axial_offset;
  return noise.axial_base + noise.axial_quadratic * d * d;
}

DepthImage render_depth(const TriangleBvh& world, const Pose& X_WC, const DepthSensor& sensor,
                        const DepthNoise& noise, Rng& rng) {
  const CameraIntrinsics& K = sensor.K;
  DepthImage img;
  img.width = sensor.width;
  img.height = sensor.height;
  img.depth.assign(static_cast<size_t>(img.width) * img.height, std::numeric_limits<float>::quiet_NaN());
  const Eigen::Matrix3d R_WC = X_WC.rotation();
  const Eigen::Vector3d p_WC = X_WC.translation();
  const double cos_max = std::cos(noise.max_incidence_deg * M_PI / 180.0);
  const std::uint64_t seed = rng.next();
  for (std::uint32_t v = 0; v < img.height; ++v) {
    Rng row = Rng::stream(seed, v);
    for (std::uint32_t u = 0; u < img.width; ++u) {
      // Draw the same numbers for every pixel, hit or not, so streams stay aligned.
      const double du = row.normal(), dv = row.normal(), dz = row.normal();
      double su = u, sv = v;
      if (noise.enabled) su += noise.lateral_sigma * du, sv += noise.lateral_sigma * dv;
      const Eigen::Vector3d ray_C((su - K.cx) / K.fx, (sv - K.cy) / K.fy, 1.0);
      const double ray_len = ray_C.norm();  // distance per metre of depth
      const Eigen::Vector3d dir_W = R_WC * (ray_C / ray_len);
      TriangleBvh::Hit hit;
      if (!world.intersect(p_WC, dir_W, 1.01 * noise.max_range * ray_len, &hit)) continue;
      // Incidence: angle between the surface normal and the ray back to the camera.
      if (std::abs(hit.normal.dot(dir_W)) < cos_max) continue;
      double z = hit.t / ray_len;  // depth along the optical axis
      if (noise.enabled) {
        z += axial_sigma(noise, z) * dz;
        if (noise.disparity_step > 0 && z > 0) {
          const double fb = K.fx * noise.baseline;
          const double disparity = std::round(fb / z / noise.disparity_step) * noise.disparity_step;
          if (disparity <= 0) continue;
          z = fb / disparity;
        }
      }
      if (z < noise.min_range || z > noise.max_range) continue;
      img.depth[static_cast<size_t>(v) * img.width + u] = static_cast<float>(z);
    }
  }
  return img;
}

}  // namespace gengrasp::hardware
