// An operator stepping through ranked grasps in the viewer (`gengrasp view
// candidates`): one candidate shown opaque in its colour, the others as
// translucent ghosts (layer "others"), n / p to step, a to approve the shown
// one. Plain data and a key handler: no VTK, testable without a window.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/builders/candidates_builder.h"
#include "render/builders/picture.h"
#include "render/viewer/viewer_controls.h"

namespace gengrasp::render {

struct ReviewStyle {
  float others_opacity = 0.15f;  // the candidates not shown
  float point_size = 3.0f;
  int max_others = 4;            // ghosts drawn besides the shown candidate, best first
};

class CandidateReview {
 public:
  // Throws InputError when the file has no candidate.
  explicit CandidateReview(CandidateInputs inputs, const ReviewStyle& style = {});

  int count() const { return static_cast<int>(in_.candidates.size()); }
  int index() const { return index_; }  // 0 = the best
  const Candidate& current() const { return in_.candidates[static_cast<std::size_t>(index_)]; }
  void next();      // wraps around
  void previous();  // wraps around
  void approve() { approved_rank_ = current().rank; }
  std::optional<int> approved_rank() const { return approved_rank_; }

  // The cloud, the shown candidate (node "shown", layer "shown") and the
  // others (node "others", layer "others"); framed on every candidate.
  Picture picture() const;
  // "candidate 2 of 5: rank 2, log L = -5.75 (n / p: next / previous, a: approve)"
  std::string status() const;
  static std::vector<KeyHelp> keys();

  // n / p step, a approves and asks the viewer to close (kQuit); other keys are ignored.
  KeyAction handle(const KeyEvent& key);

  const CandidateInputs& inputs() const { return in_; }

 private:
  CandidateInputs in_;
  ReviewStyle style_;
  int index_ = 0;
  std::optional<int> approved_rank_;
};

}  // namespace gengrasp::render
