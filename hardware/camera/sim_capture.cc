#include "hardware/camera/sim_capture.h"

#include "core/common/error.h"
#include "hardware/sim/objects/procedural_object.h"

namespace gengrasp::hardware {

TriangleMesh scene_surface(const sim::Scene& scene, const sim::ObjectModel& object, const Pose& X_WO) {
  TriangleMesh surface = transform_mesh(X_WO, object.visual);
  const sim::TableSpec& t = scene.table;
  const TriangleMesh table = make_box_mesh(Eigen::Vector3d(t.size.x(), t.size.y(), t.thickness));
  const Pose X_WT = make_pose(t.center.x(), t.center.y(), -0.5 * t.thickness, 1, 0, 0, 0);
  append_mesh(surface, transform_mesh(X_WT, table));
  return surface;
}

Capture capture_view(const sim::Scene& scene, const sim::ObjectModel& object, const sim::SettledObject& settled,
                     int camera_index, const CaptureOptions& options) {
  const int n = static_cast<int>(scene.cameras.size());
  if (camera_index < 0 || camera_index >= n)
    throw InputError(scene.path, "has no camera " + std::to_string(camera_index) + " (it has " +
                                     std::to_string(n) + ", numbered from 0)");
  const TriangleBvh bvh(scene_surface(scene, object, settled.X_WO));
  Rng rng = Rng::stream(scene.seed, static_cast<std::uint64_t>(camera_index));
  Capture c;
  c.settled = settled;
  const Pose X_WC = scene.cameras[camera_index].X_WC();
  c.sensor = options.sensor;
  c.image = render_depth(bvh, X_WC, options.sensor, options.noise, rng);
  c.cloud = depth_to_cloud(c.image, options.sensor.K, X_WC,
                           scene.path + " camera " + std::to_string(camera_index));
  return c;
}

Capture capture_scene(const sim::Scene& scene, int camera_index, const CaptureOptions& options) {
  if (camera_index < 0 || camera_index >= static_cast<int>(scene.cameras.size()))
    throw InputError(scene.path, "has no camera " + std::to_string(camera_index) + " (it has " +
                                     std::to_string(scene.cameras.size()) + ", numbered from 0)");
  const sim::ObjectModel object = sim::build_object(scene.object);
  const sim::SettledObject settled = sim::settle_object(scene, object, options.physics, options.settle);
  return capture_view(scene, object, settled, camera_index, options);
}

}  // namespace gengrasp::hardware
