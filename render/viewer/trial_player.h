// Playing a recorded trial in the viewer (`gengrasp view trial TRIAL.json`), as
// MuJoCo's simulate plays a simulation: the frames of `sim trial --record`
// (core/common/trial_record.h) with the hand-object contact forces as arrows,
// play / pause, single steps, seeking and speed, and a time slider drawn under
// the legend. Plain data and a key handler: no VTK, testable without a window.
#pragma once

#include <string>
#include <vector>

#include "render/builders/picture.h"
#include "render/builders/trial_builder.h"
#include "render/viewer/viewer_controls.h"

namespace gengrasp::render {

struct TrialPlayerStyle {
  TrialFrameStyle frame;
  int slider_cells = 40;    // characters of the time slider
  double seek_step = 1.0;   // s of simulated time per PageUp / PageDown
};

class TrialPlayer {
 public:
  // Throws InputError naming the file when the record has no frames (recorded without
  // --frame-period, or by an older version).
  explicit TrialPlayer(TrialInputs inputs, const TrialPlayerStyle& style = {});

  std::size_t frame_count() const { return in_.record.frames.size(); }
  std::size_t frame() const { return frame_; }
  double time() const { return in_.record.frames[frame_].time; }
  double duration() const { return in_.record.frames.back().time; }
  bool playing() const { return playing_; }
  double speed() const { return speed_; }

  void play();   // from the start when at the end
  void pause() { playing_ = false; }
  void step(int frames);       // pauses; clamped to the first and last frame
  void seek(double seconds);   // to the last frame at or before that time (clamped); keeps playing
  // Advances by dt seconds of wall time (times the speed) when playing; it stops at the end.
  // True when the frame shown changed.
  bool tick(double dt);

  // The frame shown (make_trial_frame_picture) with the slider and the keys in the legend.
  Picture picture() const;
  // "|=====>-----| 3.20 / 11.50 s  x1  playing"
  std::string slider() const;
  std::string status() const;
  static std::vector<KeyHelp> keys();
  // space play / pause, Right / Left (or . / ,) a frame, PageUp / PageDown a second, Home /
  // End, ] / [ faster / slower; other keys are ignored.
  KeyAction handle(const KeyEvent& key);

 private:
  TrialInputs in_;
  TrialPlayerStyle style_;
  std::size_t frame_ = 0;
  bool playing_ = false;
  double speed_ = 1.0;
  double clock_ = 0.0;  // simulated seconds played, when playing
};

}  // namespace gengrasp::render
