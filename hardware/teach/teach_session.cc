#include "hardware/teach/teach_session.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/common/pose_json.h"
#include "core/hand/kinematics.h"
#include "hardware/motion/grasp.h"

namespace gengrasp::hardware {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A dof that flexes: its range lies mostly on one side of zero (a finger's flexion), unlike an
// abduction or spread whose range is about symmetric. Closing moves these.
bool flexes(const HandModel& hand, int d) {
  const double lo = hand.lower_limits()[d], hi = hand.upper_limits()[d];
  return hi > 0.0 && hi > 2.0 * std::abs(lo);
}

// The starting wrist: the palm facing +x of the world at the object's middle height, the fingers
// pointing along +y (horizontal, so that closing wraps them round the object), `clearance` from
// the object's -x side.
Pose starting_wrist(const HandModel& hand, const HandStructure& hs, const sim::ObjectModel& object,
                    const Pose& X_WO, double clearance, double wrap_back) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : object.visual.vertices) box.extend(X_WO * v);
  if (box.isEmpty()) box.extend(X_WO.translation());
  // Where the fingers point: from the wrist to the mean of the tips, across the palm normal.
  HandWorkspace ws = make_workspace(hand);
  forward_kinematics(hand, Pose::Identity(), reference_configuration(hand), ws);
  Eigen::Vector3d tips = Eigen::Vector3d::Zero();
  for (const FingerChain& c : hs.chains) tips += ws.X_WL[static_cast<size_t>(c.tip)].translation();
  if (!hs.chains.empty()) tips /= static_cast<double>(hs.chains.size());
  const Eigen::Vector3d n = hs.palm_normal_H.normalized();
  Eigen::Vector3d up = tips - n * n.dot(tips);
  if (up.norm() < 1e-6) up = n.unitOrthogonal();
  up.normalize();
  Eigen::Matrix3d A;  // columns in the wrist frame: the palm normal, the fingers, normal x fingers
  A.col(0) = n;
  A.col(1) = up;
  A.col(2) = n.cross(up);
  // The thumb on the upper side (above the fingers, as in a power grasp): fingers -> -y when
  // normal x fingers points away from it.
  double side = 1.0;
  if (hs.thumb >= 0) {
    const Eigen::Vector3d thumb = ws.X_WL[static_cast<size_t>(hs.chains[static_cast<size_t>(hs.thumb)].tip)].translation();
    if (thumb.dot(A.col(2)) < 0) side = -1.0;
  }
  const Eigen::Matrix3d R_WH = Eigen::Vector3d(1.0, side, side).asDiagonal() * A.transpose();  // normal -> +x
  // The palm's middle `clearance` off the object's side, moved back against the fingers by
  // `wrap_back` of their reach, so that closing wraps them round the object's middle.
  const Eigen::Vector3d palm_H = palm_centre_H(hand);
  const double reach = std::max(0.0, (tips - palm_H).dot(up));
  const Eigen::Vector3d palm_W =
      Eigen::Vector3d(box.min().x() - clearance, box.center().y(), box.center().z()) - wrap_back * reach * (R_WH * up);
  Pose X_WH = Pose::Identity();
  X_WH.linear() = R_WH;
  X_WH.translation() = palm_W - R_WH * palm_H;
  return X_WH;
}

json joints_json(const HandModel& hand, const Eigen::VectorXd& q, const Eigen::VectorXd* unless_equal_to) {
  json j = json::object();
  for (int d = 0; d < hand.num_dof(); ++d) {
    if (unless_equal_to && std::abs(q[d] - (*unless_equal_to)[d]) < 1e-9) continue;
    if (!unless_equal_to && std::abs(q[d]) < 1e-12) continue;
    j[hand.dof_names()[static_cast<size_t>(d)]] = std::round(q[d] * 1e6) / 1e6;
  }
  return j;
}

}  // namespace

TeachSession::TeachSession(const std::string& scene_path, const std::string& hand_urdf,
                           const HandLoadOptions& hand_options, const TeachSessionParams& params)
    : scene_path_(fs::absolute(scene_path).lexically_normal().string()),
      hand_urdf_(fs::absolute(hand_urdf).lexically_normal().string()),
      params_(params),
      scene_(sim::load_scene(scene_path)),
      object_(sim::build_object(scene_.object)),
      settled_(sim::settle_object(scene_, object_)),
      hand_(load_hand(hand_urdf, hand_options)),
      structure_(hand_structure(hand_)) {
  if (!(params.translate_step > 0) || !(params.min_translate_step > 0) ||
      !(params.max_translate_step >= params.min_translate_step) || !(params.joint_step > 0) ||
      !(params.approach_distance >= 0) || params.views < 1 || params.views > 32)
    throw std::invalid_argument("TeachSessionParams: steps must be positive, views 1 to 32");
  translate_step_ = std::clamp(params.translate_step, params.min_translate_step, params.max_translate_step);
  X_OH_ = settled_.X_WO.inverse() * starting_wrist(hand_, structure_, object_, settled_.X_WO, params.start_clearance, params.start_wrap_back);
  q_open_ = reference_configuration(hand_);
  q_closed_ = q_open_;
  for (int d = 0; d < hand_.num_dof(); ++d)
    if (flexes(hand_, d))
      q_closed_[d] = q_open_[d] + params.closed_fraction * (hand_.upper_limits()[d] - q_open_[d]);
  for (const FingerChain& c : structure_.chains)
    if (!c.dofs.empty()) selections_.push_back({"finger " + c.name, c.dofs});
  for (int d = 0; d < hand_.num_dof(); ++d)
    selections_.push_back({"joint " + hand_.dof_names()[static_cast<size_t>(d)], {d}});
  if (selections_.empty()) throw InputError(hand_urdf, "the hand has no actuated joint to teach with");
  approach_axis_H_ = -structure_.palm_normal_H.normalized();
}

