// load_hand: URDF -> HandModel, through urdfdom (parsing), assimp (meshes, mesh_io.cc) and
// the checks of urdf_checks.cc. Every problem of the input becomes an InputError naming the
// file and the element.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <tuple>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_topology.h"
#include "core/hand/hand_model.h"
#include "core/hand/resource_path.h"
#include "core/hand/urdf_checks.h"

namespace gengrasp {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

// console_bridge sink keeping urdfdom's messages instead of printing them.
class ParserLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors.push_back(text);
    else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      warnings.push_back(text);
  }
  std::vector<std::string> errors, warnings;
};

// console_bridge's handler is process-wide: one parse at a time.
std::mutex g_parse_mutex;

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& text, ParserLog& log) {
  std::lock_guard<std::mutex> lock(g_parse_mutex);
  console_bridge::useOutputHandler(&log);
  struct Restore {
    ~Restore() { console_bridge::restorePreviousOutputHandler(); }
  } restore;
  try {
    return urdf::parseURDF(text);
  } catch (const std::exception& e) {
    log.errors.push_back(e.what());
    return nullptr;
  }
}

Pose to_pose(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  return make_pose(Eigen::Vector3d(p.position.x, p.position.y, p.position.z),
                   Eigen::Quaterniond(w, x, y, z));
}

Eigen::Vector3d to_vec(const urdf::Vector3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

}  // namespace

// Builds a HandModel from a parsed URDF (friend of HandModel).
class HandModelBuilder {
 public:
  HandModelBuilder(const std::string& path, const HandLoadOptions& opts)
      : path_(path), opts_(opts), base_dir_(fs::path(path).parent_path().string()) {}

  HandModel build();

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_, what); }
  void build_tree(const urdf::ModelInterface& urdf, const urdf_detail::XmlFacts& facts);
  void add_joint(const urdf::Joint& uj, int parent, int child);
  void resolve_mimics(const urdf::ModelInterface& urdf);
  void add_geometry(const urdf::Link& ul, HandLink& link);
  Shape make_shape(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& what,
                   bool load_mesh, bool collision);
  void add_inertial(const urdf::Link& ul, HandLink& link);
  void pick_contact_links();

  std::string path_;
  HandLoadOptions opts_;
  std::string base_dir_;
  HandModel m_;
  // Meshes by (file, scale, with distance grid): links share them.
  std::map<std::tuple<std::string, std::array<double, 3>, bool>, std::shared_ptr<const MeshSurface>>
      mesh_cache_;
};

HandModel HandModelBuilder::build() {
  std::error_code ec;
  if (!fs::exists(path_, ec)) fail("file not found");
  if (fs::is_directory(path_, ec)) fail("is a folder, not a URDF file");
  const std::string text = read_file(path_);
  const urdf_detail::XmlFacts facts = urdf_detail::check_urdf_xml(path_, text);

  ParserLog log;
  const urdf::ModelInterfaceSharedPtr urdf = parse_with_urdfdom(text, log);
  // urdfdom reports some errors (an unknown geometry, say) and goes on without the element:
  // any error is fatal here.
  if (!log.errors.empty()) fail("invalid URDF: " + join(log.errors, "; "));
  if (!urdf) fail("invalid URDF (the parser gave no reason)");
  for (const std::string& w : log.warnings) m_.warnings_.push_back("urdfdom: " + w);

  m_.name_ = urdf->getName();
  m_.source_path_ = path_;
  build_tree(*urdf, facts);
  resolve_mimics(*urdf);

  // Dofs: moving joints that follow no other, in joint order.
  for (size_t j = 0; j < m_.joints_.size(); ++j) {
    HandJoint& joint = m_.joints_[j];
    if (!joint.moves() || joint.has_mimic) continue;
    joint.dof = static_cast<int>(m_.dof_joints_.size());
    joint.q_source = joint.dof;
    m_.dof_joints_.push_back(static_cast<int>(j));
    m_.dof_names_.push_back(joint.name);
  }
  for (HandJoint& joint : m_.joints_)
    if (joint.has_mimic) {
      // Mimic chains were flattened to the joint at their end; point at its dof.
      joint.q_source = m_.joints_[joint.q_source].dof;
    }
  const int n = static_cast<int>(m_.dof_joints_.size());
  m_.lower_.resize(n);
  m_.upper_.resize(n);
  m_.dof_wraps_.assign(n, false);
  for (int i = 0; i < n; ++i) {
    const HandJoint& joint = m_.joints_[m_.dof_joints_[i]];
    const bool wraps = joint.type == JointType::kContinuous;
    m_.dof_wraps_[i] = wraps;
    m_.lower_[i] = wraps ? -M_PI : joint.lower;
    m_.upper_[i] = wraps ? M_PI : joint.upper;
  }

  for (size_t i = 0; i < m_.links_.size(); ++i) {
    const urdf::LinkConstSharedPtr ul = urdf->getLink(m_.links_[i].name);
    add_geometry(*ul, m_.links_[i]);
    add_inertial(*ul, m_.links_[i]);
  }
  m_.surfaces_.reserve(m_.links_.size());
  for (const HandLink& link : m_.links_) m_.surfaces_.emplace_back(link.collision);
  pick_contact_links();
  return std::move(m_);
}

