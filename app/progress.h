// Progress of a command's long steps (training, query densities, annealing, the cases of
// `evaluate`, the trials of `experiment`), one line each on stderr. Shown when stderr is a
// terminal or --progress asks for it, never with --quiet; never on stdout, which holds the
// result (with --json, exactly one JSON document).
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

#include "core/common/stopwatch.h"

namespace gengrasp::app {

// Whether progress is shown: stderr is a terminal or --progress was given, and not --quiet.
inline bool show_progress(bool progress_flag, bool quiet) {
  return !quiet && (progress_flag || ::isatty(STDERR_FILENO) == 1);
}

class Progress {
 public:
  // `command` begins every line ("plan: query densities: ...").
  Progress(std::string command, bool on)
      : command_(std::move(command)), on_(on), t0_(std::chrono::steady_clock::now()) {}

  bool on() const { return on_; }
  double elapsed_s() const { return seconds_since(t0_); }

  // "COMMAND: TEXT".
  void say(const std::string& text) const {
    if (!on_) return;
    std::fprintf(stderr, "%s: %s\n", command_.c_str(), text.c_str());
    std::fflush(stderr);
  }

  // Step `done` of `total` finished: "COMMAND: [done/total] TEXT | 12 s, about 30 s left", the time
  // since this Progress was made and the rest estimated at the mean time per step so far.
  void step(int done, int total, const std::string& text) const {
    if (!on_) return;
    const double elapsed = elapsed_s();
    const double left = done > 0 ? elapsed / done * (total - done) : 0.0;
    std::fprintf(stderr, "%s: [%d/%d] %s | %.0f s, about %.0f s left\n", command_.c_str(), done, total,
                 text.c_str(), elapsed, left);
    std::fflush(stderr);
  }

  // For the core's progress callbacks (PlanProgress, LearnProgress): each message as say(prefix + message).
  std::function<void(const std::string&)> callback(const std::string& prefix = "") const {
    if (!on_) return {};
    return [this, prefix](const std::string& s) { say(prefix + s); };
  }

 private:
  std::string command_;
  bool on_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace gengrasp::app
