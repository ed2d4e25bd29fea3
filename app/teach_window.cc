#include "app/teach_window.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <variant>

#include "core/common/error.h"
#include "core/hand/kinematics.h"
#include "render/builders/cloud_builder.h"
#include "render/builders/hand_builder.h"
#include "render/builders/trial_builder.h"

namespace gengrasp::app {
namespace fs = std::filesystem;

namespace {

const render::Color kTouching{0.95f, 0.45f, 0.1f};  // links touching the object after closing
const render::Color kSelected{0.25f, 0.7f, 0.3f};   // the finger the Up / Down keys move

void paint(render::Node& node, const render::Color& c) {
  for (render::Geometry& g : node.geometry)
    if (auto* m = std::get_if<render::DisplayMesh>(&g)) {
      m->color = c;
      m->vertex_colors.clear();
    }
  for (render::Node& child : node.children) paint(child, c);
}

std::string vec3(const Eigen::Vector3d& v, int digits) {
  return "(" + render::fixed(v.x(), digits) + ", " + render::fixed(v.y(), digits) + ", " + render::fixed(v.z(), digits) + ")";
}

// The finger (chain) holding the selection's first dof.
const FingerChain* chain_of(const hardware::TeachSession& s) {
  const hardware::TeachSelection& sel = s.selections()[static_cast<size_t>(s.selected())];
  for (const FingerChain& c : s.structure().chains)
    for (int d : c.dofs)
      if (!sel.dofs.empty() && d == sel.dofs.front()) return &c;
  return nullptr;
}

std::vector<std::string> selection_values(const hardware::TeachSession& s) {
  const hardware::TeachSelection& sel = s.selections()[static_cast<size_t>(s.selected())];
  const Eigen::VectorXd& q = s.editing() == hardware::TeachPosture::kPreshape ? s.preshape() : s.closed();
  std::vector<std::string> out;
  for (int d : sel.dofs) out.push_back(s.hand().dof_names()[static_cast<size_t>(d)] + " " + render::fixed(q[d], 2));
  return out;
}

// Items joined by ", " on lines of at most `width` characters, the first after `head`, the others
// indented: legend lines that fit the window.
std::vector<std::string> wrap_list(const std::string& head, const std::vector<std::string>& items, size_t width = 72) {
  std::vector<std::string> lines{head};
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string piece = items[i] + (i + 1 < items.size() ? "," : "");
    if (lines.back().size() + 1 + piece.size() > width && lines.back().find_first_not_of(' ') != std::string::npos &&
        lines.back() != head)
      lines.push_back("  ");
    lines.back() += (lines.back().empty() || lines.back() == "  " ? "" : " ") + piece;
  }
  return lines;
}

}  // namespace

TeachWindow::TeachWindow(hardware::TeachSession& session, TeachSaver saver)
    : session_(session), saver_(std::move(saver)) {}

std::vector<render::KeyHelp> TeachWindow::keys() {
  return {{"x y z (shift: back)", "move the wrist a step along x, y, z (palm's or world's frame)"},
          {"i j k (shift: back)", "turn the wrist a step about x, y, z"},
          {"t", "moves in the palm's frame / the world's"},
          {"+ / -", "double / halve the step"},
          {"Left / Right", "select the previous / next finger or joint"},
          {"Up / Down", "close / open the selection in the posture edited"},
          {"o", "edit the pre-shape / the closed posture"},
          {"c", "close in physics: contacts and forces"},
          {"l", "try the lift (closing first) and play the trial"},
          {"v", "the views teaching records (Left / Right: the next)"},
          {"e", "back to editing"},
          {"shift + click the object", "the palm faces the point picked"},
          {"Return or S", "save: the spec and the demonstration"},
          {"q / Esc", "quit (what is not saved is discarded)"}};
}

render::KeyAction TeachWindow::handle(const render::KeyEvent& key) {
  const render::KeyAction a = handle_mode(key);
  last_key_known_ = a != render::KeyAction::kIgnored;
  const std::string& k = key.key;
  const bool letter = k.size() == 1 && std::isalpha(static_cast<unsigned char>(k[0]));
  if (!last_key_known_ && letter && !key.ctrl && !key.alt && std::string("hqrHQR").find(k[0]) == std::string::npos)
    return render::KeyAction::kHandled;  // not the window's (VTK's e quits, p shows points)
  return a;
}

