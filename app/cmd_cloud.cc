// gengrasp cloud inspect | convert: look at a view and prepare it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/common_flags.h"
#include "core/cloud/cloud_io.h"
#include "core/cloud/cloud_stats.h"
#include "core/cloud/features.h"
#include "core/cloud/view_prep.h"
#include "core/common/error.h"
#include "core/common/pose.h"

namespace gengrasp::app {
namespace {

// Options shared by the cloud subcommands: how to read the file.
struct LoadArgs {
  std::string file;
  double scale = 1.0;
  std::string intrinsics;  // fx,fy,cx,cy
  std::string pose;        // x,y,z[,qw,qx,qy,qz]
  double depth_scale = 0;  // 0: sidecar or 0.001

  void add_to(CLI::App* cmd) {
    cmd->add_option("FILE", file, "point cloud (.pcd, .ply) or depth image (.png, .pfm, .npy)")
        ->required();
    cmd->add_option("--scale", scale,
                    "multiply coordinates by S to get metres (0.001 for millimetres)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--intrinsics", intrinsics,
                    "depth images: fx,fy,cx,cy in pixels (else FILE-stem.camera.json)");
    cmd->add_option("--pose", pose,
                    "camera pose X_WC x,y,z[,qw,qx,qy,qz] (else FILE-stem.pose.json or VIEWPOINT)");
    cmd->add_option("--depth-scale", depth_scale,
                    "metres per unit of a 16-bit depth image (default 0.001)")
        ->check(CLI::PositiveNumber);
  }