void HandModelBuilder::build_tree(const urdf::ModelInterface& urdf,
                                  const urdf_detail::XmlFacts& facts) {
  // Parent joint of every link, from the joints in file order (check_urdf_xml has made sure
  // they form a tree).
  std::map<std::string, std::string> parent_joint;
  std::map<std::string, std::vector<std::string>> child_joints;
  for (const std::string& jname : facts.joint_order) {
    const auto it = urdf.joints_.find(jname);
    if (it == urdf.joints_.end()) continue;
    const urdf::Joint& j = *it->second;
    if (!urdf.getLink(j.parent_link_name))
      fail("joint " + in_quotes(jname) + ": parent link " + in_quotes(j.parent_link_name) + " not found");
    if (!urdf.getLink(j.child_link_name))
      fail("joint " + in_quotes(jname) + ": child link " + in_quotes(j.child_link_name) + " not found");
    parent_joint.emplace(j.child_link_name, jname);  // one each: see check_urdf_xml
    child_joints[j.parent_link_name].push_back(jname);
  }
  std::string wrist = opts_.wrist_link;
  if (wrist.empty()) {
    std::vector<std::string> roots;
    for (const auto& [lname, link] : urdf.links_)
      if (!parent_joint.count(lname)) roots.push_back(lname);
    if (roots.size() != 1) fail("the links do not form one tree");  // urdfdom reports this first
    wrist = roots.front();
  } else if (!urdf.getLink(wrist)) {
    fail("wrist link " + in_quotes(wrist) + " not found");
  }

  // Depth first from the wrist, children in file order; joint j leads to link j + 1.
  struct Item {
    std::string link;
    int parent;
    std::string joint;
  };
  std::vector<Item> stack = {{wrist, -1, ""}};
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(m_.links_.size());
    HandLink link;
    link.name = item.link;
    link.parent = item.parent;
    m_.links_.push_back(link);
    if (item.parent >= 0) {
      m_.links_[item.parent].children.push_back(index);
      add_joint(*urdf.joints_.at(item.joint), item.parent, index);
    }
    const auto it = child_joints.find(item.link);
    if (it == child_joints.end()) continue;
    for (auto j = it->second.rbegin(); j != it->second.rend(); ++j)
      stack.push_back({urdf.joints_.at(*j)->child_link_name, index, *j});
  }
  if (m_.links_.size() < urdf.links_.size())
    m_.warnings_.push_back(std::to_string(urdf.links_.size() - m_.links_.size()) +
                           " link(s) outside the tree below wrist link " + in_quotes(wrist) +
                           " left out");
}

