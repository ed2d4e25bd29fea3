// Teaching on screen: the keys of `gengrasp teach --interactive` on a TeachSession
// (hardware/teach/teach_session.h) and what the window shows. Three modes: editing (the hand
// at the wrist pose in the posture edited, or as closed in physics, with the palm's normal and the
// thumb drawn, the touching links and their forces), a trial played back (render/viewer/trial_player.h)
// and the recorded views. Plain data and a key handler: the app drives it with a window or
// with scripted keys (headless).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hardware/teach/teach_session.h"
#include "render/builders/picture.h"
#include "render/viewer/trial_player.h"
#include "render/viewer/viewer_controls.h"

namespace gengrasp::app {

// Writes the spec and the demonstration of what the session shows; returns what it wrote (or
// throws InputError saying why not).
using TeachSaver = std::function<std::string(const hardware::TeachSession&)>;

class TeachWindow {
 public:
  enum class Mode { kEdit, kTrial, kViews };

  explicit TeachWindow(hardware::TeachSession& session, TeachSaver saver = {});

  Mode mode() const { return mode_; }
  // Saved, and nothing edited since.
  bool saved() const { return saved_ && session_.edits() == edits_at_save_; }
  // The last trial's outcome (after l), if any.
  const std::optional<sim::TrialOutcome>& last_trial() const { return trial_; }
  const std::string& message() const { return message_; }  // what the last action said

  // Edit keys (x y z: move, shift: back; i j k: turn; t: palm / world; + -: step; Left / Right:
  // select a finger or joint; Up / Down: move it; o: pre-shape / closed; c: close in physics; l:
  // try the lift and play it; v: the views; e: back to editing; Return or S: save). In a trial
  // the player's keys, in the views Left / Right step through them. Other keys: kIgnored.
  // Letters it has no use for are taken too (kHandled, nothing done) so that the window's own
  // bindings do not act on them (VTK's e and q close the window); only h, q and r pass through.
  render::KeyAction handle(const render::KeyEvent& key);
  // Whether the last key handled was one of the keys above (in its mode).
  bool last_key_known() const { return last_key_known_; }
  bool tick(double dt);  // the trial's playback; true when the picture changed
  // Shift + click on the object while editing: the palm moves to face the point picked. True
  // when it moved (a pick elsewhere, or in another mode, does nothing).
  bool pick(const render::PickEvent& pick);
  // The trial's time slider (in a trial): its range and value, or nullopt; seek_to pauses there.
  std::optional<std::pair<double, double>> slider() const;
  void seek_to(double t);

  render::Picture picture() const;
  std::string status() const;
  static std::vector<render::KeyHelp> keys();

 private:
  render::KeyAction handle_mode(const render::KeyEvent& key);
  render::KeyAction handle_edit(const render::KeyEvent& key);
  render::Picture edit_picture() const;
  render::Picture views_picture() const;
  void play_trial();
  void save();

  hardware::TeachSession& session_;
  TeachSaver saver_;
  Mode mode_ = Mode::kEdit;
  bool saved_ = false;
  int edits_at_save_ = 0;
  bool last_key_known_ = false;
  std::string message_;
  std::optional<sim::TrialOutcome> trial_;
  std::optional<render::TrialPlayer> player_;
  std::vector<hardware::Capture> views_;
  int view_ = 0;
};

}  // namespace gengrasp::app
