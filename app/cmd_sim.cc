// `gengrasp sim capture`: the simulated depth camera's view of a scene.
// (`gengrasp sim trial`: a grasp tried in MuJoCo, see register_sim_commands.)
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.h"
#include "core/cloud/cloud_io.h"
#include "core/common/error.h"
#include "hardware/camera/sim_capture.h"
#include "hardware/sim/scene.h"

namespace gengrasp::app {
namespace {

struct CaptureArgs {
  std::string scene;
  std::string out;
  int camera = 0;
  bool exact = false;
  bool json = false;
};

void run_capture(const CaptureArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const sim::Scene scene = sim::load_scene(a.scene);
  hardware::CaptureOptions options;
  options.noise.enabled = !a.exact;
  const hardware::Capture c = hardware::capture_scene(scene, a.camera, options);
  save_pcd(a.out, c.cloud);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t finite = 0;
  for (const auto& p : c.cloud.points) finite += is_finite_point(p);
  const auto X_WO = pose_to_array(c.settled.X_WO);
  const auto X_WC = pose_to_array(c.cloud.X_WC);
  if (a.json) {
    nlohmann::json j = {{"scene", a.scene},
                        {"out", a.out},
                        {"camera", a.camera},
                        {"width", c.cloud.width},
                        {"height", c.cloud.height},
                        {"finite_points", finite},
                        {"X_WC", std::vector<double>(X_WC.begin(), X_WC.end())},
                        {"X_WO", std::vector<double>(X_WO.begin(), X_WO.end())},
                        {"settle_time_s", c.settled.time},
                        {"at_rest", c.settled.at_rest},
                        {"wall_s", secs}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("wrote %s: %u x %u organised, %zu points (%.1f%% of pixels), camera %d\n", a.out.c_str(),
                c.cloud.width, c.cloud.height, finite, 100.0 * finite / c.cloud.size(), a.camera);
    std::printf("object %s settled in %.2f s%s at p (%.4f, %.4f, %.4f) q (%.4f, %.4f, %.4f, %.4f)\n",
                scene.object.name.c_str(), c.settled.time, c.settled.at_rest ? "" : " (still moving)",
                X_WO[0], X_WO[1], X_WO[2], X_WO[3], X_WO[4], X_WO[5], X_WO[6]);
  }
  if (!c.settled.at_rest)
    std::cerr << "gengrasp: warning: the object had not come to rest when the view was taken\n";
  set_exit_code(0);
}

}  // namespace

void register_sim_commands(CLI::App& app) {
  CLI::App* sim = app.add_subcommand("sim", "simulated world: depth camera views and grasp trials (MuJoCo)");
  sim->require_subcommand(1);

  auto cap = std::make_shared<CaptureArgs>();
  CLI::App* c = sim->add_subcommand(
      "capture", "settle the scene's object on the table and write the depth camera's view as PCD "
                 "(world coordinates, table top at z = 0, camera pose in VIEWPOINT)");
  c->add_option("SCENE", cap->scene, "scene file (JSON, see hardware/sim/README.md)")->required();
  c->add_option("-o,--out", cap->out, "output .pcd")->required();
  c->add_option("--camera", cap->camera, "index of the scene's camera, from 0")->capture_default_str();
  c->add_flag("--exact", cap->exact, "no sensor noise (ground-truth depth)");
  c->add_flag("--json", cap->json, "print a JSON report");
  c->callback([cap]() { run_capture(*cap); });
}

}  // namespace gengrasp::app
