// `gengrasp render KIND ... -o OUT.png`: headless pictures of scenes, drawn
// with OSMesa (no X server, no DISPLAY). Same inputs, same pixels.
//
//   render scene-test -o OUT.png              the built-in test scene
//   render hand URDF [--joints N=V,...]       the hand's links posed by forward kinematics
//   render cloud FILE                         a view's points coloured by height
//   render demo DEMO_DIR [--view N]           the view, the hand at the grasp, contacts by link
//   render receptive-field DEMO_DIR --link NAME [--view N]   F_i (Eq. 10) of one link
//   render clusters MODEL [--cluster L]...    prototypes: members (red) against exemplar (black)
//   render query MODEL CLOUD --link NAME [--grasp-view N]    a query density's kernels
//   render candidates GRASPS.json [--count N] the best grasp opaque, the next N translucent
// Common options: --size WxH, --camera from_x,from_y,from_z,at_x,at_y,at_z,
// --supersample N. Without --camera the view is fitted to the scene.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/cloud/cloud_io.h"
#include "core/common/error.h"
#include "core/common/pose.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"
#include "core/learning/model_io.h"
#include "render/builders/candidates_builder.h"
#include "render/builders/cloud_builder.h"
#include "render/builders/cluster_builder.h"
#include "render/builders/demo_builder.h"
#include "render/builders/hand_builder.h"
#include "render/builders/picture.h"
#include "render/builders/query_builder.h"
#include "render/builders/test_scenes.h"
#include "render/image/png_io.h"
#include "render/osmesa/osmesa_renderer.h"
#include "render/scene/draw_list.h"

namespace gengrasp::app {
namespace {

using render::Camera;
using render::Scene;

struct RenderArgs {
  std::string out;
  std::string size = "640x480";
  std::string camera;  // from_x,from_y,from_z,at_x,at_y,at_z
  int supersample = 2;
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
  // demo, receptive-field
  std::string demo;
  int view = 0;
  std::string link;
  double delta = ReceptiveFieldParams{}.delta;
  double lambda = ReceptiveFieldParams{}.lambda;
  // clusters, query
  std::string model;
  std::string hand;  // URDF overriding the model's
  std::vector<int> clusters;
  int grasp_view = -1;
  int kernels = 2000;
  int threads = 2;
  std::uint64_t seed = 1;
  // candidates
  std::string grasps;
  int count = 4;
};

void add_common_options(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("-o,--out", a.out, "PNG file to write")->required();
  cmd->add_option("--size", a.size, "Image size WxH in pixels")->capture_default_str();
  cmd->add_option("--camera", a.camera,
                  "View from_x,from_y,from_z,at_x,at_y,at_z in metres (default: fitted to the scene)");
  cmd->add_option("--supersample", a.supersample, "Anti-aliasing: draw N x N samples per pixel (1-4)")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
}

// The camera: `fitted` (or `fixed` when given), resized to --size, moved by --camera.
Camera choose_camera(const Scene& scene, const RenderArgs& a, render::FitCameraParams fit,
                     const Camera* fixed = nullptr) {
  const auto [w, h] = render::parse_image_size(a.size, "--size");
  fit.width = w;
  fit.height = h;
  Camera c = fixed ? *fixed : render::fit_camera(render::scene_bounds(scene), fit);
  c.width = w;
  c.height = h;
  if (!a.camera.empty()) render::parse_camera_view(a.camera, "--camera", c);
  return c;
}

void write_picture(const Scene& scene, const Camera& camera, const RenderArgs& a) {
  render::OsmesaParams params;
  params.supersample = a.supersample;
  render::OsmesaRenderer renderer(params);
  const render::Image image = renderer.render(scene, camera);
  const std::filesystem::path out(a.out);
  if (out.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(out.parent_path(), ec);
  }
  render::write_png(image, a.out);
  std::cout << "wrote " << a.out << " (" << image.width << "x" << image.height << ")\n";
}

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// "NAME=VALUE,..." -> q; joints not named are at their reference value (0
// clamped into the limits), so the picture shows a configuration the hand can take.
Eigen::VectorXd joint_values(const HandModel& m, const std::string& text) {
  Eigen::VectorXd q = reference_configuration(m);
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item = trim(item);
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) throw InputError("--joints", "'" + item + "' is not NAME=VALUE");
    const std::string name = trim(item.substr(0, eq));
    const int dof = m.dof_index(name);
    if (dof < 0) {
      std::string names;
      for (const std::string& n : m.dof_names()) names += (names.empty() ? "" : ", ") + n;
      throw InputError("--joints", "'" + name + "' is not an actuated joint (actuated: " + names + ")");
    }
    const std::string value = trim(item.substr(eq + 1));
    double v = 0.0;
    try {
      std::size_t used = 0;
      v = std::stod(value, &used);
      if (used != value.size() || !std::isfinite(v)) throw std::invalid_argument(value);
    } catch (const std::logic_error&) {
      throw InputError("--joints", "joint '" + name + "': '" + value + "' is not a finite number");
    }
    q[dof] = v;
    if (!m.dof_wraps()[dof] && (v < m.lower_limits()[dof] - 1e-12 || v > m.upper_limits()[dof] + 1e-12))
      std::cerr << "gengrasp: warning: joint '" << name << "' = " << v << " is outside its limits ["
                << m.lower_limits()[dof] << ", " << m.upper_limits()[dof] << "]\n";
  }
  return q;
}

