// An operator stepping through ranked grasps in the viewer (`gengrasp view
// candidates`): one candidate shown opaque in its colour, the others as
// translucent ghosts (layer "others"), n / p to step; the breakdown of the
// shown one (b: its likelihood by expert and by link, where it came from, its
// contacts and penetration); its reach-to-grasp motion played (m); a asks to
// approve the shown one and y confirms it. Plain data and a key handler: no
// VTK, testable without a window.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "render/builders/candidate_motion.h"
#include "render/builders/candidates_builder.h"
#include "render/builders/picture.h"
#include "render/viewer/viewer_controls.h"

namespace gengrasp::render {

struct ReviewStyle {
  float others_opacity = 0.15f;  // the candidates not shown
  float point_size = 3.0f;
  int max_others = 4;            // ghosts drawn besides the shown candidate, best first
  float contact_point_size = 9.0f;
  double motion_pause = 0.8;     // s held at the squeeze before the motion plays again
  MotionTiming motion;
};

// What the approver (the approval gate, in the app) said: approved with the record written,
// or refused and why.
struct ApprovalOutcome {
  bool approved = false;
  std::string message;
};
using Approver = std::function<ApprovalOutcome(int rank)>;
// Carries out the approved grasp on a driver (the app's: simulation or bridge); `approved` is
// whether it did what it should (lifted, or the controller succeeded), `message` its outcome.
using Executor = std::function<ApprovalOutcome(int rank)>;

class CandidateReview {
 public:
  // Throws InputError when the file has no candidate.
  explicit CandidateReview(CandidateInputs inputs, const ReviewStyle& style = {});

  int count() const { return static_cast<int>(in_.candidates.size()); }
  int index() const { return index_; }  // 0 = the best
  const Candidate& current() const { return in_.candidates[static_cast<std::size_t>(index_)]; }
  void next();      // wraps around
  void previous();  // wraps around

  // Approval in two steps: ask (a), then confirm (y). Confirming runs the approver when one is
  // set (it checks and writes the record; a refusal keeps the window open and is shown); without
  // one the rank is only chosen. approved_rank() is set only when that succeeded.
  void set_approver(Approver approver) { approver_ = std::move(approver); }
  // With an executor the window stays open after the approval, and x executes it.
  void set_executor(Executor executor) { executor_ = std::move(executor); }
  // Runs the executor on the approved rank (x); false, with the reason in the message, when
  // nothing is approved yet or there is no executor.
  bool execute();
  int executions() const { return executions_; }
  void ask_approval();
  bool awaiting_confirmation() const { return pending_.has_value(); }
  // Returns true when the shown candidate is now approved (or chosen, with no approver).
  bool confirm_approval();
  void cancel_approval() { pending_.reset(); }
  std::optional<int> approved_rank() const { return approved_rank_; }
  const std::string& approval_message() const { return approval_message_; }
  bool refused() const { return refused_; }  // the approver refused the last confirmed approval

  void set_breakdown(bool on) { breakdown_ = on; }
  bool breakdown() const { return breakdown_; }
  // The motion of the shown candidate: on, `tick` advances it (and it loops).
  void set_motion(bool on);
  bool motion() const { return motion_; }
  double motion_time() const { return motion_t_; }
  // Advances the motion by dt seconds; true when the picture changed.
  bool tick(double dt);

  // The cloud, the shown candidate (node "shown", layer "shown") and the others (node
  // "others", layer "others"); framed on every candidate. With the breakdown: the points
  // of the view nearest each contact link of the shown one (node "contacts", layer
  // "contacts") and its reasons in the legend.
  Picture picture() const;
  // "candidate 2 of 5: rank 2, log L = -5.75 ..." or the question / the refusal.
  std::string status() const;
  // The breakdown's lines: likelihood by expert and by link, the grasp view, the penetration.
  std::vector<std::string> breakdown_lines() const;
  static std::vector<KeyHelp> keys();

  // n / p step, b breakdown, m motion, a asks, y confirms (kQuit once approved, unless there is
  // an executor), x executes the approved one; any other key while asked cancels; other keys
  // are ignored.
  KeyAction handle(const KeyEvent& key);

  const CandidateInputs& inputs() const { return in_; }

 private:
  CandidateInputs in_;
  ReviewStyle style_;
  int index_ = 0;
  bool breakdown_ = true;
  bool motion_ = false;
  double motion_t_ = 0.0;
  std::optional<int> pending_;  // the rank asked about
  std::optional<int> approved_rank_;
  std::string approval_message_;
  bool refused_ = false;
  Approver approver_;
  Executor executor_;
  int executions_ = 0;
  // Per candidate, per contact link (its "links"): the view's point nearest the link.
  std::vector<std::vector<Eigen::Vector3f>> contact_points_;
};

}  // namespace gengrasp::render
