#include "core/hand/hand_structure.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/hand/kinematics.h"

namespace gengrasp {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The subtree of `root`, parents first (links are stored depth first, children after parents).
std::vector<int> subtree(const HandModel& hand, int root) {
  std::vector<int> out = {root};
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int c : hand.link(out[i]).children) out.push_back(c);
  return out;
}

int depth_of(const HandModel& hand, int link) {
  int d = 0;
  for (int l = link; hand.link(l).parent >= 0; l = hand.link(l).parent) ++d;
  return d;
}

}  // namespace

HandStructure hand_structure(const HandModel& hand) {
  HandStructure s;
  const int n = hand.num_dof();
  Eigen::VectorXd open = Eigen::VectorXd::Zero(n), closed(n);
  for (int i = 0; i < n; ++i) {
    const double lo = hand.lower_limits()[i], hi = hand.upper_limits()[i];
    open[i] = std::clamp(0.0, std::isfinite(lo) ? lo : -1e9, std::isfinite(hi) ? hi : 1e9);
    // A sixth of the way to the upper limit: how the tips start to close (fully closed, a
    // finger curls back past the palm and its tip ends near the wrist).
    closed[i] = open[i] + (std::isfinite(hi) ? hi - open[i] : 1.0) / 6.0;
  }
  HandWorkspace ws_open = make_workspace(hand), ws_closed = make_workspace(hand);
  forward_kinematics(hand, Pose::Identity(), open, ws_open);
  forward_kinematics(hand, Pose::Identity(), closed, ws_closed);
  for (int root : hand.link(hand.wrist_link()).children) {
    FingerChain c;
    c.name = hand.link(root).name;
    c.links = subtree(hand, root);
    for (int l : c.links) {
      const int j = hand.link(l).parent_joint;
      if (j >= 0 && hand.joint(j).dof >= 0) c.dofs.push_back(hand.joint(j).dof);
    }
    if (c.dofs.empty()) continue;
    c.tip = c.links.front();
    for (int l : c.links)
      if (depth_of(hand, l) > depth_of(hand, c.tip)) c.tip = l;
    const auto t = static_cast<std::size_t>(c.tip);
    c.closing_H = ws_closed.X_WL[t].translation() - ws_open.X_WL[t].translation();
    s.chains.push_back(std::move(c));
  }
  for (std::size_t i = 0; i < s.chains.size() && s.thumb < 0; ++i)
    if (lower(s.chains[i].name).find("thumb") != std::string::npos) s.thumb = static_cast<int>(i), s.thumb_named = true;
  if (s.thumb < 0 && s.chains.size() >= 2) {
    // The chain whose tip moves most against the mean of the others'.
    double most = INFINITY;
    for (std::size_t i = 0; i < s.chains.size(); ++i) {
      Eigen::Vector3d others = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < s.chains.size(); ++k)
        if (k != i) others += s.chains[k].closing_H;
      const double along = s.chains[i].closing_H.normalized().dot(others.normalized());
      if (along < most) most = along, s.thumb = static_cast<int>(i);
    }
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), all = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < s.chains.size(); ++i) {
    all += s.chains[i].closing_H;
    if (static_cast<int>(i) != s.thumb) sum += s.chains[i].closing_H;
  }
  if (sum.norm() < 1e-9) sum = all;
  if (sum.norm() > 1e-9) s.palm_normal_H = sum.normalized();
  return s;
}

Eigen::Vector3d palm_centre_H(const HandModel& hand) {
  const HandLink& wrist = hand.link(hand.wrist_link());
  if (!wrist.collision.empty()) return wrist.collision.front().X_LS.translation();
  if (!wrist.visual.empty()) return wrist.visual.front().X_LS.translation();
  return Eigen::Vector3d::Zero();
}

}  // namespace gengrasp