  PointCloud load() const {
    CloudLoadOptions o;
    if (!intrinsics.empty()) o.intrinsics = parse_intrinsics(intrinsics, "--intrinsics");
    if (!pose.empty()) o.X_WC = parse_pose(pose, "--pose");
    if (depth_scale > 0) o.depth_scale = depth_scale;
    return load_cloud(file, o);
  }
};

struct InspectArgs {
  LoadArgs load;
  bool segment = false;
  CommonFlags flags;  // --json, --quiet (the report is the result: printed either way)
  std::string workspace;
  std::string near;
  double voxel = ViewPrepParams{}.voxel_size;
  double plane_threshold = PlaneFitParams{}.threshold;
  bool no_plane = false;
  double cluster_tolerance = ClusterParams{}.tolerance;
  int min_cluster = ClusterParams{}.min_size;
  double normal_radius = FeatureParams{}.normal_radius;
  std::string descriptor = "curvature";
  std::string save_object;
};

nlohmann::json vec_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

struct Summary {
  double mean = 0, median = 0, p05 = 0, p95 = 0;
};

Summary summarise(std::vector<double> v) {
  Summary s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / v.size();
  s.median = v[v.size() / 2];
  s.p05 = v[v.size() * 5 / 100];
  s.p95 = v[std::min(v.size() - 1, v.size() * 95 / 100)];
  return s;
}

nlohmann::json summary_json(const Summary& s) {
  return {{"mean", s.mean}, {"median", s.median}, {"p05", s.p05}, {"p95", s.p95}};
}

std::string vec_text(const Eigen::Vector3d& v, int digits = 3) {
  char text[128];
  std::snprintf(text, sizeof text, "[%.*f, %.*f, %.*f]", digits, v.x(), digits, v.y(), digits, v.z());
  return text;
}

ViewPrepParams prep_params(const InspectArgs& a) {
  ViewPrepParams p;
  p.unit_scale = a.load.scale;
  if (!a.workspace.empty()) p.workspace = parse_workspace(a.workspace, "--workspace");
  if (!a.near.empty()) {
    p.choice = ClusterChoice::kNearest;
    p.near_point = parse_pose(a.near, "--near").translation();
  }
  p.voxel_size = a.voxel;
  p.plane.threshold = a.plane_threshold;
  p.remove_plane = !a.no_plane;
  p.clusters.tolerance = a.cluster_tolerance;
  p.clusters.min_size = a.min_cluster;
  return p;
}

// The --segment part of the report: the object's cluster and its features.
nlohmann::json segment_report(const PointCloud& cloud, const InspectArgs& a, std::ostream& text) {
  const PreparedView view = prepare_view(cloud, prep_params(a));
  FeatureParams fp;
  fp.normal_radius = a.normal_radius;
  fp.descriptor = a.descriptor == "fpfh" ? DescriptorKind::kFpfh : DescriptorKind::kCurvature;
  const SurfaceFeatures features = compute_features(view.object, fp);
  const CloudStats os = compute_stats(view.object);
  std::vector<double> k1, k2;
  std::size_t finite_normals = 0;
  for (const SurfaceFeature& f : features.points) {
    k1.push_back(f.k1);
    k2.push_back(f.k2);
    finite_normals += f.normal().allFinite();
  }
  const Summary s1 = summarise(k1), s2 = summarise(k2);
  nlohmann::json o;
  o["points"] = view.object.size();
  o["centroid"] = vec_json(os.centroid);
  o["extent"] = vec_json(os.extent());
  o["min"] = vec_json(os.min);
  o["max"] = vec_json(os.max);
  o["cluster_points"] = view.stats.cluster_points;
  o["clusters"] = view.clusters.size();
  o["cluster_sizes"] = nlohmann::json::array();
  for (const PointCloud& c : view.clusters) o["cluster_sizes"].push_back(c.size());
  o["chosen_cluster"] = view.object_cluster;
  o["in_workspace"] = view.stats.in_workspace;
  o["plane_inliers"] = view.stats.plane_inliers;
  if (view.plane) {
    const Eigen::Vector4d& c = view.plane->coefficients;
    o["plane"] = {c[0], c[1], c[2], c[3]};
  }
  o["normals"] = finite_normals;
  o["features_skipped"] = features.skipped;
  o["descriptor"] = descriptor_name(features.descriptor);
  o["curvature"] = {{"k1", summary_json(s1)}, {"k2", summary_json(s2)}};
  o["warnings"] = view.stats.warnings;
  text << "object (--segment)\n"
       << "  workspace  " << view.stats.in_workspace << " points\n";
  if (view.plane)
    text << "  plane      " << view.stats.plane_inliers << " inliers, n.p + d = 0 with n = "
         << vec_text(view.plane->coefficients.head<3>()) << ", d = " << view.plane->coefficients[3]
         << "\n";
  text << "  clusters   " << view.clusters.size() << ", chosen #" << view.object_cluster << " of "
       << view.stats.cluster_points << " points\n"
       << "  object     " << view.object.size() << " points after outlier removal and " << a.voxel
       << " m voxels\n"
       << "  centroid   " << vec_text(os.centroid) << "\n"
       << "  extent     " << vec_text(os.extent()) << " m\n"
       << "  normals    " << finite_normals << " (" << features.skipped
       << " without enough neighbours)\n";
  char line[256];
  std::snprintf(line, sizeof line,
                "  curvature  k1 median %.1f (5-95%%: %.1f .. %.1f) 1/m, k2 median %.1f "
                "(%.1f .. %.1f) 1/m\n",
                s1.median, s1.p05, s1.p95, s2.median, s2.p05, s2.p95);
  text << line;
  if (!a.save_object.empty()) {
    save_pcd(a.save_object, features_to_cloud(features, view.object));
    text << "  saved      " << a.save_object << "\n";
  }
  return o;
}

void run_inspect(const InspectArgs& a) {
  PointCloud cloud = a.load.load();
  const std::string name = cloud.name();
  PointCloud scaled = cloud;
  scale_cloud(scaled, a.load.scale);
  const CloudStats st = compute_stats(scaled);
  if (st.finite == 0)
    throw InputError(name, "all " + std::to_string(st.points) + " points are NaN or infinite");
  const UnitsCheck units = check_units(scaled);
  if (units.verdict == UnitsVerdict::kNotMetres) throw InputError(name, units.message);
  const double in_front = fraction_in_front_of_camera(scaled);
  if (in_front == 0.0)
    std::cerr << "gengrasp: warning: " << name << ": the camera pose (VIEWPOINT) puts every point behind "
              << "the camera (is the pose inverted or in another frame?)\n";

  nlohmann::json j;
  j["in_front_of_camera"] = in_front;
  j["file"] = a.load.file;
  j["points"] = st.points;
  j["finite"] = st.finite;
  j["nan"] = st.points - st.finite;
  j["width"] = cloud.width;
  j["height"] = cloud.height;
  j["organised"] = cloud.is_organised();
  j["extent"] = vec_json(st.extent());
  j["min"] = vec_json(st.min);
  j["max"] = vec_json(st.max);
  j["centroid"] = vec_json(st.centroid);
  j["scale"] = a.load.scale;
  const auto X = pose_to_array(scaled.X_WC);
  j["X_WC"] = std::vector<double>(X.begin(), X.end());
  j["warnings"] = nlohmann::json::array();
  if (!units.message.empty()) j["warnings"].push_back(units.message);

  std::ostringstream text;
  text << "cloud " << a.load.file << "\n"
       << "  points     " << st.points;
  if (cloud.is_organised()) text << " (" << cloud.width << " x " << cloud.height << ", organised)";
  text << ", " << st.finite << " finite, " << st.points - st.finite << " NaN\n"
       << "  extent     " << vec_text(st.extent()) << " m, from " << vec_text(st.min) << " to "
       << vec_text(st.max) << "\n"
       << "  camera     X_WC p " << vec_text(scaled.X_WC.translation()) << " q (w x y z) ["
       << X[3] << ", " << X[4] << ", " << X[5] << ", " << X[6] << "]\n";
  if (a.segment) {
    j["object"] = segment_report(cloud, a, text);
    for (const auto& w : j["object"]["warnings"]) j["warnings"].push_back(w);
  }
  std::cout << (a.flags.json ? j.dump(2) + "\n" : text.str());
  for (const auto& w : j["warnings"]) std::cerr << "gengrasp: warning: " << w.get<std::string>() << "\n";
  set_exit_code(0);
}

struct ConvertArgs {
  LoadArgs load;
  std::string out;
  std::string encoding = "binary";
  CommonFlags flags;  // --json (what was written), --quiet
};

void run_convert(const ConvertArgs& a) {
  PointCloud cloud = a.load.load();
  scale_cloud(cloud, a.load.scale);
  PcdWriteOptions o;
  o.encoding = a.encoding == "ascii"    ? PcdEncoding::kAscii
               : a.encoding == "binary" ? PcdEncoding::kBinary
                                        : PcdEncoding::kBinaryCompressed;
  save_pcd(a.out, cloud, o);
  if (a.flags.json)
    std::cout << nlohmann::json{{"file", a.load.file}, {"out", a.out}, {"points", cloud.size()},
                                {"width", cloud.width}, {"height", cloud.height}, {"encoding", a.encoding}}
                     .dump(2)
              << "\n";
  else if (a.flags.talk())
    std::cout << "wrote " << a.out << " (" << cloud.size() << " points, " << a.encoding << ")\n";
  set_exit_code(0);
}

}  // namespace

void register_cloud_commands(CLI::App& app) {
  CLI::App* cloud = app.add_subcommand("cloud", "inspect and convert point clouds and depth images");
  cloud->require_subcommand(1);

  auto inspect = std::make_shared<InspectArgs>();
  CLI::App* ins = cloud->add_subcommand(
      "inspect", "points, NaNs, extent and units of a view; with --segment its object cluster");
  inspect->load.add_to(ins);
  ins->add_flag("--segment", inspect->segment,
                "remove the supporting plane, cluster, and report the object's cluster");
  ins->add_option("--workspace", inspect->workspace,
                  "crop box X0,Y0,Z0,X1,Y1,Z1 in metres, in the cloud's frame (after --scale)");
  ins->add_option("--near", inspect->near, "choose the cluster nearest to X,Y,Z (else the largest)");
  ins->add_option("--voxel", inspect->voxel, "voxel edge in metres for the object (0: none)")
      ->capture_default_str();
  ins->add_option("--plane-threshold", inspect->plane_threshold, "plane inlier distance, metres")
      ->capture_default_str();
  ins->add_flag("--no-plane", inspect->no_plane, "keep the supporting plane");
  ins->add_option("--cluster-tolerance", inspect->cluster_tolerance, "clustering distance, metres")
      ->capture_default_str();
  ins->add_option("--min-cluster", inspect->min_cluster, "smallest cluster, points")
      ->capture_default_str();
  ins->add_option("--normal-radius", inspect->normal_radius, "normal/curvature radius, metres")
      ->capture_default_str();
  ins->add_option("--descriptor", inspect->descriptor, "surface descriptor")
      ->check(CLI::IsMember({"curvature", "fpfh"}))
      ->capture_default_str();
  ins->add_option("--save-object", inspect->save_object,
                  "write the object's points with normals to this PCD");
  add_common_flags(ins, inspect->flags, "The report", false);
  ins->callback([inspect]() { run_inspect(*inspect); });

  auto convert = std::make_shared<ConvertArgs>();
  CLI::App* conv = cloud->add_subcommand("convert", "write any supported cloud as PCD");
  convert->load.add_to(conv);
  conv->add_option("OUT", convert->out, "output .pcd")->required();
  conv->add_option("--encoding", convert->encoding, "PCD DATA encoding")
      ->check(CLI::IsMember({"ascii", "binary", "binary_compressed"}))
      ->capture_default_str();
  add_common_flags(conv, convert->flags, "What was written (file, points, encoding)", false);
  conv->callback([convert]() { run_convert(*convert); });
}

}  // namespace gengrasp::app
