// Teaching on screen (`gengrasp teach --interactive SCENE --hand URDF`): the state an operator
// edits while placing the hand by hand (the wrist pose in the object's frame, the pre-shape h^t
// and the closed posture closing heads for) and the physics they try it in: closing to contact
// (physics_close.h), the whole trial (grasp_trial.h), the views teaching records. What is saved
// is a teaching spec (teach.h's format) and the demonstration `teach` makes of it, so a grasp
// taught on screen is the grasp `gengrasp teach SPEC` teaches again. No window here: the app's
// window (app/teach_window.h) maps keys onto these edits.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/pose.h"
#include "core/common/trial_record.h"
#include "core/hand/hand_model.h"
#include "core/hand/hand_structure.h"
#include "hardware/camera/sim_capture.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/grasp_trial.h"
#include "hardware/sim/trial/physics_close.h"
#include "hardware/sim/trial/settle.h"
#include "hardware/teach/teach.h"

namespace gengrasp::hardware {

// The spec's fields the keys do not edit, and the steps the keys move by.
struct TeachSessionParams {
  double translate_step = 0.01;    // m per key press (scaled by 2 or 1/2, within the two below)
  double min_translate_step = 0.0005;
  double max_translate_step = 0.05;
  double rotate_step_deg = 5.0;    // per key press (scaled with the translation step)
  double joint_step = 0.05;        // rad (m for prismatic joints) per key press
  double start_clearance = 0.02;   // m between the object's side and the palm's middle at the start
  double start_wrap_back = 0.4;    // the palm moved back against the fingers by this fraction of their reach
  double closed_fraction = 0.8;    // the starting closed posture: this far towards the upper limit (flexing dofs)
  // m the wrist backs off along -palm normal (the spec's approach); the spec's views,
  // view_distance, squeeze and crop_radius: TeachSpec's defaults (teach.h), stated once there.
  double approach_distance = TeachSpec{}.approach_distance;
  int views = TeachSpec{}.views;
  double view_distance = TeachSpec{}.view_distance;
  double squeeze = TeachSpec{}.squeeze;
  double crop_radius = TeachSpec{}.crop_radius;
};

// Which frame wrist moves are in.
enum class TeachFrame { kPalm, kWorld };
// Which posture the joint keys edit (and the hand shows).
enum class TeachPosture { kPreshape, kClosed };

// What the joint keys select: a whole finger (every dof of the chain) or one dof.
struct TeachSelection {
  std::string name;       // "finger thumb_base" or "joint thumb_mcp"
  std::vector<int> dofs;  // indices into q
};

class TeachSession {
 public:
  // Loads the scene (settling its object on the table) and the hand; the wrist starts beside the
  // object with the palm facing it, the fingers open (every dof at 0 within its limits), the
  // closed posture flexed `closed_fraction` of the way (dofs whose range is one-sided). Throws
  // InputError naming the file for a bad scene or hand.
  TeachSession(const std::string& scene_path, const std::string& hand_urdf, const HandLoadOptions& hand_options = {},
               const TeachSessionParams& params = {});
  // Starts from a teaching spec (teach.h: its scene, hand, wrist, postures, approach, views and
  // squeeze), to edit a demonstration taught before.
  explicit TeachSession(const TeachSpec& spec, const HandLoadOptions& hand_options = {},
                        const TeachSessionParams& params = {});

  const HandModel& hand() const { return hand_; }
  const HandStructure& structure() const { return structure_; }
  const sim::Scene& scene() const { return scene_; }
  const sim::ObjectModel& object() const { return object_; }
  const sim::SettledObject& settled() const { return settled_; }
  const std::string& scene_path() const { return scene_path_; }
  const std::string& hand_urdf() const { return hand_urdf_; }
  const TeachSessionParams& params() const { return params_; }