void run_scene_test(const RenderArgs& a) {
  const Scene scene = render::make_test_scene();
  const Camera fixed = render::test_scene_camera();
  write_picture(scene, choose_camera(scene, a, {}, &fixed), a);
}

void run_hand(const RenderArgs& a) {
  HandLoadOptions opts;
  opts.wrist_link = a.wrist_link;
  opts.package_paths = a.package_paths;
  opts.load_visual_meshes = true;
  const HandModel model = load_hand(a.urdf, opts);
  const Eigen::VectorXd q = joint_values(model, a.joints);
  const Pose X_W_wrist = a.wrist.empty() ? Pose::Identity() : parse_pose(a.wrist, "--wrist");
  HandWorkspace ws = make_workspace(model);
  forward_kinematics(model, X_W_wrist, q, ws);
  render::HandStyle style;
  style.frame_length = a.frames;
  style.colour_by_link = a.colour_by_link;
  Scene scene;
  scene.root.add_child(render::make_hand_node(model, ws, X_W_wrist, style));
  render::FitCameraParams fit;
  fit.margin = 1.0;
  fit.view_direction = {0.7, -0.55, 0.45};
  write_picture(scene, choose_camera(scene, a, fit), a);
}

void run_cloud(const RenderArgs& a) {
  const PointCloud cloud = load_cloud(a.cloud);
  render::CloudStyle style;
  style.point_size = a.point_size;
  Scene scene;
  scene.root.add_child(render::make_cloud_node(cloud, style));
  const render::CloudView view = render::natural_view(cloud);
  render::FitCameraParams fit;
  fit.up = view.up;
  fit.view_direction = view.view_direction;
  fit.margin = 0.9;  // the bounding sphere is loose around a flat view
  write_picture(scene, choose_camera(scene, a, fit), a);
}

// Frames `pic` (fitted, or --camera), adds its legend and writes the PNG.
void write_picture(const render::Picture& pic, const RenderArgs& a) {
  const auto [w, h] = render::parse_image_size(a.size, "--size");
  Camera c = render::frame_picture(pic, w, h);
  if (!a.camera.empty()) render::parse_camera_view(a.camera, "--camera", c);
  write_picture(render::scene_with_legend(pic, c), c, a);
}

render::DemoStyle demo_style(const RenderArgs& a) {
  if (!(a.delta > 0)) throw InputError("--delta", "must be a positive distance in metres");
  if (!(a.lambda >= 0)) throw InputError("--lambda", "must not be negative");
  render::DemoStyle style;
  style.field.delta = a.delta;
  style.field.lambda = a.lambda;
  return style;
}

void run_demo(const RenderArgs& a) {
  const render::DemoInputs in = render::load_demo_inputs(a.demo, a.view);
  write_picture(render::make_demo_picture(in, demo_style(a)), a);
}

