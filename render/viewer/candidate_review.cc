#include "render/viewer/candidate_review.h"

#include <algorithm>
#include <filesystem>

#include "core/common/error.h"
#include "core/hand/kinematics.h"
#include "render/builders/demo_builder.h"
#include "render/builders/hand_builder.h"
#include "render/scene/text_label.h"

namespace gengrasp::render {

CandidateReview::CandidateReview(CandidateInputs inputs, const ReviewStyle& style)
    : in_(std::move(inputs)), style_(style) {
  if (in_.candidates.empty()) throw InputError(in_.path, "has no candidate to review");
}

void CandidateReview::next() { index_ = (index_ + 1) % count(); }

void CandidateReview::previous() { index_ = (index_ + count() - 1) % count(); }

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
  for (int i = 0; i < count(); ++i) {
    const Candidate& c = in_.candidates[static_cast<std::size_t>(i)];
    forward_kinematics(in_.hand, c.X_WH, c.q, ws);
    const Eigen::AlignedBox3d box = hand_bounds(in_.hand, ws);
    pic.focus.extend(box);
    if (i != index_ && ghosts++ >= style_.max_others) continue;
    HandStyle hs;
    hs.color = link_color(i);
    hs.opacity = i == index_ ? 1.0f : style_.others_opacity;
    hs.layer.clear();  // the parent's: "shown" or "others"
    Node node("candidate_" + std::to_string(c.rank));
    node.add_child(make_hand_node(in_.hand, ws, c.X_WH, hs));
    if (i == index_) {
      TextLabel label;
      label.position = Eigen::Vector3d(box.center().x(), box.center().y(), box.max().z());
      label.text = "#" + std::to_string(c.rank);
      label.color = hs.color;
      label.anchor = TextAnchor::kCenter;
      label.offset_y = 8;
      node.add(label);
    }
    (i == index_ ? shown : others).add_child(std::move(node));
  }
  pic.scene.root.add_child(std::move(shown));
  pic.scene.root.add_child(std::move(others));
  if (!pic.focus.isEmpty()) {
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant(0.015);
    pic.focus = Eigen::AlignedBox3d(pic.focus.min() - pad, pic.focus.max() + pad);
  }
  const Candidate& c = current();
  pic.legend.push_back({std::to_string(count()) + " candidates in " + std::filesystem::path(in_.path).filename().string()});
  pic.legend.push_back(key_line("#" + std::to_string(c.rank) + "  log L = " + fixed(c.log_likelihood, 2) + " (shown)",
                                link_color(index_)));
  pic.legend.push_back({"others translucent; n / p: step, a: approve, h: help"});
  return pic;
}

std::string CandidateReview::status() const {
  const Candidate& c = current();
  std::string s = "candidate " + std::to_string(index_ + 1) + " of " + std::to_string(count()) + ": rank " +
                  std::to_string(c.rank) + ", log L = " + fixed(c.log_likelihood, 2);
  if (approved_rank_) s += "  [approved rank " + std::to_string(*approved_rank_) + "]";
  return s;
}

std::vector<KeyHelp> CandidateReview::keys() {
  return {{"n / p", "next / previous candidate"}, {"a", "approve the one shown, close"}};
}

KeyAction CandidateReview::handle(const KeyEvent& key) {
  if (key.ctrl || key.alt) return KeyAction::kIgnored;
  if (key.key == "n" || key.key == "Right" || key.key == "space") {
    next();
    return KeyAction::kHandled;
  }
  if (key.key == "p" || key.key == "Left" || key.key == "BackSpace") {
    previous();
    return KeyAction::kHandled;
  }
  if (key.key == "a") {
    approve();
    return KeyAction::kQuit;
  }
  return KeyAction::kIgnored;
}

}  // namespace gengrasp::render
