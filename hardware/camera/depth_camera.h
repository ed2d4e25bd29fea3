// Simulated structured-light depth camera, rendered without GL: rays are cast
// against a triangle BVH of the scene and the sensor's noise is applied.
//
// Noise model (simulation.md, after Nguyen, Izadi & Lovell 2012, "Modeling
// Kinect sensor noise"): each pixel's ray is jittered laterally by a normal
// offset (sigma 0.8 px), the depth gets axial noise of sigma
// 0.0012 + 0.0019 (z - 0.4)^2 m, is quantised in disparity (1/8 px of a
// 7.5 cm baseline, as a Kinect-class sensor), and pixels whose surface is
// seen at more than 75 degrees from its normal return nothing. Seeded: the
// image is a pure function of the scene, the pose and the generator's state.
//
// Images and clouds use core's types (core/cloud/depth_image.h): depth along
// the optical axis in metres, NaN where nothing returns.
#pragma once

#include <cstdint>

#include "core/cloud/depth_image.h"
#include "core/cloud/point_cloud.h"
#include "core/common/pose.h"
#include "core/common/random.h"
#include "core/geometry/triangle_bvh.h"

namespace gengrasp::hardware {

// The sensor: image size and pinhole intrinsics (pixel centres at integer
// coordinates), as simulation.md fixes them.
struct DepthSensor {
  std::uint32_t width = 640;
  std::uint32_t height = 480;
  CameraIntrinsics K{525.0, 525.0, 319.5, 239.5};  // fx, fy, cx, cy in px
};

struct DepthNoise {
  bool enabled = true;              // false: exact depth (tests, ground truth)
  double axial_base = 0.0012;       // m, axial sigma at the offset distance
  double axial_quadratic = 0.0019;  // m per m^2 of (z - axial_offset)^2
  double axial_offset = 0.4;        // m
  double lateral_sigma = 0.8;       // px, ray jitter in u and v
  double baseline = 0.075;          // m, projector-camera baseline (quantisation)
  double disparity_step = 0.125;    // px, disparity resolution; 0: no quantisation
  double max_incidence_deg = 75.0;  // grazing surfaces beyond this return nothing
  double min_range = 0.3;           // m, depth below which nothing returns
  double max_range = 4.0;           // m, depth beyond which nothing returns
};

// Axial sigma at depth z (m).
double axial_sigma(const DepthNoise& noise, double z);

// Renders the depth of `world` (triangles in world coordinates) seen from
// X_WC. `rng` seeds one stream per image row, so the result does not depend
// on how rows are scheduled.
DepthImage render_depth(const TriangleBvh& world, const Pose& X_WC, const DepthSensor& sensor,
                        const DepthNoise& noise, Rng& rng);

}  // namespace gengrasp::hardware