render::KeyAction TeachWindow::handle_mode(const render::KeyEvent& key) {
  if (key.ctrl || key.alt) return render::KeyAction::kIgnored;
  const std::string& k = key.key;
  try {
    if (k == "e") {
      mode_ = Mode::kEdit;
      return render::KeyAction::kHandled;
    }
    if (k == "Return" || k == "S") {
      save();
      return render::KeyAction::kHandled;
    }
    if (mode_ == Mode::kTrial) {
      if (k == "l") {
        play_trial();
        return render::KeyAction::kHandled;
      }
      return player_->handle(key);
    }
    if (mode_ == Mode::kViews) {
      const int n = static_cast<int>(views_.size());
      if (k == "v" || k == "Right") view_ = (view_ + 1) % n;
      else if (k == "Left") view_ = (view_ + n - 1) % n;
      else return render::KeyAction::kIgnored;
      return render::KeyAction::kHandled;
    }
    return handle_edit(key);
  } catch (const InputError& e) {  // a physics step refused the pose or the posture: shown, not fatal
    message_ = e.what();
    return render::KeyAction::kHandled;
  }
}

render::KeyAction TeachWindow::handle_edit(const render::KeyEvent& key) {
  const std::string& k = key.key;
  message_.clear();  // said of the pose before this key (c and l say it again)
  if (k.size() == 1 && std::isalpha(static_cast<unsigned char>(k[0]))) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(k[0])));
    const int sign = (key.shift || std::isupper(static_cast<unsigned char>(k[0]))) ? -1 : 1;
    const std::string axes = "xyz", turns = "ijk";
    if (axes.find(c) != std::string::npos) {
      session_.translate(static_cast<int>(axes.find(c)), sign);
      return render::KeyAction::kHandled;
    }
    if (turns.find(c) != std::string::npos) {
      session_.rotate(static_cast<int>(turns.find(c)), sign);
      return render::KeyAction::kHandled;
    }
  }
  if (k == "t") {
    session_.toggle_frame();
  } else if (k == "plus" || k == "equal" || k == "KP_Add" || k == "+") {
    session_.scale_steps(2.0);
  } else if (k == "minus" || k == "KP_Subtract" || k == "-") {
    session_.scale_steps(0.5);
  } else if (k == "Right") {
    session_.select(1);
  } else if (k == "Left") {
    session_.select(-1);
  } else if (k == "Up") {
    session_.adjust(1);
  } else if (k == "Down") {
    session_.adjust(-1);
  } else if (k == "o") {
    session_.toggle_posture();
  } else if (k == "c") {
    const sim::PhysicsCloseResult& r = session_.close();
    message_ = "closed in physics: " + std::to_string(r.touching.size()) + " links touching, object moved " +
               render::fixed(r.object_displacement_m * 1000, 1) + " mm" +
               (r.hand_table_contact ? "; the hand touched the table" : "");
  } else if (k == "l") {
    play_trial();
  } else if (k == "v") {
    if (views_.empty()) views_ = session_.capture_views();
    view_ = 0;
    mode_ = Mode::kViews;
  } else {
    return render::KeyAction::kIgnored;
  }
  return render::KeyAction::kHandled;
}

void TeachWindow::play_trial() {
  trial_ = session_.try_lift();
  render::TrialInputs in{sim::make_trial_record(*trial_, session_.scene(), session_.object(), session_.hand(),
                                                session_.hand_urdf()),
                         session_.hand()};
  player_.emplace(std::move(in));
  player_->play();
  mode_ = Mode::kTrial;
  const sim::TrialOutcome& o = *trial_;
  message_ = std::string("trial: ") + (o.lift_success ? "lifted" : "not lifted") + " (rose " +
             render::fixed(o.object_rise_m * 100, 1) + " cm), robust " + (o.robust_success ? "yes" : "no") +
             (o.hand_table_contact ? ", the hand touched the table" : "") + (o.tipped_over ? ", tipped over" : "");
}

void TeachWindow::save() {
  if (!saver_) throw InputError("teach", "no -o DEMO_DIR was given: nothing can be saved");
  message_ = saver_(session_);
  saved_ = true;
  edits_at_save_ = session_.edits();
}

bool TeachWindow::pick(const render::PickEvent& pick) {
  if (mode_ != Mode::kEdit || ("/" + pick.node + "/").find("/object/") == std::string::npos) return false;
  session_.face_point(pick.p_W);
  message_ = "the palm faces the point picked at " + vec3(pick.p_W, 3) + " m";
  return true;
}

std::optional<std::pair<double, double>> TeachWindow::slider() const {
  if (mode_ != Mode::kTrial || !player_) return std::nullopt;
  return std::make_pair(player_->duration(), player_->time());
}

void TeachWindow::seek_to(double t) {
  if (mode_ != Mode::kTrial || !player_) return;
  player_->pause();
  player_->seek(t);
}

bool TeachWindow::tick(double dt) {
  return mode_ == Mode::kTrial && player_ && player_->tick(dt);
}

