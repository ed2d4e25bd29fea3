#include "app/scene_kinds.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/cloud/cloud_io.h"
#include "core/common/error.h"
#include "core/common/number_list.h"
#include "core/common/pose.h"
#include "core/hand/hand_model.h"
#include "core/hand/hand_structure.h"
#include "core/hand/kinematics.h"
#include "core/learning/model_io.h"
#include "render/builders/candidates_builder.h"
#include "render/builders/cluster_builder.h"
#include "render/builders/demo_builder.h"
#include "render/builders/hand_builder.h"
#include "render/builders/query_builder.h"
#include "render/builders/test_scenes.h"
#include "render/builders/trial_builder.h"
#include "render/scene/draw_list.h"

namespace gengrasp::app {
namespace {

using render::Camera;
using render::Scene;

// The camera: `fitted` (or `fixed` when given), resized to --size, moved by --camera.
Camera choose_camera(const Scene& scene, const SceneArgs& a, render::FitCameraParams fit,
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

// "NAME=VALUE,..." -> q; joints not named are at their reference value (0
// clamped into the limits), so the picture shows a configuration the hand can take.
Eigen::VectorXd joint_values(const HandModel& m, const std::string& text) {
  Eigen::VectorXd q = reference_configuration(m);
  for_each_assignment(text, "--joints", [&](const std::string& name, const std::string& value) {
    const int dof = m.dof_index(name);
    if (dof < 0) {
      std::string names;
      for (const std::string& n : m.dof_names()) names += (names.empty() ? "" : ", ") + n;
      throw InputError("--joints", "'" + name + "' is not an actuated joint (actuated: " + names + ")");
    }
    double v = 0.0;
    if (!parse_finite(value, &v))
      throw InputError("--joints", "joint '" + name + "': '" + value + "' is not a finite number");
    q[dof] = v;
    if (!m.dof_wraps()[dof] && (v < m.lower_limits()[dof] - 1e-12 || v > m.upper_limits()[dof] + 1e-12))
      std::cerr << "gengrasp: warning: joint '" << name << "' = " << v << " is outside its limits ["
                << m.lower_limits()[dof] << ", " << m.upper_limits()[dof] << "]\n";
  });
  return q;
}

BuiltScene build_scene_test(const SceneArgs& a) {
  BuiltScene b;
  b.scene = render::make_test_scene();
  const Camera fixed = render::test_scene_camera();
  b.camera = choose_camera(b.scene, a, {}, &fixed);
  return b;
}

BuiltScene build_hand(const SceneArgs& a) {
  HandLoadOptions opts;
  opts.wrist_link = a.wrist_link;
  opts.package_paths = a.package_paths;
  opts.load_visual_meshes = true;
  const HandModel model = load_hand(a.urdf, opts);
  const Eigen::VectorXd q = joint_values(model, a.joints);
  const Pose X_WH = a.wrist.empty() ? Pose::Identity() : parse_pose(a.wrist, "--wrist");
  HandWorkspace ws = make_workspace(model);
  forward_kinematics(model, X_WH, q, ws);
  render::HandStyle style;
  style.frame_length = a.frames;
  style.colour_by_link = a.colour_by_link;
  BuiltScene b;
  b.scene.root.add_child(render::make_hand_node(model, ws, X_WH, style));
  // Which way the palm faces (an arrow from the wrist) and which chain is the thumb (a label at
  // its tip): core/hand/hand_structure.h, as `hand info` says; layer "structure".
  const HandStructure hs = hand_structure(model);
  const Eigen::AlignedBox3d box = hand_bounds(model, ws);
  const double reach = box.isEmpty() ? 0.1 : 0.4 * box.sizes().maxCoeff();
  b.scene.root.add_child(render::make_hand_structure_node(model, ws, X_WH, hs, reach));
  b.legend.push_back({"palm faces the arrow; thumb: " +
                      (hs.thumb >= 0 ? hs.chains[static_cast<std::size_t>(hs.thumb)].name : std::string("none"))});
  render::FitCameraParams fit;
  fit.margin = 1.0;
  fit.view_direction = {0.7, -0.55, 0.45};
  b.camera = choose_camera(b.scene, a, fit);
  return b;
}

BuiltScene build_cloud(const SceneArgs& a) {
  const PointCloud cloud = load_cloud(a.cloud);
  render::CloudStyle style;
  style.point_size = a.point_size;
  style.file_colours = a.cloud_colour != "height";
  BuiltScene b;
  b.scene.root.add_child(render::make_cloud_node(cloud, style));
  const render::CloudView view = render::natural_view(cloud);
  render::FitCameraParams fit;
  fit.up = view.up;
  fit.view_direction = view.view_direction;
  fit.margin = 0.9;  // the bounding sphere is loose around a flat view
  b.camera = choose_camera(b.scene, a, fit);
  return b;
}

render::DemoStyle demo_style(const SceneArgs& a) {
  if (!(a.delta > 0)) throw InputError("--delta", "must be a positive distance in metres");
  if (!(a.lambda >= 0)) throw InputError("--lambda", "must not be negative");
  render::DemoStyle style;
  style.field.delta = a.delta;
  style.field.lambda = a.lambda;
  return style;
}

// The model's hand (or --hand); null with a warning when `optional` and it is not there.
std::unique_ptr<HandModel> model_hand(const GraspModel& model, const SceneArgs& a, bool optional) {
  const std::string urdf = a.hand.empty() ? model.hand_urdf : a.hand;
  if (!std::filesystem::exists(urdf)) {
    if (!optional) throw InputError(a.model, "names hand " + urdf + ", which is not there (give --hand URDF)");
    std::cerr << "gengrasp: warning: hand " << urdf << " is not there: links are not drawn (give --hand URDF)\n";
    return nullptr;
  }
  return std::make_unique<HandModel>(load_hand(urdf));
}

BuiltScene build_query(const SceneArgs& a) {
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
  return from_picture(render::make_query_picture(model, *hand, hand_link, view,
                                                 densities[static_cast<std::size_t>(l)], a.grasp_view),
                      a);
}

void add_field_options(CLI::App* cmd, SceneArgs& a) {
  cmd->add_option("--delta", a.delta, "Receptive field cut-off delta [m] (Eq. 10)")->capture_default_str();
  cmd->add_option("--lambda", a.lambda, "Receptive field falloff lambda [1/m^2] (Eq. 10)")->capture_default_str();
}

struct Kind {
  const char* name;
  const char* help;
  void (*options)(CLI::App*, SceneArgs&);
  const char* size;
};

// Every kind, its help and its own arguments (build_scene builds them).
const Kind kKinds[] = {
    {"scene-test", "The built-in test scene of every geometry kind", [](CLI::App*, SceneArgs&) {}, "640x480"},
    {"hand", "A hand's links posed by forward kinematics",
     [](CLI::App* c, SceneArgs& a) {
       c->add_option("URDF", a.urdf, "The hand's URDF file")->required();
       c->add_option("--joints", a.joints,
                     "Actuated joint values NAME=VALUE,... [rad or m]; unnamed joints are 0 "
                     "clamped into their limits");
       c->add_option("--wrist", a.wrist, "Wrist pose x,y,z[,qw,qx,qy,qz] (default: identity)");
       c->add_option("--wrist-link", a.wrist_link, "Link the hand hangs from (default: the URDF's root link)");
       c->add_option("--package-path", a.package_paths, "Folder searched for package://NAME/... meshes; repeatable")
           ->allow_extra_args(false);
       c->add_option("--frames", a.frames, "Draw each link's frame, axes this long [m]");
       c->add_flag("--colour-by-link", a.colour_by_link, "A different colour per link");
     },
     "640x480"},
    {"cloud", "A view's points in their colours (rgb/rgba fields), else coloured by height",
     [](CLI::App* c, SceneArgs& a) {
       c->add_option("FILE", a.cloud, "Cloud file (.pcd, .ply, depth image)")->required();
       c->add_option("--point-size", a.point_size, "Point size in pixels")->capture_default_str();
       c->add_option("--colour", a.cloud_colour, "file (the cloud's own colours when it has them) or height")
           ->check(CLI::IsMember({"file", "height"}))
           ->capture_default_str();
     },
     "640x480"},
    {"demo", "A demonstration: its view, the hand at the grasp, contact points by link",
     [](CLI::App* c, SceneArgs& a) {
       c->add_option("DEMO_DIR", a.demo, "Demonstration folder (or its demonstration.json)")->required();
       c->add_option("--view", a.view, "Which of its views")->capture_default_str();
       add_field_options(c, a);
     },
     "640x480"},
    {"receptive-field", "One link's receptive field: the points coloured by F_i (Eq. 10)",
     [](CLI::App* c, SceneArgs& a) {
       c->add_option("DEMO_DIR", a.demo, "Demonstration folder (or its demonstration.json)")->required();
       c->add_option("--link", a.link, "The hand link")->required();
       c->add_option("--view", a.view, "Which of its views")->capture_default_str();
       add_field_options(c, a);
     },
     "640x480"},
    {"clusters", "Cluster prototypes: members' kernels (red) against the exemplar's (black)",
     [](CLI::App* c, SceneArgs& a) {
       c->add_option("MODEL", a.model, "Grasp model file")->required();
       c->add_option("--cluster", a.clusters, "Only this cluster (prototype index); repeatable");
       c->add_option("--hand", a.hand, "Hand URDF (default: the model's)");
     },
     "960x720"},
    {"query", "A query density's kernels over a test view, coloured by weight",
     [](CLI::App* c, SceneArgs& a) {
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
     "640x480"},
    {"candidates", "Ranked grasps of a GRASPS.json over its test view",
     [](CLI::App* c, SceneArgs& a) {
       c->add_option("GRASPS", a.grasps, "GRASPS.json written by `gengrasp plan`")->required();
       c->add_option("--count", a.count, "Translucent candidates after the best")
           ->check(CLI::Range(0, 9))
           ->capture_default_str();
     },
     "640x480"},
    {"trial", "A simulated grasp trial (TRIAL.json of `gengrasp sim trial --record`) at its recorded moments",
     [](CLI::App* c, SceneArgs& a) {
       c->add_option("TRIAL", a.trial, "TRIAL.json written by `gengrasp sim trial --record`")->required();
       c->add_option("--moment", a.moments,
                     "Only this moment (pregrasp, grasp, closed, lifted, pushed); repeatable, in order");
       c->add_option("--hand", a.hand, "Hand URDF (default: the trial's)");
     },
     "1280x480"},
};

}  // namespace

BuiltScene from_picture(render::Picture pic, const SceneArgs& a) {
  const auto [w, h] = render::parse_image_size(a.size, "--size");
  BuiltScene b;
  b.camera = render::frame_picture(pic, w, h);
  if (!a.camera.empty()) render::parse_camera_view(a.camera, "--camera", b.camera);
  b.scene = std::move(pic.scene);
  b.legend = std::move(pic.legend);
  return b;
}

BuiltScene build_scene(const std::string& kind, const SceneArgs& a) {
  if (kind == "scene-test") return build_scene_test(a);
  if (kind == "hand") return build_hand(a);
  if (kind == "cloud") return build_cloud(a);
  if (kind == "demo")
    return from_picture(render::make_demo_picture(render::load_demo_inputs(a.demo, a.view), demo_style(a)), a);
  if (kind == "receptive-field")
    return from_picture(
        render::make_receptive_field_picture(render::load_demo_inputs(a.demo, a.view), a.link, demo_style(a)), a);
  if (kind == "clusters") {
    const GraspModel model = load_grasp_model(a.model);
    const std::unique_ptr<HandModel> hand = model_hand(model, a, true);
    return from_picture(render::make_clusters_picture(model, hand.get(), a.clusters), a);
  }
  if (kind == "query") return build_query(a);
  if (kind == "candidates") {
    render::CandidateStyle style;
    style.count = a.count;
    return from_picture(render::make_candidates_picture(render::load_candidate_inputs(a.grasps), style), a);
  }
  if (kind == "trial") {
    render::TrialStyle style;
    style.moments = a.moments;
    return from_picture(render::make_trial_picture(render::load_trial_inputs(a.trial, a.hand), style), a);
  }
  throw InputError("KIND", "'" + kind + "' is not a kind of scene");
}

render::Scene scene_with_legend(const BuiltScene& built) {
  render::Picture pic;
  pic.scene = built.scene;
  pic.legend = built.legend;
  return render::scene_with_legend(pic, built.camera);
}

void add_scene_kinds(CLI::App* parent, const std::function<void(CLI::App*)>& common,
                     const std::function<void(const std::string&, const SceneArgs&)>& run) {
  for (const Kind& k : kKinds) {
    auto args = std::make_shared<SceneArgs>();
    args->size = k.size;
    CLI::App* cmd = parent->add_subcommand(k.name, k.help);
    k.options(cmd, *args);
    cmd->add_option("--size", args->size, "Image (window) size WxH in pixels")->capture_default_str();
    cmd->add_option("--camera", args->camera,
                    "View from_x,from_y,from_z,at_x,at_y,at_z[,up_x,up_y,up_z] in metres (default: fitted to the scene)");
    common(cmd);
    const std::string kind = k.name;
    cmd->callback([args, kind, run] { run(kind, *args); });
  }
}

}  // namespace gengrasp::app
