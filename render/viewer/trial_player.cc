#include "render/viewer/trial_player.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/common/error.h"

namespace gengrasp::render {

TrialPlayer::TrialPlayer(TrialInputs inputs, const TrialPlayerStyle& style) : in_(std::move(inputs)), style_(style) {
  if (in_.record.frames.empty())
    throw InputError(in_.record.path, "has no frames to play (record the trial with `gengrasp sim trial --record "
                                      "TRIAL.json`, frames every --frame-period; `render trial` draws its moments)");
}

void TrialPlayer::play() {
  if (frame_ + 1 >= frame_count()) frame_ = 0;
  clock_ = time();
  playing_ = true;
}

void TrialPlayer::step(int frames) {
  playing_ = false;
  const long target = static_cast<long>(frame_) + frames;
  frame_ = static_cast<std::size_t>(std::clamp<long>(target, 0, static_cast<long>(frame_count()) - 1));
}

void TrialPlayer::seek(double seconds) {
  const std::vector<TrialSnapshot>& f = in_.record.frames;
  seconds = std::clamp(seconds, f.front().time, f.back().time);
  // The last frame at or before `seconds`.
  const auto after = std::upper_bound(f.begin(), f.end(), seconds,
                                      [](double t, const TrialSnapshot& s) { return t < s.time; });
  frame_ = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (after - f.begin()) - 1));
  clock_ = seconds;
}

bool TrialPlayer::tick(double dt) {
  if (!playing_ || !(dt > 0)) return false;
  const std::size_t before = frame_;
  seek(clock_ + dt * speed_);
  if (frame_ + 1 >= frame_count()) playing_ = false;  // at the end: stop there
  return frame_ != before;
}

std::string TrialPlayer::slider() const {
  const int n = std::max(2, style_.slider_cells);
  const double span = duration() - in_.record.frames.front().time;
  const double at = span > 0 ? (time() - in_.record.frames.front().time) / span : 1.0;
  const int knob = static_cast<int>(std::lround(at * (n - 1)));
  std::string bar = "|";
  for (int i = 0; i < n; ++i) bar += i < knob ? '=' : i == knob ? '>' : '-';
  bar += "| " + fixed(time(), 2) + " / " + fixed(duration(), 2) + " s  x" + fixed(speed_, speed_ < 1 ? 2 : 0) + "  " +
         (playing_ ? "playing" : "paused");
  return bar;
}

Picture TrialPlayer::picture() const {
  Picture pic = make_trial_frame_picture(in_, frame_, style_.frame);
  pic.legend.push_back({slider()});
  pic.legend.push_back({"space: play / pause, Left / Right: a frame, PageUp / PageDown: a second, [ ]: speed"});
  return pic;
}

std::string TrialPlayer::status() const {
  return "frame " + std::to_string(frame_ + 1) + " of " + std::to_string(frame_count()) + ": " +
         in_.record.frames[frame_].moment + " at " + fixed(time(), 2) + " s";
}

std::vector<KeyHelp> TrialPlayer::keys() {
  return {{"space", "play / pause"},
          {"Left / Right (, / .)", "previous / next frame"},
          {"PageUp / PageDown", "a second back / on"},
          {"Home / End", "first / last frame"},
          {"[ / ]", "slower / faster"}};
}

KeyAction TrialPlayer::handle(const KeyEvent& key) {
  if (key.ctrl || key.alt) return KeyAction::kIgnored;
  const std::string& k = key.key;
  if (k == "space") {
    playing_ ? pause() : play();
  } else if (k == "Right" || k == "period") {
    step(1);
  } else if (k == "Left" || k == "comma") {
    step(-1);
  } else if (k == "Prior" || k == "Page_Up") {
    seek(time() - style_.seek_step);
  } else if (k == "Next" || k == "Page_Down") {
    seek(time() + style_.seek_step);
  } else if (k == "Home") {
    step(-static_cast<int>(frame_count()));
  } else if (k == "End") {
    step(static_cast<int>(frame_count()));
  } else if (k == "bracketright") {
    speed_ = std::min(16.0, 2 * speed_);
  } else if (k == "bracketleft") {
    speed_ = std::max(1.0 / 16, 0.5 * speed_);
  } else {
    return KeyAction::kIgnored;
  }
  return KeyAction::kHandled;
}

}  // namespace gengrasp::render