render::Picture TeachWindow::edit_picture() const {
  const HandModel& hand = session_.hand();
  render::TrialFrameStyle style;
  style.yaw_deg = -30.0;
  render::Picture pic = render::make_trial_frame_picture({session_.snapshot_record(), hand}, 0, style);
  pic.legend.clear();
  // The selected finger in green, the links touching after closing in orange.
  if (const FingerChain* c = chain_of(session_))
    for (int l : c->links)
      if (render::Node* n = pic.scene.root.find("hand/" + hand.link(l).name)) paint(*n, kSelected);
  const auto& close = session_.last_close();
  if (close)
    for (const sim::LinkTouch& t : close->touching)
      if (render::Node* n = pic.scene.root.find("hand/" + t.link)) paint(*n, kTouching);
  HandWorkspace ws = make_workspace(hand);
  forward_kinematics(hand, session_.X_WH(), session_.shown_posture(), ws);
  pic.scene.root.add_child(render::make_hand_structure_node(hand, ws, session_.X_WH(), session_.structure(), 0.08));
  // What is taught, and how the keys move it.
  const Pose& X_OH = session_.X_OH();
  pic.legend.push_back({"Teaching " + hand.name() + " on " + session_.object().name + " (" +
                        fs::path(session_.scene_path()).filename().string() + ")"});
  pic.legend.push_back({"wrist in the object's frame " + vec3(X_OH.translation(), 3) + " m"});
  pic.legend.push_back({std::string("moves in the ") + (session_.frame() == hardware::TeachFrame::kPalm ? "palm's" : "world's") +
                        " frame, step " + render::fixed(session_.translate_step() * 1000, 1) + " mm, " +
                        render::fixed(session_.rotate_step_deg(), 1) + " deg"});
  const bool pre = session_.editing() == hardware::TeachPosture::kPreshape;
  const std::vector<std::string> sel =
      wrap_list(std::string("editing the ") + (pre ? "pre-shape" : "closed posture") + ": " +
                    session_.selections()[static_cast<size_t>(session_.selected())].name + ":",
                selection_values(session_));
  for (size_t i = 0; i < sel.size(); ++i)
    pic.legend.push_back(i == 0 ? render::key_line(sel[i], kSelected) : render::LegendLine{sel[i]});
  if (close) {
    std::vector<std::string> touching;
    for (const sim::LinkTouch& t : close->touching) touching.push_back(t.link + " " + render::fixed(t.normal_force_n, 2) + " N");
    if (touching.empty()) touching.push_back("nothing");
    const std::vector<std::string> lines = wrap_list("closed in physics, touching:", touching);
    for (size_t i = 0; i < lines.size(); ++i)
      pic.legend.push_back(i == 0 ? render::key_line(lines[i], kTouching) : render::LegendLine{lines[i]});
    pic.legend.push_back({"object moved " + render::fixed(close->object_displacement_m * 1000, 1) + " mm, " +
                          render::fixed(close->object_rotation_deg, 1) + " deg while closing" +
                          (close->hand_table_contact ? "; the hand touched the table" : "")});
  }
  if (!message_.empty() && !close) pic.legend.push_back({message_});
  pic.legend.push_back({"palm faces the blue arrow; h: keys"});
  return pic;
}

render::Picture TeachWindow::views_picture() const {
  const hardware::Capture& cap = views_[static_cast<size_t>(view_)];
  render::Picture pic;
  pic.scene.root.add_child(render::make_cloud_node(cap.cloud, {}, "view"));
  pic.fit.view_direction = (cap.cloud.X_WC.linear() * Eigen::Vector3d::UnitZ());
  pic.fit.up = Eigen::Vector3d::UnitZ();
  pic.legend.push_back({"View " + std::to_string(view_ + 1) + " of " + std::to_string(views_.size()) +
                        " teaching records (camera at " + vec3(cap.cloud.X_WC.translation(), 2) + " m)"});
  pic.legend.push_back({"Left / Right: the other views; e: back to editing"});
  return pic;
}

render::Picture TeachWindow::picture() const {
  switch (mode_) {
    case Mode::kTrial: {
      render::Picture pic = player_->picture();
      pic.legend.insert(pic.legend.begin() + 1, render::LegendLine{message_ + "; e: back to editing"});
      return pic;
    }
    case Mode::kViews:
      return views_picture();
    case Mode::kEdit:
      break;
  }
  return edit_picture();
}

std::string TeachWindow::status() const {
  if (mode_ == Mode::kTrial) return player_->status();
  if (mode_ == Mode::kViews) return "view " + std::to_string(view_ + 1) + " of " + std::to_string(views_.size());
  const Eigen::Vector3d p = session_.X_WH().translation();
  std::string s = "wrist at " + vec3(p, 3) + " m (world); " + std::to_string(session_.edits()) + " edits";
  if (saved()) s += "; saved";
  if (!message_.empty()) s += "; " + message_;
  return s;
}

}  // namespace gengrasp::app
