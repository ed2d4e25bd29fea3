// A simulated grasp trial (TRIAL.json, core/common/trial_record.h) at its
// recorded moments, side by side: in each panel a patch of the table, the
// object at its pose and the hand's links at theirs, labelled with the moment,
// the time and the hand-object contact points; the legend gives the outcome.
#pragma once

#include <string>
#include <vector>

#include "core/common/trial_record.h"
#include "core/hand/hand_model.h"
#include "render/builders/picture.h"

namespace gengrasp::render {

struct TrialInputs {
  TrialRecord record;
  HandModel hand;
};

// Reads TRIAL.json and its hand (`hand_urdf` when not empty, else the file's
// "hand.urdf"). Throws InputError naming the file and the field.
TrialInputs load_trial_inputs(const std::string& trial_json, const std::string& hand_urdf = {});

struct TrialStyle {
  std::vector<std::string> moments;  // which, in this order; empty: every recorded moment
  Color hand_color{0.78f, 0.76f, 0.72f};
  Color object_color{0.2f, 0.45f, 0.8f};
  Color table_color{0.8f, 0.72f, 0.6f};
  double spacing = 1.15;  // panel pitch as a multiple of the widest panel's width
  double yaw_deg = -30.0;  // the world turned about z in each panel (0: seen along +y)
};

// One panel per moment: node "moment_NAME" with children "table" (layer
// "table"), "object" (layer "object"), "hand" (layer "hand", a child per link)
// and "label" (layer "labels"). Throws InputError for a moment that was not
// recorded or a link the hand does not have.
Picture make_trial_picture(const TrialInputs& in, const TrialStyle& style = {});

struct TrialFrameStyle {
  Color hand_color{0.78f, 0.76f, 0.72f};
  Color object_color{0.2f, 0.45f, 0.8f};
  Color table_color{0.8f, 0.72f, 0.6f};
  Color force_color{0.95f, 0.45f, 0.1f};
  double metres_per_newton = 0.003;  // arrow length per newton of contact force (10 N: 3 cm)
  double min_force = 0.05;          // N: weaker contacts are drawn as points only
  double yaw_deg = -30.0;           // the world turned about z (as the panels are)
};

// Frame `frame` of the record's frames (TrialRecord::frames, `sim trial --record`) in the
// world as recorded: node "table" (a patch under where the object started, layer "table"),
// "object" (layer "object"), "hand" (a child per link, layer "hand") and "forces" (an arrow
// per hand-object contact ending at it, the force the hand applies, layer "forces"); framed on every
// frame of the trial, so that the camera stays still while it plays. Throws InputError for
// a frame out of range or a link the hand does not have.
Picture make_trial_frame_picture(const TrialInputs& in, std::size_t frame, const TrialFrameStyle& style = {});

}  // namespace gengrasp::render
