// The hand: an immutable kinematic tree of links and joints below one wrist link, loaded
// from URDF (see load_hand). Algorithms take the model plus a per-thread workspace
// (kinematics.h), Pinocchio-style, so that hot loops allocate nothing.
//
// Links are stored parents first, depth first from the wrist (link 0), children in the
// order their joints appear in the file. Joint j is the parent joint of link j + 1.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/common/pose.h"
#include "core/hand/link_surface.h"
#include "core/hand/shape.h"

namespace gengrasp {

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

// "fixed", "revolute", "continuous", "prismatic".
const char* joint_type_name(JointType type);

struct Inertial {
  double mass = 0.0;                                    // [kg]
  Pose X_LI = Pose::Identity();                         // inertia frame (origin at the COM)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    // about the COM, in I [kg m^2]
};

struct HandLink {
  std::string name;
  int parent = -1;        // parent link index; -1 for the wrist
  int parent_joint = -1;  // index of the joint whose child this is; -1 for the wrist
  std::vector<int> children;
  std::vector<Shape> collision;  // URDF <collision> elements
  std::vector<Shape> visual;     // URDF <visual> elements
  Inertial inertial;
};

struct Mimic {
  int joint = -1;  // the joint followed (index into joints)
  double multiplier = 1.0;
  double offset = 0.0;  // value = multiplier * value(joint) + offset
};

struct HandJoint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Pose X_PJ = Pose::Identity();  // joint frame J (the child frame at zero) in the parent frame P
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, in J (unused for fixed joints)
  double lower = 0.0, upper = 0.0;  // [rad] or [m]; continuous: -inf, +inf; fixed: 0, 0
  double effort = 0.0, velocity = 0.0;  // URDF <limit>, 0 when absent
  bool has_mimic = false;
  Mimic mimic;        // when has_mimic
  int dof = -1;       // index into q for actuated joints; -1 for fixed and mimic joints
  // Every moving joint's value is q_multiplier * q[q_source] + q_offset (mimic chains
  // flattened; q_source == dof, multiplier 1, offset 0 for actuated joints).
  int q_source = -1;
  double q_multiplier = 1.0;
  double q_offset = 0.0;

  bool moves() const { return type != JointType::kFixed; }
};

class HandModel {
 public:
  const std::string& name() const { return name_; }              // <robot name>
  const std::string& source_path() const { return source_path_; } // the URDF file

  int num_links() const { return static_cast<int>(links_.size()); }
  int num_joints() const { return static_cast<int>(joints_.size()); }
  // Actuated degrees of freedom: the size of q.
  int num_dof() const { return static_cast<int>(dof_joints_.size()); }

  const std::vector<HandLink>& links() const { return links_; }
  const HandLink& link(int i) const { return links_[i]; }
  const std::vector<HandJoint>& joints() const { return joints_; }
  const HandJoint& joint(int i) const { return joints_[i]; }

  // Index by name, -1 when absent.
  int link_index(const std::string& name) const;
  int joint_index(const std::string& name) const;
  // Index into q of the actuated joint `name`, -1 when absent, fixed or mimic.
  int dof_index(const std::string& joint_name) const;

  // Names of the actuated joints, in q order.
  const std::vector<std::string>& dof_names() const { return dof_names_; }
  // Joint index of each dof.
  const std::vector<int>& dof_joints() const { return dof_joints_; }
  // Limits per dof [rad] or [m]; continuous joints report one turn, [-pi, pi].
  const Eigen::VectorXd& lower_limits() const { return lower_; }
  const Eigen::VectorXd& upper_limits() const { return upper_; }
  // Whether each dof is a continuous joint (its differences wrap, see joint_difference).
  const std::vector<bool>& dof_wraps() const { return dof_wraps_; }

  // The wrist link: the root of the hand's tree, always link 0.
  int wrist_link() const { return 0; }
  // Links that may touch objects (default: every link with collision geometry).
  const std::vector<int>& contact_links() const { return contact_links_; }
  // Surface of a link's collision geometry, in the link frame.
  const LinkSurface& surface(int link) const { return surfaces_[link]; }

  // Non-fatal remarks of the loader (links outside the wrist's tree, parser warnings).
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  friend class HandModelBuilder;
  std::string name_, source_path_;
  std::vector<HandLink> links_;
  std::vector<HandJoint> joints_;
  std::vector<std::string> dof_names_;
  std::vector<int> dof_joints_;
  Eigen::VectorXd lower_, upper_;
  std::vector<bool> dof_wraps_;
  std::vector<int> contact_links_;
  std::vector<LinkSurface> surfaces_;
  std::vector<std::string> warnings_;
};

