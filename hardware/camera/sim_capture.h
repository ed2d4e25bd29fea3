// Capturing a scene with the simulated depth camera: build the object,
// settle it on the table, render the chosen viewpoint.
#pragma once

#include "core/cloud/point_cloud.h"
#include "hardware/camera/depth_camera.h"
#include "hardware/sim/mujoco/mjcf.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/settle.h"

namespace gengrasp::hardware {

struct CaptureOptions {
  DepthSensor sensor;           // 640x480, fx = fy = 525
  DepthNoise noise;             // the structured-light model of simulation.md
  sim::PhysicsOptions physics;  // for settling
  sim::SettleParams settle;
};

struct Capture {
  PointCloud cloud;              // organised, world coordinates, X_WC = camera pose
  DepthImage image;              // the depth image it came from
  DepthSensor sensor;            // its size and intrinsics
  sim::SettledObject settled;    // the object's pose on the table when seen
};

// The surfaces a camera sees: the object's visual mesh at X_WO and the table
// top box, in world coordinates.
TriangleMesh scene_surface(const sim::Scene& scene, const sim::ObjectModel& object, const Pose& X_WO);

// Renders camera `camera_index` of the scene with the object at `settled`.
// The noise is seeded by the scene's seed and the camera index. Throws
// InputError naming the scene for a camera index out of range.
Capture capture_view(const sim::Scene& scene, const sim::ObjectModel& object,
                     const sim::SettledObject& settled, int camera_index, const CaptureOptions& options = {});

// Builds the object, settles it and renders the camera.
Capture capture_scene(const sim::Scene& scene, int camera_index, const CaptureOptions& options = {});

}  // namespace gengrasp::hardware