namespace {
TeachSessionParams with_spec(TeachSessionParams p, const TeachSpec& spec) {
  p.approach_distance = spec.approach_distance;
  p.views = spec.views;
  p.view_distance = spec.view_distance;
  p.squeeze = spec.squeeze;
  p.crop_radius = spec.crop_radius;
  return p;
}
}  // namespace

TeachSession::TeachSession(const TeachSpec& spec, const HandLoadOptions& hand_options, const TeachSessionParams& params)
    : TeachSession(spec.scene, spec.hand, hand_options, with_spec(params, spec)) {
  if (spec.close != "physics") throw InputError(spec.path, "close: teaching on screen closes in physics (\"physics\")");
  X_OH_ = spec.X_OH;
  teach_postures(spec, hand_, q_open_, q_closed_);
  approach_axis_H_ = spec.approach_axis;
}

void TeachSession::edited() {
  close_.reset();
  ++edits_;
}

void TeachSession::set_X_OH(const Pose& X_OH) {
  X_OH_ = X_OH;
  edited();
}

double TeachSession::rotate_step_deg() const {
  return params_.rotate_step_deg * translate_step_ / params_.translate_step;
}

void TeachSession::scale_steps(double factor) {
  if (!(factor > 0)) throw std::invalid_argument("TeachSession::scale_steps: factor must be positive");
  translate_step_ = std::clamp(translate_step_ * factor, params_.min_translate_step, params_.max_translate_step);
}

void TeachSession::translate(int axis, int sign) {
  if (axis < 0 || axis > 2 || (sign != 1 && sign != -1)) throw std::invalid_argument("TeachSession::translate: axis 0-2, sign +-1");
  const Eigen::Vector3d step = sign * translate_step_ * Eigen::Vector3d::Unit(axis);
  Pose X_WH = this->X_WH();
  if (frame_ == TeachFrame::kPalm) X_WH.translation() += X_WH.linear() * step;
  else X_WH.translation() += step;
  set_X_OH(settled_.X_WO.inverse() * X_WH);
}

void TeachSession::face_point(const Eigen::Vector3d& p_W) {
  if (!p_W.allFinite()) throw std::invalid_argument("TeachSession::face_point: the point must be finite");
  Pose X_WH = this->X_WH();
  const Eigen::Vector3d n_W = X_WH.linear() * structure_.palm_normal_H.normalized();
  const Eigen::Vector3d palm_W = p_W - params_.start_clearance * n_W;
  X_WH.translation() = palm_W - X_WH.linear() * palm_centre_H(hand_);
  set_X_OH(settled_.X_WO.inverse() * X_WH);
}

void TeachSession::rotate(int axis, int sign) {
  if (axis < 0 || axis > 2 || (sign != 1 && sign != -1)) throw std::invalid_argument("TeachSession::rotate: axis 0-2, sign +-1");
  const Eigen::AngleAxisd turn(sign * rotate_step_deg() * M_PI / 180.0, Eigen::Vector3d::Unit(axis));
  Pose X_WH = this->X_WH();
  if (frame_ == TeachFrame::kPalm) X_WH.linear() = X_WH.linear() * turn.toRotationMatrix();
  else X_WH.linear() = turn.toRotationMatrix() * X_WH.linear();  // about the wrist's origin
  set_X_OH(settled_.X_WO.inverse() * X_WH);
}

void TeachSession::set_preshape(const Eigen::VectorXd& q) {
  if (q.size() != hand_.num_dof()) throw InputError(hand_urdf_, "pre-shape: expected " + std::to_string(hand_.num_dof()) + " joint values");
  q_open_ = clamp_to_limits(hand_, q);
  edited();
}

void TeachSession::set_closed(const Eigen::VectorXd& q) {
  if (q.size() != hand_.num_dof()) throw InputError(hand_urdf_, "closed posture: expected " + std::to_string(hand_.num_dof()) + " joint values");
  q_closed_ = clamp_to_limits(hand_, q);
  edited();
}

