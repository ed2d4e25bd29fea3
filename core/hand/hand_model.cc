#include "core/hand/hand_model.h"

#include "core/common/check.h"
#include "core/common/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gengrasp {

const char* joint_type_name(JointType type) {
  switch (type) {
    case JointType::kFixed: return "fixed";
    case JointType::kRevolute: return "revolute";
    case JointType::kContinuous: return "continuous";
    case JointType::kPrismatic: return "prismatic";
  }
  return "?";
}

int HandModel::link_index(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

int HandModel::joint_index(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

int HandModel::dof_index(const std::string& joint_name) const {
  const int j = joint_index(joint_name);
  return j < 0 ? -1 : joints_[j].dof;
}

Eigen::VectorXd joint_difference(const HandModel& model, const Eigen::VectorXd& a,
                                 const Eigen::VectorXd& b) {
  GENGRASP_CHECK_ARGUMENT_SIZE(a.size(), model.num_dof(), "configuration a");
  GENGRASP_CHECK_ARGUMENT_SIZE(b.size(), model.num_dof(), "configuration b");
  Eigen::VectorXd d = a - b;
  const auto& wraps = model.dof_wraps();
  for (int i = 0; i < d.size(); ++i)
    if (wraps[i]) d[i] = d[i] - 2.0 * M_PI * std::floor((d[i] + M_PI) / (2.0 * M_PI));
  return d;
}

double joint_distance_squared(const HandModel& model, const Eigen::VectorXd& a,
                              const Eigen::VectorXd& b) {
  GENGRASP_CHECK_ARGUMENT_SIZE(a.size(), model.num_dof(), "configuration a");
  GENGRASP_CHECK_ARGUMENT_SIZE(b.size(), model.num_dof(), "configuration b");
  const auto& wraps = model.dof_wraps();
  double sum = 0.0;
  for (int i = 0; i < a.size(); ++i) {
    double d = a[i] - b[i];
    if (wraps[i]) d -= 2.0 * M_PI * std::floor((d + M_PI) / (2.0 * M_PI));
    sum += d * d;
  }
  return sum;
}

double joint_distance(const HandModel& model, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return std::sqrt(joint_distance_squared(model, a, b));
}

Eigen::VectorXd clamp_to_limits(const HandModel& model, const Eigen::VectorXd& q) {
  GENGRASP_CHECK_ARGUMENT_SIZE(q.size(), model.num_dof(), "q");
  Eigen::VectorXd out = q.cwiseMax(model.lower_limits()).cwiseMin(model.upper_limits());
  // Continuous dofs wrap into [-pi, pi) instead of stopping at a limit.
  for (int i = 0; i < q.size(); ++i)
    if (model.dof_wraps()[i]) out[i] = q[i] - 2.0 * M_PI * std::floor((q[i] + M_PI) / (2.0 * M_PI));
  return out;
}

Eigen::VectorXd squeeze_configuration(const HandModel& model, const Eigen::VectorXd& q_grasp,
                                      const Eigen::VectorXd& delta_open, double gamma) {
  GENGRASP_CHECK_ARGUMENT_SIZE(delta_open.size(), q_grasp.size(), "delta_open");
  return clamp_to_limits(model, q_grasp + gamma * delta_open);
}

bool within_limits(const HandModel& model, const Eigen::VectorXd& q, double tolerance) {
  GENGRASP_CHECK_ARGUMENT_SIZE(q.size(), model.num_dof(), "q");
  for (int i = 0; i < q.size(); ++i) {
    if (model.dof_wraps()[i]) continue;
    if (q[i] < model.lower_limits()[i] - tolerance || q[i] > model.upper_limits()[i] + tolerance)
      return false;
  }
  return true;
}

Eigen::VectorXd reference_configuration(const HandModel& model) {
  return clamp_to_limits(model, Eigen::VectorXd::Zero(model.num_dof()));
}

bool joint_value_in_range(const HandModel& hand, int dof, double value, double slack) {
  GENGRASP_CHECK(dof >= 0 && dof < hand.num_dof(), "joint_value_in_range: no such joint");
  if (!std::isfinite(value)) return false;
  if (hand.dof_wraps()[dof]) return std::abs(value) <= kMaxWrappingJointValue;
  return value >= hand.lower_limits()[dof] - slack && value <= hand.upper_limits()[dof] + slack;
}

std::string joint_range_message(const HandModel& hand, int dof, double value) {
  GENGRASP_CHECK(dof >= 0 && dof < hand.num_dof(), "joint_range_message: no such joint");
  char text[256];
  const std::string& name = hand.dof_names()[static_cast<size_t>(dof)];
  if (hand.dof_wraps()[dof])
    std::snprintf(text, sizeof text, "joint '%s' = %.6g is more than two turns (or not finite)", name.c_str(), value);
  else
    std::snprintf(text, sizeof text, "joint '%s' = %.6g is far outside its limits [%.6g, %.6g]", name.c_str(), value,
                  hand.lower_limits()[dof], hand.upper_limits()[dof]);
  return text;
}

Eigen::VectorXd joint_vector(const HandModel& hand, const std::map<std::string, double>& joints,
                             const std::string& where) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(hand.num_dof());
  for (const auto& [name, value] : joints) {
    const int i = hand.dof_index(name);
    if (i < 0) throw InputError(where, "joint '" + name + "' is not an actuated joint of hand '" + hand.name() + "'");
    if (!joint_value_in_range(hand, i, value)) throw InputError(where, joint_range_message(hand, i, value));
    q[i] = value;
  }
  return q;
}

}  // namespace gengrasp