void run_receptive_field(const RenderArgs& a) {
  const render::DemoInputs in = render::load_demo_inputs(a.demo, a.view);
  write_picture(render::make_receptive_field_picture(in, a.link, demo_style(a)), a);
}

// The model's hand (or --hand); null with a warning when `optional` and it is not there.
std::unique_ptr<HandModel> model_hand(const GraspModel& model, const RenderArgs& a, bool optional) {
  const std::string urdf = a.hand.empty() ? model.hand_urdf : a.hand;
  if (!std::filesystem::exists(urdf)) {
    if (!optional) throw InputError(a.model, "names hand " + urdf + ", which is not there (give --hand URDF)");
    std::cerr << "gengrasp: warning: hand " << urdf << " is not there: links are not drawn (give --hand URDF)\n";
    return nullptr;
  }
  return std::make_unique<HandModel>(load_hand(urdf));
}

void run_clusters(const RenderArgs& a) {
  const GraspModel model = load_grasp_model(a.model);
  const std::unique_ptr<HandModel> hand = model_hand(model, a, true);
  write_picture(render::make_clusters_picture(model, hand.get(), a.clusters), a);
}

void run_query(const RenderArgs& a) {
  const GraspModel model = load_grasp_model(a.model);
  const std::unique_ptr<HandModel> hand = model_hand(model, a, false);
  const int hand_link = render::find_link(*hand, a.link, "--link");
  const auto it = std::find(model.link_names.begin(), model.link_names.end(), a.link);
  if (it == model.link_names.end()) throw InputError("--link", "'" + a.link + "' is not a link of the model's hand");
  const int model_link = static_cast<int>(it - model.link_names.begin());
  const PointCloud view = load_cloud(a.cloud);
  PlanParams params = render::query_picture_params();
  if (a.kernels < 1) throw InputError("--kernels", "must be at least 1");
  params.query.kernels = a.kernels;
  params.seed = a.seed;
  params.threads = a.threads;
  const std::vector<QueryDensity> densities = render::compute_query_densities(model, view, params);
  const int l = render::query_prototype(model, model_link, a.grasp_view, densities);
  write_picture(render::make_query_picture(model, *hand, hand_link, view, densities[static_cast<std::size_t>(l)],
                                           a.grasp_view),
                a);
}

void run_candidates(const RenderArgs& a) {
  const render::CandidateInputs in = render::load_candidate_inputs(a.grasps);
  render::CandidateStyle style;
  style.count = a.count;
  write_picture(render::make_candidates_picture(in, style), a);
}

// Adds KIND with its arguments (set by `options`) and the common options; runs `run`.
template <class Options>
void add_kind(CLI::App* render_cmd, const std::string& name, const std::string& help, Options options,
              void (*run)(const RenderArgs&), const std::string& size = "640x480") {
  auto args = std::make_shared<RenderArgs>();
  args->size = size;
  auto* cmd = render_cmd->add_subcommand(name, help);
  options(cmd, *args);
  add_common_options(cmd, *args);
  cmd->callback([args, run] {
    run(*args);
    set_exit_code(0);
  });
}

void add_field_options(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--delta", a.delta, "Receptive field cut-off delta [m] (Eq. 10)")->capture_default_str();
  cmd->add_option("--lambda", a.lambda, "Receptive field falloff lambda [1/m^2] (Eq. 10)")->capture_default_str();
}