void TeachSession::select(int delta) {
  const int n = static_cast<int>(selections_.size());
  selected_ = ((selected_ + delta) % n + n) % n;
}

void TeachSession::adjust(int sign) {
  if (sign != 1 && sign != -1) throw std::invalid_argument("TeachSession::adjust: sign +-1");
  const TeachSelection& s = selections_[static_cast<size_t>(selected_)];
  // A finger moves the dofs that flex it (all of them when none does).
  std::vector<int> dofs;
  for (int d : s.dofs)
    if (s.dofs.size() == 1 || flexes(hand_, d)) dofs.push_back(d);
  if (dofs.empty()) dofs = s.dofs;
  Eigen::VectorXd& q = editing_ == TeachPosture::kPreshape ? q_open_ : q_closed_;
  for (int d : dofs) q[d] = std::clamp(q[d] + sign * params_.joint_step, hand_.lower_limits()[d], hand_.upper_limits()[d]);
  edited();
}

Eigen::VectorXd TeachSession::shown_posture() const {
  if (close_) return close_->q;
  return editing_ == TeachPosture::kPreshape ? q_open_ : q_closed_;
}

const sim::PhysicsCloseResult& TeachSession::close() {
  if (!close_) {
    sim::PhysicsCloseParams p;  // teach's defaults (TeachOptions::physics_close)
    p.p_HS = approach_axis_H_ * params_.approach_distance;
    close_ = sim::close_in_physics(scene_, object_, settled_, hand_, X_WH(), q_open_, q_closed_, p);
  }
  return *close_;
}

sim::TrialOutcome TeachSession::try_lift(double frame_period) {
  const Eigen::VectorXd q_grasp = close().q;
  motion::Grasp g;
  g.where = scene_path_;
  const Eigen::Vector3d& axis = approach_axis_H_;
  g.wrist_path = {X_WH() * make_pose(axis * params_.approach_distance, Eigen::Quaterniond::Identity()), X_WH()};
  g.pregrasp = q_open_;
  g.grasp = q_grasp;
  g.squeeze = motion::extrapolate_squeeze(hand_, q_open_, q_grasp, params_.squeeze);
  sim::TrialParams tp;  // teach's trial
  tp.record_snapshots = true;
  tp.frame_period = frame_period;
  return sim::run_trial(scene_, object_, settled_, hand_, g, scene_.seed, tp);
}

std::vector<Capture> TeachSession::capture_views() const {
  sim::Scene scene = scene_;
  const Eigen::Vector3d centre = settled_.X_WO.translation() + Eigen::Vector3d(0, 0, 0.06);  // as teach aims
  scene.cameras = teaching_cameras(centre, params_.views, params_.view_distance);
  std::vector<Capture> out;
  for (int k = 0; k < params_.views; ++k) out.push_back(capture_view(scene, object_, settled_, k));
  return out;
}

std::vector<std::pair<std::string, Pose>> TeachSession::link_poses() const {
  HandWorkspace ws = make_workspace(hand_);
  forward_kinematics(hand_, X_WH(), shown_posture(), ws);
  std::vector<std::pair<std::string, Pose>> out;
  for (int i = 0; i < hand_.num_links(); ++i) out.emplace_back(hand_.link(i).name, ws.X_WL[static_cast<size_t>(i)]);
  return out;
}

TrialRecord TeachSession::snapshot_record() const {
  sim::TrialOutcome o;
  TrialSnapshot s;
  s.moment = close_ ? "closed" : (editing_ == TeachPosture::kPreshape ? "pre-shape" : "closed posture");
  s.X_WH = X_WH();
  s.X_WO = settled_.X_WO;
  s.links = link_poses();
  o.frames.push_back(s);
  o.snapshots.push_back(s);
  return sim::make_trial_record(o, scene_, object_, hand_, hand_urdf_);
}

json TeachSession::spec_json(const std::string& name, const std::string& spec_dir) const {
  const fs::path dir = fs::absolute(spec_dir).lexically_normal();
  const Eigen::Vector3d& axis = approach_axis_H_;
  json spec = {{"name", name},
               {"description", "taught on screen (gengrasp teach --interactive)"},
               {"scene", fs::path(scene_path_).lexically_relative(dir).generic_string()},
               {"hand", fs::path(hand_urdf_).lexically_relative(dir).generic_string()},
               {"wrist_in_object", pose_to_json(X_OH_)},
               {"preshape", joints_json(hand_, q_open_, nullptr)},
               {"closed", joints_json(hand_, q_closed_, &q_open_)},
               {"approach_axis", {axis.x(), axis.y(), axis.z()}},
               {"approach_distance", params_.approach_distance},
               {"views", params_.views},
               {"view_distance", params_.view_distance},
               {"squeeze", params_.squeeze},
               {"crop_radius", params_.crop_radius},
               {"close", "physics"}};
  return spec;
}

}  // namespace gengrasp::hardware