void HandModelBuilder::add_joint(const urdf::Joint& uj, int parent, int child) {
  const std::string what = "joint " + in_quotes(uj.name);
  HandJoint j;
  j.name = uj.name;
  j.parent_link = parent;
  j.child_link = child;
  j.X_PJ = to_pose(uj.parent_to_joint_origin_transform);
  if (!j.X_PJ.matrix().allFinite()) fail(what + ": origin is not finite");
  switch (uj.type) {
    case urdf::Joint::REVOLUTE: j.type = JointType::kRevolute; break;
    case urdf::Joint::CONTINUOUS: j.type = JointType::kContinuous; break;
    case urdf::Joint::PRISMATIC: j.type = JointType::kPrismatic; break;
    case urdf::Joint::FIXED: j.type = JointType::kFixed; break;
    default: fail(what + ": unsupported joint type");
  }
  if (j.moves()) {
    const Eigen::Vector3d axis = to_vec(uj.axis);
    if (!axis.allFinite()) fail(what + ": axis is not finite");
    if (axis.norm() < 1e-12) fail(what + ": zero axis");
    j.axis = axis.normalized();
  }
  if (uj.limits) {
    j.effort = uj.limits->effort;
    j.velocity = uj.limits->velocity;
  }
  if (j.type == JointType::kRevolute || j.type == JointType::kPrismatic) {
    if (!uj.limits) fail(what + ": no <limit>");
    j.lower = uj.limits->lower;
    j.upper = uj.limits->upper;
    if (!(j.lower <= j.upper))
      fail(what + ": lower limit " + number(j.lower) + " above upper limit " + number(j.upper));
  } else if (j.type == JointType::kContinuous) {
    j.lower = -kInf;
    j.upper = kInf;
  }
  m_.links_[child].parent_joint = static_cast<int>(m_.joints_.size());
  m_.joints_.push_back(j);
}

void HandModelBuilder::resolve_mimics(const urdf::ModelInterface& urdf) {
  const int nj = static_cast<int>(m_.joints_.size());
  for (int i = 0; i < nj; ++i) {
    HandJoint& j = m_.joints_[i];
    const urdf::JointConstSharedPtr uj = urdf.getJoint(j.name);
    if (!uj->mimic) continue;
    const std::string what = "joint " + in_quotes(j.name);
    const std::string& target = uj->mimic->joint_name;
    if (!j.moves()) fail(what + ": a fixed joint cannot mimic another");
    const int t = m_.joint_index(target);
    if (t < 0) {
      if (urdf.getJoint(target))
        fail(what + ": mimics joint " + in_quotes(target) + ", which is outside the hand below " +
             "the wrist link " + in_quotes(m_.links_[0].name));
      fail(what + ": mimics joint " + in_quotes(target) + ", which does not exist");
    }
    if (t == i) fail(what + ": mimics itself");
    if (!m_.joints_[t].moves()) fail(what + ": mimics fixed joint " + in_quotes(target));
    j.has_mimic = true;
    j.mimic.joint = t;
    j.mimic.multiplier = uj->mimic->multiplier;
    j.mimic.offset = uj->mimic->offset;
  }
  // Flatten chains: value = q_multiplier * value(end of chain) + q_offset.
  for (int i = 0; i < nj; ++i) {
    HandJoint& j = m_.joints_[i];
    if (!j.has_mimic) continue;
    double mult = 1.0, off = 0.0;
    int cur = i;
    for (int steps = 0; m_.joints_[cur].has_mimic; ++steps) {
      if (steps > nj) fail("joint " + in_quotes(j.name) + ": mimic joints follow each other in a loop");
      off += mult * m_.joints_[cur].mimic.offset;
      mult *= m_.joints_[cur].mimic.multiplier;
      cur = m_.joints_[cur].mimic.joint;
    }
    j.q_source = cur;  // a joint index until dofs are numbered (see build)
    j.q_multiplier = mult;
    j.q_offset = off;
  }
}

void HandModelBuilder::add_geometry(const urdf::Link& ul, HandLink& link) {
  const std::string owner = "link " + in_quotes(ul.name);
  for (size_t i = 0; i < ul.collision_array.size(); ++i) {
    const auto& c = ul.collision_array[i];
    if (!c || !c->geometry) continue;
    link.collision.push_back(make_shape(*c->geometry, c->origin,
                                        owner + " collision[" + std::to_string(i) + "]", true, true));
  }
  for (size_t i = 0; i < ul.visual_array.size(); ++i) {
    const auto& v = ul.visual_array[i];
    if (!v || !v->geometry) continue;
    link.visual.push_back(make_shape(*v->geometry, v->origin,
                                     owner + " visual[" + std::to_string(i) + "]",
                                     opts_.load_visual_meshes, false));
  }
}