void register_learning_kinds(CLI::App* render_cmd) {
  add_kind(render_cmd, "demo", "A demonstration: its view, the hand at the grasp, contact points by link",
           [](CLI::App* c, RenderArgs& a) {
             c->add_option("DEMO_DIR", a.demo, "Demonstration folder (or its demonstration.json)")->required();
             c->add_option("--view", a.view, "Which of its views")->capture_default_str();
             add_field_options(c, a);
           },
           run_demo);
  add_kind(render_cmd, "receptive-field", "One link's receptive field: the points coloured by F_i (Eq. 10)",
           [](CLI::App* c, RenderArgs& a) {
             c->add_option("DEMO_DIR", a.demo, "Demonstration folder (or its demonstration.json)")->required();
             c->add_option("--link", a.link, "The hand link")->required();
             c->add_option("--view", a.view, "Which of its views")->capture_default_str();
             add_field_options(c, a);
           },
           run_receptive_field);
  add_kind(render_cmd, "clusters", "Cluster prototypes: members' kernels (red) against the exemplar's (black)",
           [](CLI::App* c, RenderArgs& a) {
             c->add_option("MODEL", a.model, "Grasp model file")->required();
             c->add_option("--cluster", a.clusters, "Only this cluster (prototype index); repeatable");
             c->add_option("--hand", a.hand, "Hand URDF (default: the model's)");
           },
           run_clusters, "960x720");
  add_kind(render_cmd, "query", "A query density's kernels over a test view, coloured by weight",
           [](CLI::App* c, RenderArgs& a) {
             c->add_option("MODEL", a.model, "Grasp model file")->required();
             c->add_option("CLOUD", a.cloud, "The test view (PCD, PLY or depth image)")->required();
             c->add_option("--link", a.link, "The hand link")->required();
             c->add_option("--grasp-view", a.grasp_view,
                           "Grasp view whose prototype for the link is drawn (default: the first with kernels)");
             c->add_option("--kernels", a.kernels, "Kernels per query density")->capture_default_str();
             c->add_option("--seed", a.seed, "Random seed")->capture_default_str();
             c->add_option("--threads", a.threads, "Threads building the densities")->capture_default_str();
             c->add_option("--hand", a.hand, "Hand URDF (default: the model's)");
           },
           run_query);
  add_kind(render_cmd, "candidates", "Ranked grasps of a GRASPS.json over its test view",
           [](CLI::App* c, RenderArgs& a) {
             c->add_option("GRASPS", a.grasps, "GRASPS.json written by `gengrasp plan`")->required();
             c->add_option("--count", a.count, "Translucent candidates after the best")
                 ->check(CLI::Range(0, 9))
                 ->capture_default_str();
           },
           run_candidates);
}

}  // namespace

void register_render_commands(CLI::App& app) {
  auto* render_cmd = app.add_subcommand("render", "Draw a scene headless (OSMesa) into a PNG");
  render_cmd->require_subcommand(1);

  auto test_args = std::make_shared<RenderArgs>();
  auto* test = render_cmd->add_subcommand("scene-test", "The built-in test scene of every geometry kind");
  add_common_options(test, *test_args);
  test->callback([test_args] {
    run_scene_test(*test_args);
    set_exit_code(0);
  });

  auto hand_args = std::make_shared<RenderArgs>();
  auto* hand = render_cmd->add_subcommand("hand", "A hand's links posed by forward kinematics");
  hand->add_option("URDF", hand_args->urdf, "The hand's URDF file")->required();
  hand->add_option("--joints", hand_args->joints,
                   "Actuated joint values NAME=VALUE,... [rad or m]; unnamed joints are 0 "
                   "clamped into their limits");
  hand->add_option("--wrist", hand_args->wrist, "Wrist pose x,y,z[,qw,qx,qy,qz] (default: identity)");
  hand->add_option("--wrist-link", hand_args->wrist_link,
                   "Link the hand hangs from (default: the URDF's root link)");
  hand->add_option("--package-path", hand_args->package_paths,
                   "Folder searched for package://NAME/... meshes; repeatable")
      ->allow_extra_args(false);
  hand->add_option("--frames", hand_args->frames, "Draw each link's frame, axes this long [m]");
  hand->add_flag("--colour-by-link", hand_args->colour_by_link, "A different colour per link");
  add_common_options(hand, *hand_args);
  hand->callback([hand_args] {
    run_hand(*hand_args);
    set_exit_code(0);
  });

  auto cloud_args = std::make_shared<RenderArgs>();
  auto* cloud = render_cmd->add_subcommand("cloud", "A view's points coloured by height");
  cloud->add_option("FILE", cloud_args->cloud, "Cloud file (.pcd, .ply, depth image)")->required();
  cloud->add_option("--point-size", cloud_args->point_size, "Point size in pixels")
      ->capture_default_str();
  add_common_options(cloud, *cloud_args);
  cloud->callback([cloud_args] {
    run_cloud(*cloud_args);
    set_exit_code(0);
  });
  register_learning_kinds(render_cmd);
}

}  // namespace gengrasp::app
