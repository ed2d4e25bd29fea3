// `gengrasp hand info` and `gengrasp hand fk`: inspect a hand's URDF and its kinematics.
//
// The JSON forms are an interface users script against; keep them stable:
//   info: {"dof": N, "links": [NAME...], "joints": [{"name", "type", "axis", "lower", "upper",
//          "mimic": null | {"joint", "multiplier", "offset"}}], ...more keys}
//   fk:   {"links": {"NAME": {"p": [x, y, z], "q": [w, x, y, z]}}}
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/common_flags.h"
#include "core/common/error.h"
#include "core/common/number_list.h"
#include "core/common/pose.h"
#include "core/hand/hand_model.h"
#include "core/hand/hand_structure.h"
#include "core/hand/kinematics.h"

namespace gengrasp::app {
namespace {

using Json = nlohmann::ordered_json;

struct HandArgs {
  std::string urdf;
  bool json = false;
  bool quiet = false;  // accepted as by every command: the report is the result, printed either way
  std::string wrist_link;
  std::vector<std::string> package_paths;
  std::string joints;  // fk: NAME=VALUE,...
  std::string wrist;   // fk: x,y,z[,qw,qx,qy,qz]
};

void add_common_options(CLI::App* cmd, HandArgs& a) {
  cmd->add_option("URDF", a.urdf, "The hand's URDF file")->required();
  add_json_flag(cmd, a.json, cmd->get_name() == "fk" ? "Every link's pose" : "The hand's structure");
  add_quiet_flag(cmd, a.quiet);
  cmd->add_option("--wrist-link", a.wrist_link,
                  "Link the hand hangs from (default: the URDF's root link)");
  cmd->add_option("--package-path", a.package_paths,
                  "Folder searched for package://NAME/... meshes (DIR/NAME/... or DIR/... "
                  "when DIR is named NAME); repeatable")
      ->allow_extra_args(false);
}

HandLoadOptions load_options(const HandArgs& a, bool allow_missing, bool visual) {
  HandLoadOptions opts;
  opts.wrist_link = a.wrist_link;
  opts.package_paths = a.package_paths;
  opts.allow_missing_meshes = allow_missing;
  opts.load_visual_meshes = visual;
  return opts;
}

Json finite_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json vec_json(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

std::string fmt(double v, const char* spec = "%.6g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

struct MeshEntry {
  std::string link, kind, uri, path;
};

std::vector<MeshEntry> mesh_entries(const HandModel& m) {
  std::vector<MeshEntry> out;
  for (const HandLink& l : m.links()) {
    for (const Shape& s : l.collision)
      if (s.type == ShapeType::kMesh) out.push_back({l.name, "collision", s.mesh_uri, s.mesh_path});
    for (const Shape& s : l.visual)
      if (s.type == ShapeType::kMesh) out.push_back({l.name, "visual", s.mesh_uri, s.mesh_path});
  }
  return out;
}

std::string geometry_summary(const std::vector<Shape>& shapes) {
  if (shapes.empty()) return "-";
  std::map<std::string, int> count;
  for (const Shape& s : shapes) ++count[shape_type_name(s.type)];
  std::string out;
  for (const auto& [name, n] : count) out += (out.empty() ? "" : " ") + std::to_string(n) + " " + name;
  return out;
}

Json info_json(const HandModel& m, const Eigen::AlignedBox3d& box) {
  Json j;
  j["dof"] = m.num_dof();
  Json links = Json::array();
  for (const HandLink& l : m.links()) links.push_back(l.name);
  j["links"] = links;
  Json joints = Json::array();
  for (const HandJoint& jt : m.joints()) {
    Json e;
    e["name"] = jt.name;
    e["type"] = joint_type_name(jt.type);
    e["axis"] = jt.moves() ? vec_json(jt.axis) : Json(nullptr);
    e["lower"] = jt.moves() ? finite_or_null(jt.lower) : Json(nullptr);
    e["upper"] = jt.moves() ? finite_or_null(jt.upper) : Json(nullptr);
    if (jt.has_mimic)
      e["mimic"] = {{"joint", m.joint(jt.mimic.joint).name},
                    {"multiplier", jt.mimic.multiplier},
                    {"offset", jt.mimic.offset}};
    else
      e["mimic"] = nullptr;
    e["parent"] = m.link(jt.parent_link).name;
    e["child"] = m.link(jt.child_link).name;
    joints.push_back(e);
  }
  j["joints"] = joints;
  j["name"] = m.name();
  j["wrist_link"] = m.link(m.wrist_link()).name;
  j["dof_names"] = m.dof_names();
  Json contact = Json::array();
  for (int l : m.contact_links()) contact.push_back(m.link(l).name);
  j["contact_links"] = contact;
  Json meshes = Json::array();
  for (const MeshEntry& e : mesh_entries(m))
    meshes.push_back({{"link", e.link}, {"kind", e.kind}, {"uri", e.uri},
                      {"path", e.path.empty() ? Json(nullptr) : Json(e.path)},
                      {"found", !e.path.empty()}});
  j["meshes"] = meshes;
  if (box.isEmpty())
    j["bounding_box"] = nullptr;
  else
    j["bounding_box"] = {{"frame", m.link(m.wrist_link()).name},
                         {"min", vec_json(box.min())},
                         {"max", vec_json(box.max())}};
  const HandStructure hs = hand_structure(m);
  Json chains = Json::array();
  for (const FingerChain& c : hs.chains) {
    Json dofs = Json::array();
    for (int d : c.dofs) dofs.push_back(m.dof_names()[static_cast<std::size_t>(d)]);
    chains.push_back({{"name", c.name}, {"joints", dofs}, {"tip", m.link(c.tip).name}});
  }
  j["chains"] = chains;
  j["thumb"] = hs.thumb >= 0 ? Json(hs.chains[static_cast<std::size_t>(hs.thumb)].name) : Json(nullptr);
  j["thumb_found_by"] = hs.thumb < 0 ? Json(nullptr) : Json(hs.thumb_named ? "name" : "closing against the others");
  j["palm_normal"] = {{"frame", m.link(m.wrist_link()).name}, {"direction", vec_json(hs.palm_normal_H)}};
  j["warnings"] = m.warnings();
  return j;
}

void print_info_text(const HandModel& m, const Eigen::AlignedBox3d& box) {
  std::cout << "hand '" << m.name() << "' from " << m.source_path() << "\n"
            << "wrist link: " << m.link(m.wrist_link()).name << "; " << m.num_links() << " links, "
            << m.num_joints() << " joints, " << m.num_dof() << " actuated dof\n\nlinks:\n";
  for (const HandLink& l : m.links())
    std::printf("  %-24s parent %-20s collision: %-22s visual: %s\n", l.name.c_str(),
                l.parent < 0 ? "-" : m.link(l.parent).name.c_str(),
                geometry_summary(l.collision).c_str(), geometry_summary(l.visual).c_str());
  std::cout << "\njoints:\n";
  for (const HandJoint& j : m.joints()) {
    std::string axis = "-", limits = "-", role = "";
    if (j.moves()) {
      axis = "(" + fmt(j.axis.x()) + ", " + fmt(j.axis.y()) + ", " + fmt(j.axis.z()) + ")";
      limits = std::isfinite(j.lower) ? "[" + fmt(j.lower) + ", " + fmt(j.upper) + "]" : "unbounded";
    }
    if (j.dof >= 0) role = "dof " + std::to_string(j.dof);
    if (j.has_mimic)
      role = "mimics " + m.joint(j.mimic.joint).name + " x " + fmt(j.mimic.multiplier) + " + " +
             fmt(j.mimic.offset);
    std::printf("  %-24s %-10s axis %-16s %-18s %s\n", j.name.c_str(), joint_type_name(j.type),
                axis.c_str(), limits.c_str(), role.c_str());
  }
  const auto meshes = mesh_entries(m);
  if (!meshes.empty()) {
    std::cout << "\nmeshes:\n";
    for (const MeshEntry& e : meshes)
      std::cout << "  " << e.link << " " << e.kind << ": " << e.uri << " -> "
                << (e.path.empty() ? std::string("MISSING") : e.path) << "\n";
  }
  std::cout << "\ncontact links:";
  for (int l : m.contact_links()) std::cout << " " << m.link(l).name;
  std::cout << "\n";
  const HandStructure hs = hand_structure(m);
  const Eigen::Vector3d& n = hs.palm_normal_H;
  std::cout << "palm faces (" << fmt(n.x()) << ", " << fmt(n.y()) << ", " << fmt(n.z())
            << ") in the wrist frame (the way the fingertips close)\n";
  std::cout << "fingers (chains below the wrist):";
  for (const FingerChain& c : hs.chains) std::cout << " " << c.name << " (" << c.dofs.size() << " dof)";
  std::cout << "\n";
  if (hs.thumb >= 0)
    std::cout << "thumb: " << hs.chains[static_cast<std::size_t>(hs.thumb)].name << " ("
              << (hs.thumb_named ? "by its name" : "the chain that closes against the others") << ")\n";
  else
    std::cout << "thumb: none stands out\n";
  if (!box.isEmpty())
    std::cout << "bounding box (joints at 0, in the wrist frame) [m]: min (" << fmt(box.min().x())
              << ", " << fmt(box.min().y()) << ", " << fmt(box.min().z()) << ")  max ("
              << fmt(box.max().x()) << ", " << fmt(box.max().y()) << ", " << fmt(box.max().z())
              << ")\n";
  for (const std::string& w : m.warnings()) std::cout << "warning: " << w << "\n";
}

void run_info(const HandArgs& a) {
  const HandModel m = load_hand(a.urdf, load_options(a, true, true));
  HandWorkspace ws = make_workspace(m);
  forward_kinematics(m, Pose::Identity(), Eigen::VectorXd::Zero(m.num_dof()), ws);
  const Eigen::AlignedBox3d box = hand_bounds(m, ws);
  if (a.json)
    std::cout << info_json(m, box).dump(2) << "\n";
  else
    print_info_text(m, box);
  // The report lists missing meshes; the hand is still unusable, so fail after it.
  for (const MeshEntry& e : mesh_entries(m))
    if (e.path.empty()) {
      std::cerr << "gengrasp: error: " << a.urdf << ": link '" << e.link << "' " << e.kind
                << ": mesh '" << e.uri << "' not found\n";
      set_exit_code(2);
    }
}

double parse_number(const std::string& text, const std::string& what) {
  double v = 0.0;
  if (parse_finite(text, &v)) return v;
  throw InputError("--joints", what + ": '" + text + "' is not a finite number");
}

// "NAME=VALUE,..." -> q (unnamed dofs at 0).
Eigen::VectorXd parse_joints(const HandModel& m, const std::string& text) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.num_dof());
  std::vector<bool> set(m.num_dof(), false);
  for_each_assignment(text, "--joints", [&](const std::string& name, const std::string& value) {
    const int j = m.joint_index(name);
    if (j < 0) {
      std::string names;
      for (const std::string& n : m.dof_names()) names += (names.empty() ? "" : ", ") + n;
      throw InputError("--joints", "unknown joint '" + name + "' (actuated joints: " + names + ")");
    }
    const HandJoint& joint = m.joint(j);
    if (!joint.moves()) throw InputError("--joints", "joint '" + name + "' is fixed");
    if (joint.has_mimic)
      throw InputError("--joints", "joint '" + name + "' follows joint '" +
                                       m.joint(joint.mimic.joint).name + "' (mimic); set that one");
    if (set[joint.dof]) throw InputError("--joints", "joint '" + name + "' given twice");
    set[joint.dof] = true;
    q[joint.dof] = parse_number(value, "joint '" + name + "'");
    if (!m.dof_wraps()[joint.dof] &&
        (q[joint.dof] < joint.lower - 1e-12 || q[joint.dof] > joint.upper + 1e-12))
      std::cerr << "gengrasp: warning: joint '" << name << "' = " << q[joint.dof]
                << " is outside its limits [" << joint.lower << ", " << joint.upper << "]\n";
  });
  return q;
}

void run_fk(const HandArgs& a) {
  const HandModel m = load_hand(a.urdf, load_options(a, false, false));
  const Eigen::VectorXd q = parse_joints(m, a.joints);
  const Pose X_WH = a.wrist.empty() ? Pose::Identity() : parse_pose(a.wrist, "--wrist");
  HandWorkspace ws = make_workspace(m);
  forward_kinematics(m, X_WH, q, ws);
  if (a.json) {
    Json links = Json::object();
    for (int l = 0; l < m.num_links(); ++l) {
      const auto x = pose_to_array(ws.X_WL[l]);
      links[m.link(l).name] = {{"p", {x[0], x[1], x[2]}}, {"q", {x[3], x[4], x[5], x[6]}}};
    }
    std::cout << Json{{"links", links}}.dump(2) << "\n";
  } else {
    std::printf("%-24s %10s %10s %10s   %9s %9s %9s %9s\n", "link", "x", "y", "z", "qw", "qx",
                "qy", "qz");
    for (int l = 0; l < m.num_links(); ++l) {
      const auto x = pose_to_array(ws.X_WL[l]);
      std::printf("%-24s %10.6f %10.6f %10.6f   %9.6f %9.6f %9.6f %9.6f\n", m.link(l).name.c_str(),
                  x[0], x[1], x[2], x[3], x[4], x[5], x[6]);
    }
  }
}

}  // namespace

void register_hand_commands(CLI::App& app) {
  auto* hand = app.add_subcommand("hand", "Inspect a hand model (URDF): structure and kinematics");
  hand->require_subcommand(1);

  auto info_args = std::make_shared<HandArgs>();
  auto* info = hand->add_subcommand(
      "info", "Links, joints (type, axis, limits, mimic), actuated dof, meshes, bounding box");
  add_common_options(info, *info_args);
  info->callback([info_args] {
    set_exit_code(0);
    run_info(*info_args);
  });

  auto fk_args = std::make_shared<HandArgs>();
  auto* fk = hand->add_subcommand("fk", "Every link's pose in the world for given joint values");
  add_common_options(fk, *fk_args);
  fk->add_option("--joints", fk_args->joints,
                 "Actuated joint values NAME=VALUE,... [rad or m]; unnamed joints are 0");
  fk->add_option("--wrist", fk_args->wrist,
                 "Wrist pose x,y,z[,qw,qx,qy,qz] in the world (default: identity)");
  fk->callback([fk_args] {
    run_fk(*fk_args);
    set_exit_code(0);
  });
}

}  // namespace gengrasp::app
