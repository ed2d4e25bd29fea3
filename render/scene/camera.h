// A pinhole camera for every backend: look-from, look-at, up, vertical field of
// view and image size. Matrices follow OpenGL's eye convention (x right, y up,
// looking down -z) so the OSMesa and VTK backends frame the same picture.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <utility>

namespace gengrasp::render {

struct Camera {
  Eigen::Vector3d from{0.6, 0.45, 0.35};  // eye position, world frame (metres)
  Eigen::Vector3d at{0.0, 0.0, 0.0};      // point looked at, world frame
  Eigen::Vector3d up{0.0, 0.0, 1.0};      // world direction shown upwards
  double vertical_fov_deg = 40.0;
  int width = 640;   // pixels
  int height = 480;  // pixels
  // Clipping distances in metres; 0: chosen from the scene's bounds.
  double near_clip = 0.0;
  double far_clip = 0.0;

  friend bool operator==(const Camera& a, const Camera& b) {
    return a.from == b.from && a.at == b.at && a.up == b.up &&
           a.vertical_fov_deg == b.vertical_fov_deg && a.width == b.width &&
           a.height == b.height && a.near_clip == b.near_clip && a.far_clip == b.far_clip;
  }
};

// World -> eye transform (OpenGL convention), as gluLookAt builds it.
Eigen::Matrix4d view_matrix(const Camera& camera);
// Eye -> clip perspective projection (as gluPerspective).
Eigen::Matrix4d projection_matrix(const Camera& camera, double near_clip, double far_clip);
// The camera's clipping range: its own when set, otherwise tight around `bounds`
// (near never below far / 1000). An empty box gives (0.01, 100).
std::pair<double, double> clip_range(const Camera& camera, const Eigen::AlignedBox3d& bounds);

// World point -> pixel (x right, y down, origin top-left) and eye depth (> 0 in front).
Eigen::Vector3d project_to_pixel(const Camera& camera, const Eigen::Vector3d& p_W);

struct FitCameraParams {
  Eigen::Vector3d view_direction{1.0, 0.75, 0.6};  // from the bounds' centre towards the eye
  Eigen::Vector3d up{0.0, 0.0, 1.0};
  double vertical_fov_deg = 40.0;
  int width = 640;
  int height = 480;
  double margin = 1.1;  // > 1 leaves space around the bounding sphere
};

// A camera that sees the whole of `bounds` (its bounding sphere) from
// `view_direction`. An empty box is treated as the unit cube around the origin.
Camera fit_camera(const Eigen::AlignedBox3d& bounds, const FitCameraParams& params = {});

// Parses "WxH" (e.g. 800x600; each 16..8192). Throws InputError naming `what`.
std::pair<int, int> parse_image_size(const std::string& text, const std::string& what);
// Parses "from_x,from_y,from_z,at_x,at_y,at_z" into camera.from/at, and with three
// more numbers "...,up_x,up_y,up_z" camera.up, keeping the rest. Throws InputError
// naming `what` when malformed, when from == at, or for a zero up or one along the sight.
void parse_camera_view(const std::string& text, const std::string& what, Camera& camera);
// The camera's view as --camera takes it ("from,at,up", nine numbers to 0.1 mm and 1e-4):
// what the viewer's `c` prints, so a view found by hand can be rendered headless.
std::string camera_view_text(const Camera& camera);

}  // namespace gengrasp::render
