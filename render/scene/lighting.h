// Lighting shared by the backends, so they shade the same scene alike: an
// ambient term and one directional light fixed to the camera (a headlight).
#pragma once

#include <Eigen/Core>

namespace gengrasp::render {

struct Lighting {
  float ambient = 0.35f;  // fraction of a surface's colour seen without light
  float diffuse = 0.7f;   // weight of the Lambert term max(0, n . l)
  // Direction towards the light in the camera's eye frame (x right, y up,
  // +z back towards the viewer): above and left of the camera.
  Eigen::Vector3f direction_eye{-0.35f, 0.5f, 1.0f};
};

}  // namespace gengrasp::render
