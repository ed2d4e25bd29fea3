#include "render/viewer/candidate_review.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/common/error.h"
#include "core/hand/kinematics.h"
#include "render/builders/demo_builder.h"
#include "render/builders/hand_builder.h"
#include "render/scene/point_set.h"
#include "render/scene/text_label.h"

namespace gengrasp::render {
namespace {

constexpr double kContactReach = 0.03;  // m: a contact link's nearest view point further than this is not drawn

// The point of `cloud` nearest the centre of link `link`'s first shape (its frame when it has
// none) for the hand in ws; NaN when none lies within kContactReach.
Eigen::Vector3f nearest_view_point(const HandModel& hand, const HandWorkspace& ws, int link, const PointCloud& cloud) {
  const HandLink& L = hand.links()[static_cast<std::size_t>(link)];
  Pose X_LS = Pose::Identity();
  if (!L.collision.empty()) X_LS = L.collision.front().X_LS;
  else if (!L.visual.empty()) X_LS = L.visual.front().X_LS;
  const Eigen::Vector3f p = (ws.X_WL[static_cast<std::size_t>(link)] * X_LS).translation().cast<float>();
  float best = static_cast<float>(kContactReach * kContactReach);
  Eigen::Vector3f q = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  for (const Eigen::Vector3f& c : cloud.points) {
    const float d = (c - p).squaredNorm();
    if (d < best) best = d, q = c;
  }
  return q;
}

}  // namespace

CandidateReview::CandidateReview(CandidateInputs inputs, const ReviewStyle& style)
    : in_(std::move(inputs)), style_(style) {
  if (in_.candidates.empty()) throw InputError(in_.path, "has no candidate to review");
  HandWorkspace ws = make_workspace(in_.hand);
  for (const Candidate& c : in_.candidates) {
    forward_kinematics(in_.hand, c.X_WH, c.q, ws);
    std::vector<Eigen::Vector3f> points;
    for (const CandidateLinkTerm& t : c.links)
      points.push_back(nearest_view_point(in_.hand, ws, in_.hand.link_index(t.link), in_.cloud));
    contact_points_.push_back(std::move(points));
  }
}

void CandidateReview::next() {
  index_ = (index_ + 1) % count();
  motion_t_ = 0.0;
}

void CandidateReview::previous() {
  index_ = (index_ + count() - 1) % count();
  motion_t_ = 0.0;
}

void CandidateReview::ask_approval() {
  pending_ = current().rank;
  approval_message_.clear();
}

bool CandidateReview::confirm_approval() {
  if (!pending_) return false;
  const int rank = *pending_;
  pending_.reset();
  if (!approver_) {
    approved_rank_ = rank;
    approval_message_ = "rank " + std::to_string(rank) + " chosen (no approval record: give --view and -o)";
    return true;
  }
  const ApprovalOutcome out = approver_(rank);
  approval_message_ = out.message;
  refused_ = !out.approved;
  if (out.approved) approved_rank_ = rank;
  return out.approved;
}

bool CandidateReview::execute() {
  if (!approved_rank_ || !approver_) {
    approval_message_ = "nothing approved to execute (a, then y, with --view and -o)";
    return false;
  }
  if (!executor_) {
    approval_message_ = "no driver to execute on (give --sim SCENE or --bridge HOST:PORT)";
    return false;
  }
  ++executions_;
  const ApprovalOutcome out = executor_(*approved_rank_);
  approval_message_ = out.message;
  return out.approved;
}

void CandidateReview::set_motion(bool on) {
  motion_ = on;
  motion_t_ = 0.0;
}

bool CandidateReview::tick(double dt) {
  if (!motion_ || !(dt > 0)) return false;
  const double period = motion_duration(current(), style_.motion) + style_.motion_pause;
  motion_t_ = std::fmod(motion_t_ + dt, std::max(period, 1e-3));
  return true;
}

std::vector<std::string> CandidateReview::breakdown_lines() const {
  const Candidate& c = current();
  std::vector<std::string> lines;
  if (c.experts) {
    const CandidateExperts& e = *c.experts;
    lines.push_back("log L " + fixed(c.log_likelihood, 2) + ": query " + fixed(e.query, 2) + " (exponent " +
                    fixed(e.query_exponent, 2) + "), hand config " + fixed(e.hand_config, 2) + ", collision " +
                    fixed(e.collision, 2));
    lines.push_back("deepest penetration " + fixed(1000.0 * e.max_penetration_m, 1) + " mm");
  } else {
    lines.push_back("no expert terms in the file");
  }
  if (!c.demonstration.empty())
    lines.push_back("from " + c.demonstration + ", view " + std::to_string(c.view) + ", grasp " + std::to_string(c.grasp) +
                    (c.seed_link.empty() ? "" : "; generated from " + c.seed_link));
  const std::vector<Eigen::Vector3f>& points = contact_points_[static_cast<std::size_t>(index_)];
  for (std::size_t i = 0; i < c.links.size(); ++i) {
    const CandidateLinkTerm& t = c.links[i];
    lines.push_back("  " + t.link + ": log query " + fixed(t.log_query, 2) + ", prototype " + std::to_string(t.prototype) +
                    (points[i].allFinite() ? "" : " (no view point within 3 cm)"));
  }
  return lines;
}

Picture CandidateReview::picture() const {
  Picture pic;
  pic.fit = view_fit(in_.cloud);
  pic.fit.margin = 1.0;
  pic.scene.root.add_child(Node("cloud", Pose::Identity(), "cloud"))
      .add(grey_cloud(in_.cloud.points, pic.fit.up, style_.point_size));
  Node shown("shown", Pose::Identity(), "shown");
  Node others("others", Pose::Identity(), "others");
  HandWorkspace ws = make_workspace(in_.hand);
  int ghosts = 0;  // drawn so far, best first
  std::string phase;
  for (int i = 0; i < count(); ++i) {
    const Candidate& c = in_.candidates[static_cast<std::size_t>(i)];
    forward_kinematics(in_.hand, c.X_WH, c.q, ws);
    const Eigen::AlignedBox3d box = hand_bounds(in_.hand, ws);
    pic.focus.extend(box);
    if (i != index_ && ghosts++ >= style_.max_others) continue;
    Pose X_WH = c.X_WH;
    if (i == index_ && motion_) {
      // The shown hand where the motion has it; the frame stays on every candidate's grasp.
      const MotionPose m = pose_along_motion(c, motion_t_, style_.motion);
      X_WH = m.X_WH;
      phase = m.phase;
      forward_kinematics(in_.hand, m.X_WH, m.q, ws);
      pic.focus.extend(hand_bounds(in_.hand, ws));
    }
    HandStyle hs;
    hs.color = link_color(i);
    hs.opacity = i == index_ ? 1.0f : style_.others_opacity;
    hs.layer.clear();  // the parent's: "shown" or "others"
    Node node("candidate_" + std::to_string(c.rank));
    node.add_child(make_hand_node(in_.hand, ws, X_WH, hs));
    if (i == index_) {
      TextLabel label;
      label.position = Eigen::Vector3d(box.center().x(), box.center().y(), box.max().z());
      label.text = "#" + std::to_string(c.rank) + (phase.empty() ? "" : " " + phase);
      label.color = hs.color;
      label.anchor = TextAnchor::kCenter;
      label.offset_y = 8;
      node.add(label);
    }
    (i == index_ ? shown : others).add_child(std::move(node));
  }
  pic.scene.root.add_child(std::move(shown));
  pic.scene.root.add_child(std::move(others));
  if (breakdown_) {
    PointSet contacts;
    contacts.size = style_.contact_point_size;
    const Candidate& c = current();
    const std::vector<Eigen::Vector3f>& points = contact_points_[static_cast<std::size_t>(index_)];
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!points[i].allFinite()) continue;
      contacts.positions.push_back(points[i]);
      contacts.colors.push_back(link_color(in_.hand.link_index(c.links[i].link)));
    }
    if (!contacts.positions.empty()) pic.scene.root.add_child(Node("contacts", Pose::Identity(), "contacts")).add(contacts);
  }
  if (!pic.focus.isEmpty()) {
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant(0.015);
    pic.focus = Eigen::AlignedBox3d(pic.focus.min() - pad, pic.focus.max() + pad);
  }
  const Candidate& c = current();
  pic.legend.push_back({std::to_string(count()) + " candidates in " + std::filesystem::path(in_.path).filename().string()});
  pic.legend.push_back(key_line("#" + std::to_string(c.rank) + "  log L = " + fixed(c.log_likelihood, 2) + " (shown)",
                                link_color(index_)));
  if (breakdown_)
    for (const std::string& line : breakdown_lines()) pic.legend.push_back({line});
  pic.legend.push_back({"n / p: step, b: breakdown, m: motion, a: approve, x: execute, h: help"});
  return pic;
}

