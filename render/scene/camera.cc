#include "render/scene/camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

#include "core/common/error.h"

namespace gengrasp::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

double deg_to_rad(double d) { return d * kPi / 180.0; }

// A unit vector orthogonal to `f` that is as close as possible to `up`.
Eigen::Vector3d side_vector(const Eigen::Vector3d& f, const Eigen::Vector3d& up) {
  Eigen::Vector3d s = f.cross(up);
  if (s.norm() < 1e-9) s = f.cross(Eigen::Vector3d::UnitY());
  if (s.norm() < 1e-9) s = f.cross(Eigen::Vector3d::UnitX());
  return s.normalized();
}

bool parse_number(const std::string& item, double& out) {
  try {
    std::size_t used = 0;
    out = std::stod(item, &used);
    return used == item.size() && std::isfinite(out);
  } catch (const std::logic_error&) {
    return false;
  }
}

}  // namespace

Eigen::Matrix4d view_matrix(const Camera& camera) {
  Eigen::Vector3d f = camera.at - camera.from;
  f = f.norm() > 0 ? f.normalized() : Eigen::Vector3d(0, 0, -1);
  const Eigen::Vector3d s = side_vector(f, camera.up);
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = s.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V.block<3, 1>(0, 3) = -V.block<3, 3>(0, 0) * camera.from;
  return V;
}

Eigen::Matrix4d projection_matrix(const Camera& camera, double n, double f) {
  const double aspect =
      static_cast<double>(std::max(camera.width, 1)) / static_cast<double>(std::max(camera.height, 1));
  const double t = 1.0 / std::tan(deg_to_rad(camera.vertical_fov_deg) / 2.0);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = t / aspect;
  P(1, 1) = t;
  P(2, 2) = (f + n) / (n - f);
  P(2, 3) = 2.0 * f * n / (n - f);
  P(3, 2) = -1.0;
  return P;
}

std::pair<double, double> clip_range(const Camera& camera, const Eigen::AlignedBox3d& bounds) {
  if (camera.near_clip > 0 && camera.far_clip > camera.near_clip)
    return {camera.near_clip, camera.far_clip};
  double lo = 0.01, hi = 100.0;
  if (!bounds.isEmpty()) {
    const Eigen::Matrix4d V = view_matrix(camera);
    double dmin = std::numeric_limits<double>::infinity(), dmax = 0.0;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d c = bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
      const double d = -(V * c.homogeneous()).z();
      dmin = std::min(dmin, d);
      dmax = std::max(dmax, d);
    }
    if (dmax > 0) {
      hi = dmax * 1.05 + 1e-3;
      lo = std::max(dmin * 0.95, hi / 1000.0);
    }
  }
  if (camera.near_clip > 0) lo = camera.near_clip;
  if (camera.far_clip > lo) hi = camera.far_clip;
  if (hi <= lo) hi = lo * 1000.0;
  return {lo, hi};
}

Eigen::Vector3d project_to_pixel(const Camera& camera, const Eigen::Vector3d& p_W) {
  const Eigen::Vector4d eye = view_matrix(camera) * p_W.homogeneous();
  const Eigen::Vector4d clip = projection_matrix(camera, 0.01, 100.0) * eye;
  const double w = std::abs(clip.w()) > 1e-12 ? clip.w() : 1e-12;
  const double x = (clip.x() / w + 1.0) * 0.5 * camera.width;
  const double y = (1.0 - clip.y() / w) * 0.5 * camera.height;
  return {x, y, -eye.z()};
}

Camera fit_camera(const Eigen::AlignedBox3d& bounds, const FitCameraParams& params) {
  const Eigen::AlignedBox3d box =
      bounds.isEmpty() ? Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-0.5),
                                             Eigen::Vector3d::Constant(0.5))
                       : bounds;
  const Eigen::Vector3d centre = box.center();
  const double radius = std::max(0.5 * box.diagonal().norm(), 1e-3);
  const double aspect = static_cast<double>(std::max(params.width, 1)) /
                        static_cast<double>(std::max(params.height, 1));
  const double vfov = deg_to_rad(params.vertical_fov_deg);
  const double hfov = 2.0 * std::atan(std::tan(vfov / 2.0) * aspect);
  const double distance = params.margin * radius / std::sin(std::min(vfov, hfov) / 2.0);
  Eigen::Vector3d dir = params.view_direction;
  dir = dir.norm() > 0 ? dir.normalized() : Eigen::Vector3d(1, 0, 0);
  Camera c;
  c.at = centre;
  c.from = centre + distance * dir;
  c.up = params.up;
  c.vertical_fov_deg = params.vertical_fov_deg;
  c.width = params.width;
  c.height = params.height;
  return c;
}

std::pair<int, int> parse_image_size(const std::string& text, const std::string& what) {
  const std::size_t x = text.find_first_of("xX");
  auto parse_side = [&](const std::string& s) {
    double v = 0;
    if (s.empty() || !parse_number(s, v) || v != std::floor(v))
      throw InputError(what, "'" + text + "' is not WxH (e.g. 640x480)");
    if (v < 16 || v > 8192)
      throw InputError(what, "each side of '" + text + "' must be within 16..8192 pixels");
    return static_cast<int>(v);
  };
  if (x == std::string::npos) throw InputError(what, "'" + text + "' is not WxH (e.g. 640x480)");
  return {parse_side(text.substr(0, x)), parse_side(text.substr(x + 1))};
}

void parse_camera_view(const std::string& text, const std::string& what, Camera& camera) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double d = 0;
    if (!parse_number(item, d)) throw InputError(what, "'" + item + "' is not a number");
    v.push_back(d);
  }
  if (v.size() != 6 && v.size() != 9)
    throw InputError(what, "expected from_x,from_y,from_z,at_x,at_y,at_z[,up_x,up_y,up_z], got " +
                               std::to_string(v.size()) + " values");
  const Eigen::Vector3d from(v[0], v[1], v[2]), at(v[3], v[4], v[5]);
  if ((from - at).norm() < 1e-9) throw InputError(what, "look-from and look-at are the same point");
  if (v.size() == 9) {
    const Eigen::Vector3d up(v[6], v[7], v[8]);
    if (up.norm() < 1e-9) throw InputError(what, "the up vector must not be zero");
    if (up.normalized().cross((at - from).normalized()).norm() < 1e-6)
      throw InputError(what, "the up vector must not point along the line of sight");
    camera.up = up.normalized();
  }
  camera.from = from;
  camera.at = at;
}

std::string camera_view_text(const Camera& camera) {
  char text[256];
  const Eigen::Vector3d up = camera.up.normalized();
  std::snprintf(text, sizeof text, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", camera.from.x(), camera.from.y(),
                camera.from.z(), camera.at.x(), camera.at.y(), camera.at.z(), up.x(), up.y(), up.z());
  return text;
}

}  // namespace gengrasp::render