struct HandLoadOptions {
  // The link the hand hangs from; its pose is the wrist pose. Empty: the URDF's root link.
  // Links outside its subtree are left out of the model.
  std::string wrist_link;
  // Links that may touch objects. Empty: every link with collision geometry.
  std::vector<std::string> contact_links;
  // Folders searched for package://NAME/... files (see resource_path.h).
  std::vector<std::string> package_paths;
  // Keep going when a mesh file is missing, leaving that shape without geometry (for
  // reporting, as `hand info` does); otherwise a missing mesh is an InputError.
  bool allow_missing_meshes = false;
  // Read the meshes of <visual> elements too (drawing); collision meshes are always read.
  bool load_visual_meshes = true;
};

// Loads a hand from a URDF file. Throws InputError naming the file and the element for a
// missing file or mesh, malformed XML, unknown joint type, zero axis, kinematic loop, mimic
// joint following nothing, non-finite numbers, unknown wrist or contact link names.
HandModel load_hand(const std::string& urdf_path, const HandLoadOptions& opts = {});

// --- Joint space (the hand-configuration model, method.md Eqs. 25-26) ---

// a - b per dof, with continuous dofs wrapped into [-pi, pi). Sizes num_dof.
Eigen::VectorXd joint_difference(const HandModel& model, const Eigen::VectorXd& a,
                                 const Eigen::VectorXd& b);

// ||a - b||^2 and ||a - b|| over dofs (continuous dofs wrapped); the squared form is the
// distance in the weight exp(-alpha ||h_c(gamma) - h^g||^2) of Eq. 26.
double joint_distance_squared(const HandModel& model, const Eigen::VectorXd& a,
                              const Eigen::VectorXd& b);
double joint_distance(const HandModel& model, const Eigen::VectorXd& a, const Eigen::VectorXd& b);

// q clamped into [lower_limits, upper_limits]; continuous dofs wrapped into [-pi, pi).
Eigen::VectorXd clamp_to_limits(const HandModel& model, const Eigen::VectorXd& q);
bool within_limits(const HandModel& model, const Eigen::VectorXd& q, double tolerance = 0.0);

// The planner's squeeze gamma past the grasp (Eq. 25; the default of ExpertParams::squeeze_gamma,
// which documents the choice). A hand-written grasp without a squeeze uses its own factor
// (motion::kHandWrittenSqueezeFactor, hardware/motion/grasp.h).
constexpr double kDefaultSqueezeGamma = -1.0;

// The squeeze configuration, Eq. 25 continued past the grasp: q_grasp + gamma * delta_open, with
// delta_open = pre-shape - grasp (gamma < 0 drives the fingers past the grasp, where they stop on
// the object), clamped to the limits.
Eigen::VectorXd squeeze_configuration(const HandModel& model, const Eigen::VectorXd& q_grasp,
                                      const Eigen::VectorXd& delta_open, double gamma);

// Zero clamped into the limits: the configuration used for bounds and collision filtering.
Eigen::VectorXd reference_configuration(const HandModel& model);

// What a joint value read from a file may be (issue 19: a joint at 2^31 rad ran a trial for ever).
constexpr double kMaxWrappingJointValue = 4 * 3.14159265358979;  // rad: two turns of a continuous joint
constexpr double kJointLimitSlack = 0.5;  // rad past a limit (a squeeze may be extrapolated past it)

// Whether `value` may stand for actuated joint `dof`: finite, within `slack` of its limits, within
// two turns for a continuous joint. The one rule every reader of joint values applies.
bool joint_value_in_range(const HandModel& hand, int dof, double value, double slack = kJointLimitSlack);

// "joint 'NAME' = V is far outside its limits [lo, hi]", numbers in short form (V may be 1e300).
std::string joint_range_message(const HandModel& hand, int dof, double value);

// Actuated joint values given by name, in the hand's q order (unnamed joints 0).
// Throws InputError naming `where` for a joint the hand does not have, or a value that is not
// finite or lies more than kJointLimitSlack outside the joint's limits (two turns: continuous).
Eigen::VectorXd joint_vector(const HandModel& hand, const std::map<std::string, double>& joints,
                             const std::string& where);

}  // namespace gengrasp