  // --- The wrist ---
  const Pose& X_OH() const { return X_OH_; }
  // The hand-frame direction the wrist backs off along before the grasp (-palm normal unless a
  // spec said otherwise).
  const Eigen::Vector3d& approach_axis_H() const { return approach_axis_H_; }    // wrist in the object's settled frame (the spec's wrist_in_object)
  Pose X_WH() const { return settled_.X_WO * X_OH_; }
  void set_X_OH(const Pose& X_OH);
  TeachFrame frame() const { return frame_; }
  void toggle_frame() { frame_ = frame_ == TeachFrame::kPalm ? TeachFrame::kWorld : TeachFrame::kPalm; }
  // One step along (+1) or against (-1) axis 0, 1, 2 (x, y, z) of the palm's frame (the wrist
  // link's) or the world's; world rotations turn about the wrist's origin.
  void translate(int axis, int sign);
  void rotate(int axis, int sign);
  // Moves the wrist (turning nothing) so that the palm's middle is `start_clearance` from p_W
  // along the palm's normal: the palm then faces that point (a point picked on the object).
  void face_point(const Eigen::Vector3d& p_W);
  double translate_step() const { return translate_step_; }
  double rotate_step_deg() const;
  // Doubles (factor 2) or halves (0.5) both steps, within the params' range.
  void scale_steps(double factor);

  // --- The postures ---
  TeachPosture editing() const { return editing_; }
  void toggle_posture() { editing_ = editing_ == TeachPosture::kPreshape ? TeachPosture::kClosed : TeachPosture::kPreshape; }
  const Eigen::VectorXd& preshape() const { return q_open_; }
  const Eigen::VectorXd& closed() const { return q_closed_; }
  void set_preshape(const Eigen::VectorXd& q);  // clamped into the limits; sizes num_dof (InputError otherwise)
  void set_closed(const Eigen::VectorXd& q);
  // Fingers first (in the hand's chain order), then every dof.
  const std::vector<TeachSelection>& selections() const { return selections_; }
  int selected() const { return selected_; }
  void select(int delta);  // wraps around
  // The selected dofs of the edited posture by sign * joint_step, each clamped into its limits.
  void adjust(int sign);
  // The posture the hand is drawn in: the edited one, or h^g once closed in physics (until the
  // next edit).
  Eigen::VectorXd shown_posture() const;

  // --- Physics ---
  // Closes from the pre-shape towards the closed posture as teaching does (the wrist moved in along
  // the approach); kept until the next edit.
  const sim::PhysicsCloseResult& close();
  const std::optional<sim::PhysicsCloseResult>& last_close() const { return close_; }
  // Closes (when not yet) and tries the grasp in the trial teaching runs (the squeeze of the
  // params), recording frames every `frame_period` s for playback.
  sim::TrialOutcome try_lift(double frame_period = 0.05);
  // The views teaching records (the same ring of cameras), without writing anything.
  std::vector<Capture> capture_views() const;
  int edits() const { return edits_; }  // moves and posture changes so far

  // --- Drawing ---
  // X_WL of every link, the wrist at X_WH() and the hand in shown_posture().
  std::vector<std::pair<std::string, Pose>> link_poses() const;
  // The scene as a one-frame trial record (object, table, hand links) for the trial picture.
  TrialRecord snapshot_record() const;

  // --- Saving ---
  // The teaching spec (teach.h) of what is shown, paths relative to `spec_dir`.
  nlohmann::json spec_json(const std::string& name, const std::string& spec_dir) const;

 private:
  void edited();

  std::string scene_path_, hand_urdf_;
  TeachSessionParams params_;
  sim::Scene scene_;
  sim::ObjectModel object_;
  sim::SettledObject settled_;
  HandModel hand_;
  HandStructure structure_;
  Pose X_OH_ = Pose::Identity();
  Eigen::Vector3d approach_axis_H_ = -Eigen::Vector3d::UnitX();
  TeachFrame frame_ = TeachFrame::kPalm;
  TeachPosture editing_ = TeachPosture::kPreshape;
  double translate_step_ = 0.01;
  Eigen::VectorXd q_open_, q_closed_;
  std::vector<TeachSelection> selections_;
  int selected_ = 0;
  std::optional<sim::PhysicsCloseResult> close_;
  int edits_ = 0;
};

}  // namespace gengrasp::hardware
