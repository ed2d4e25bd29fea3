// The scenes `gengrasp render KIND` draws into a PNG and `gengrasp view KIND`
// opens in a window: one list of kinds, their arguments and how each becomes
// a scene, shared by both commands (same inputs, same scene, same camera).
//
//   scene-test                          the built-in test scene
//   hand URDF [--joints N=V,...]        the hand's links posed by forward kinematics
//   cloud FILE                          a view's points coloured by height
//   demo DEMO_DIR [--view N]            the view, the hand at the grasp, contacts by link
//   receptive-field DEMO_DIR --link NAME [--view N]   F_i (Eq. 10) of one link
//   clusters MODEL [--cluster L]...     prototypes: members (red) against exemplar (black)
//   query MODEL CLOUD --link NAME [--grasp-view N]    a query density's kernels
//   candidates GRASPS.json [--count N]  the best grasp opaque, the next N translucent
//   trial TRIAL.json [--moment M]...    a simulated trial at its recorded moments
// Common: --size WxH, --camera from_x,from_y,from_z,at_x,at_y,at_z (default:
// fitted to the scene).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/learning/receptive_field.h"
#include "render/builders/cloud_builder.h"
#include "render/builders/picture.h"
#include "render/scene/camera.h"
#include "render/scene/scene.h"

namespace gengrasp::app {

// Every kind's arguments (each kind reads its own).
struct SceneArgs {
  std::string size = "640x480";
  std::string camera;  // from_x,from_y,from_z,at_x,at_y,at_z
  // hand
  std::string urdf;
  std::string joints;  // NAME=VALUE,...
  std::string wrist;   // x,y,z[,qw,qx,qy,qz]
  std::string wrist_link;
  std::vector<std::string> package_paths;
  double frames = 0.0;
  bool colour_by_link = false;
  // cloud
  std::string cloud;
  float point_size = render::CloudStyle{}.point_size;
  std::string cloud_colour = "file";  // cloud: "file" (its rgb when it has them) or "height"
  // demo, receptive-field
  std::string demo;
  int view = 0;
  std::string link;
  double delta = ReceptiveFieldParams{}.delta;
  double lambda = ReceptiveFieldParams{}.lambda;
  // clusters, query
  std::string model;
  std::string hand;  // URDF overriding the model's (or the trial's)
  std::vector<int> clusters;
  int grasp_view = -1;
  int kernels = 2000;
  int threads = 2;
  std::uint64_t seed = 1;
  // candidates
  std::string grasps;
  int count = 4;
  // trial
  std::string trial;
  std::vector<std::string> moments;
};

// A kind's scene (without its legend), the camera that frames it, and the legend
// (drawn into the picture's top-left corner by `render`, beside the window by `view`).
struct BuiltScene {
  render::Scene scene;
  render::Camera camera;
  std::vector<render::LegendLine> legend;
};

// Builds `kind`'s scene from its arguments. Throws InputError for bad input.
BuiltScene build_scene(const std::string& kind, const SceneArgs& args);

// A built picture framed as `render` frames it (--size, --camera), its legend kept apart.
BuiltScene from_picture(render::Picture picture, const SceneArgs& args);

// The scene with its legend drawn in, as `render` writes it.
render::Scene scene_with_legend(const BuiltScene& built);

// Adds a subcommand per kind to `parent`, each with its arguments, --size,
// --camera and the options `common` adds; parsing one calls run(kind, args).
void add_scene_kinds(CLI::App* parent, const std::function<void(CLI::App*)>& common,
                     const std::function<void(const std::string&, const SceneArgs&)>& run);

}  // namespace gengrasp::app