std::string CandidateReview::status() const {
  if (pending_)
    return "approve rank " + std::to_string(*pending_) + " of " + std::filesystem::path(in_.path).filename().string() +
           "? y: approve, any other key: cancel";
  const Candidate& c = current();
  std::string s = "candidate " + std::to_string(index_ + 1) + " of " + std::to_string(count()) + ": rank " +
                  std::to_string(c.rank) + ", log L = " + fixed(c.log_likelihood, 2);
  if (motion_) s += "  [motion " + fixed(motion_t_, 1) + " s]";
  if (approved_rank_) s += "  [approved rank " + std::to_string(*approved_rank_) + "]";
  if (!approval_message_.empty()) s += "  " + approval_message_;
  return s;
}

std::vector<KeyHelp> CandidateReview::keys() {
  return {{"n / p", "next / previous candidate"},
          {"b", "breakdown of the shown one (experts, links, contacts)"},
          {"m", "play / stop its reach-to-grasp motion"},
          {"a, then y", "approve the one shown (any other key cancels)"},
          {"x", "execute the approved one (--sim SCENE or --bridge)"}};
}

KeyAction CandidateReview::handle(const KeyEvent& key) {
  if (key.ctrl || key.alt) return KeyAction::kIgnored;
  if (pending_) {
    if (key.key == "y" || key.key == "Return")
      return confirm_approval() && !executor_ ? KeyAction::kQuit : KeyAction::kHandled;
    cancel_approval();
    approval_message_ = "approval cancelled";
    return KeyAction::kHandled;
  }
  if (key.key == "n" || key.key == "Right" || key.key == "space") {
    next();
    return KeyAction::kHandled;
  }
  if (key.key == "p" || key.key == "Left" || key.key == "BackSpace") {
    previous();
    return KeyAction::kHandled;
  }
  if (key.key == "b") {
    breakdown_ = !breakdown_;
    return KeyAction::kHandled;
  }
  if (key.key == "m") {
    set_motion(!motion_);
    return KeyAction::kHandled;
  }
  if (key.key == "a") {
    ask_approval();
    return KeyAction::kHandled;
  }
  if (key.key == "x") {
    execute();
    return KeyAction::kHandled;
  }
  return KeyAction::kIgnored;
}

}  // namespace gengrasp::render