Shape HandModelBuilder::make_shape(const urdf::Geometry& g, const urdf::Pose& origin,
                                   const std::string& what, bool load_mesh, bool collision) {
  Shape s;
  s.X_LS = to_pose(origin);
  if (!s.X_LS.matrix().allFinite()) fail(what + ": origin is not finite");
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  switch (g.type) {
    case urdf::Geometry::BOX: {
      s.type = ShapeType::kBox;
      s.box_size = to_vec(static_cast<const urdf::Box&>(g).dim);
      if (!positive(s.box_size.minCoeff())) fail(what + ": box size must be positive");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      s.type = ShapeType::kCylinder;
      s.radius = c.radius;
      s.length = c.length;
      if (!positive(s.radius) || !positive(s.length))
        fail(what + ": cylinder radius and length must be positive");
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.type = ShapeType::kSphere;
      s.radius = static_cast<const urdf::Sphere&>(g).radius;
      if (!positive(s.radius)) fail(what + ": sphere radius must be positive");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      s.type = ShapeType::kMesh;
      s.mesh_uri = mesh.filename;
      s.mesh_scale = to_vec(mesh.scale);
      if (!s.mesh_scale.allFinite() || s.mesh_scale.cwiseAbs().minCoeff() <= 0.0)
        fail(what + ": mesh scale must be finite and non-zero");
      const ResolvedResource r = resolve_resource(mesh.filename, base_dir_, opts_.package_paths);
      s.mesh_path = r.path;
      if (!r.found()) {
        if (opts_.allow_missing_meshes || !load_mesh) break;
        std::vector<std::string> tried(r.tried.begin(),
                                       r.tried.begin() + std::min<size_t>(r.tried.size(), 4));
        if (r.tried.size() > 4) tried.push_back("...");
        fail(what + ": mesh " + in_quotes(mesh.filename) + " not found" +
             (tried.empty() ? std::string(" (malformed URI)") : " (looked for " + join(tried, ", ") + ")"));
      }
      if (!load_mesh) break;
      // Collision meshes get a distance grid: the penetration query tests them often.
      const auto key = std::make_tuple(
          r.path, std::array<double, 3>{s.mesh_scale.x(), s.mesh_scale.y(), s.mesh_scale.z()}, collision);
      auto it = mesh_cache_.find(key);
      if (it == mesh_cache_.end()) {
        try {
          // Zero-area triangles have no normal for the signed distance: the link surface drops them.
          TriangleMesh link_mesh = remove_degenerate_triangles(load_triangle_mesh(r.path, s.mesh_scale));
          if (link_mesh.empty()) throw InputError(r.path, "mesh has no triangles of non-zero area");
          auto surface = std::make_shared<const MeshSurface>(std::move(link_mesh), collision);
          it = mesh_cache_.emplace(key, std::move(surface)).first;
        } catch (const InputError& e) {
          fail(what + ": " + e.what());
        }
        if (!it->second->closed())
          m_.warnings_.push_back(what + ": mesh " + in_quotes(mesh.filename) +
                                 " is not closed; inside tests near it are approximate");
      }
      s.mesh = it->second;
      break;
    }
    default: fail(what + ": unknown geometry");
  }
  return s;
}

void HandModelBuilder::add_inertial(const urdf::Link& ul, HandLink& link) {
  if (!ul.inertial) return;
  const urdf::Inertial& in = *ul.inertial;
  link.inertial.mass = in.mass;
  link.inertial.X_LI = to_pose(in.origin);
  link.inertial.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const std::string what = "link " + in_quotes(ul.name) + " inertial";
  if (!std::isfinite(in.mass) || in.mass < 0.0) fail(what + ": mass must be finite and >= 0");
  if (!link.inertial.inertia.allFinite() || !link.inertial.X_LI.matrix().allFinite())
    fail(what + ": not finite");
}

void HandModelBuilder::pick_contact_links() {
  if (opts_.contact_links.empty()) {
    for (int i = 0; i < m_.num_links(); ++i)
      if (!m_.surfaces_[i].empty()) m_.contact_links_.push_back(i);
    return;
  }
  for (const std::string& name : opts_.contact_links) {
    const int i = m_.link_index(name);
    if (i < 0)
      fail("contact link " + in_quotes(name) + " not found below the wrist link " +
           in_quotes(m_.links_[0].name));
    if (m_.surfaces_[i].empty()) fail("contact link " + in_quotes(name) + " has no collision geometry");
    if (std::find(m_.contact_links_.begin(), m_.contact_links_.end(), i) == m_.contact_links_.end())
      m_.contact_links_.push_back(i);
  }
}

HandModel load_hand(const std::string& urdf_path, const HandLoadOptions& opts) {
  return HandModelBuilder(urdf_path, opts).build();
}

}  // namespace gengrasp
