// `gengrasp view KIND ...`: the scenes of `gengrasp render KIND` (same kinds,
// same arguments, same scene and camera; app/scene_kinds.h) in an interactive
// VTK window (render/viewer/viewer.h): mouse camera, 1-9 layers, shift+click
// picking, h help, q quit.
//
// `view candidates GRASPS.json` is the operator's review: n / p step through
// the candidates, b shows why the shown one ranks where it does, m plays its
// motion, a then y approves it and closes the window. With --view VIEW.pcd and
// -o APPROVAL.json the approval record is written through the approval gate
// when y is pressed (hardware/gate/approval.h, as `gengrasp approve` does; an
// existing record only with --force); a refusal is shown and the window stays
// open. Without them the chosen rank and the `gengrasp approve` command are
// printed.
//
// For tests and screenshots: --exit-after SECONDS closes the window by itself,
// --screenshot PATH writes what the window shows when it closes, --keys K,K,...
// presses keys once the scene is shown.
#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "app/audit_path.h"
#include "app/commands.h"
#include "app/common_flags.h"
#include "app/execute_approved.h"
#include "app/review_window.h"
#include "app/scene_kinds.h"
#include "core/common/stopwatch.h"
#include "core/common/json_input.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "hardware/gate/approval.h"
#include "hardware/gate/audit_log.h"
#include "render/image/png_io.h"
#include "render/builders/trial_builder.h"
#include "render/viewer/candidate_review.h"
#include "render/viewer/trial_player.h"
#include "render/viewer/viewer.h"

namespace gengrasp::app {
namespace {

namespace fs = std::filesystem;

struct ViewOptions {
  double exit_after = -1.0;  // s; < 0: until the operator quits
  std::string screenshot;    // PNG of the window, written when it closes
  std::string keys;          // pressed once the scene is shown, comma-separated key symbols
  std::string drag;          // X0,Y0,X1,Y1: a left-button drag made after the keys (pixels, origin top-left)
  bool help = false;         // the help shown from the start
  // candidates: where the approval goes
  std::string view;
  std::string approval;
  std::string operator_name;
  std::string audit_log;
  bool force = false;  // replace an approval record already at -o
  ExecuteTarget execute;  // x: where the approved grasp runs (--sim SCENE or --bridge)
  CommonFlags flags;  // --json (what the session did), --quiet
};

std::vector<std::string> split_keys(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string k;
  while (std::getline(ss, k, ','))
    if (!k.empty()) out.push_back(k);
  return out;
}

// The GRASPS.json's "cloud.path" (relative to the file), the view it was planned on.
std::string planned_view(const std::string& grasps) {
  try {
    const nlohmann::json j = read_json_file(grasps);
    fs::path p(j.at("cloud").at("path").get<std::string>());
    if (p.is_relative()) p = fs::path(grasps).parent_path() / p;
    return p.lexically_normal().string();
  } catch (const std::exception&) {
    return "VIEW.pcd";
  }
}

// After the review: what was approved (the record already written), or the rank chosen and the
// command that approves it. What it did goes into `j` (--json); the text is printed unless --json.
void report_approval(const SceneArgs& args, const ViewOptions& o, const render::CandidateReview& review,
                     const nlohmann::json& record, nlohmann::json& j) {
  std::ostream& out = info_stream(!o.flags.json);
  const std::optional<int> rank = review.approved_rank();
  j["approved_rank"] = rank ? nlohmann::json(*rank) : nlohmann::json(nullptr);
  j["approval"] = nullptr;
  if (!review.approval_message().empty()) j["message"] = review.approval_message();
  if (!rank) {
    out << "no candidate approved" << (review.approval_message().empty() ? "" : " (" + review.approval_message() + ")")
        << "\n";
    return;
  }
  if (record.is_null()) {
    out << "rank " << *rank << " of " << args.grasps << " chosen (not yet approved)\n"
        << "to write the approval record:\n  gengrasp approve " << args.grasps << " --rank " << *rank << " --view "
        << (o.view.empty() ? planned_view(args.grasps) : o.view) << " -o "
        << (o.approval.empty() ? "APPROVAL.json" : o.approval) << "\n";
    return;
  }
  j["approval"] = o.approval;
  j["record_hash"] = record.value("record_hash", std::string());
  j["audit_log"] = record.value("audit_log_path", std::string());
  // Said only once the gate's checks passed and the record is written.
  out << "approved rank " << *rank << " of " << args.grasps << "\n";
  out << "  -> " << o.approval << " (record hash " << record.value("record_hash", std::string("?")) << ", audit log "
      << record.value("audit_log_path", std::string("?")) << ")\n";
}

void run_view(const std::string& kind, const SceneArgs& args, const ViewOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string why;
  if (!render::display_available(&why)) throw std::runtime_error("gengrasp view needs a window: " + why);
  std::optional<render::CandidateReview> review;
  std::optional<render::TrialPlayer> player;
  BuiltScene built;
  if (kind == "candidates") {
    render::ReviewStyle style;
    style.max_others = args.count;  // --count: the translucent candidates besides the one shown
    review.emplace(render::load_candidate_inputs(args.grasps), style);
    built = from_picture(review->picture(), args);
  } else if (kind == "trial" && args.moments.empty()) {
    // A trial recorded with frames plays; one with its moments only is drawn as `render trial` draws it.
    render::TrialInputs in = render::load_trial_inputs(args.trial, args.hand);
    if (!in.record.frames.empty()) {
      player.emplace(std::move(in));
      built = from_picture(player->picture(), args);
    } else {
      built = build_scene(kind, args);
    }
  } else {
    built = build_scene(kind, args);
  }
  render::ViewerOptions vo;
  vo.title = "gengrasp view " + kind;
  // With --json the viewer's own lines (picks, the c key's --camera) go to stderr: stdout holds the JSON.
  struct CoutToCerr {
    std::streambuf* saved = nullptr;
    explicit CoutToCerr(bool on) { if (on) saved = std::cout.rdbuf(std::cerr.rdbuf()); }
    ~CoutToCerr() { if (saved) std::cout.rdbuf(saved); }
  } redirect(o.flags.json);
  render::Viewer viewer(vo);
  viewer.set_scene(built.scene);
  viewer.set_camera(built.camera);
  viewer.set_legend(built.legend);
  nlohmann::json record;  // the approval record, once written
  nlohmann::json j_exec = nlohmann::json::array();  // what x ran, in order
  if (review) {
    if (!o.view.empty() && !o.approval.empty()) {
      hardware::ApprovalRequest req;
      req.grasps_path = args.grasps;
      req.view_path = o.view;
      req.out_path = o.approval;
      req.operator_name = o.operator_name;
      req.overwrite = o.force;
      review->set_approver(gate_approver(req, o.audit_log, &record));
    }
    if (!o.execute.sim_scene.empty() || !o.execute.bridge.empty())
      review->set_executor([&o, &j_exec](int rank) -> render::ApprovalOutcome {
        // Through the gate, as `gengrasp execute` runs it: the record just written, the view.
        try {
          ExecuteTarget t = o.execute;
          if (t.audit_log.empty()) t.audit_log = o.audit_log;
          const ExecuteResult r = execute_approved(o.approval, o.view, t);
          std::string text = describe_execution(r);
          info_stream(!o.flags.json) << "executed rank " << rank << ": " << text;
          j_exec.push_back(r.result);
          while (!text.empty() && text.back() == '\n') text.pop_back();
          for (char& c : text)
            if (c == '\n') c = ';';
          return {r.done, text};
        } catch (const InputError& e) {
          std::cerr << e.what() << "\n";
          j_exec.push_back({{"refused", e.what()}});
          return {false, e.what()};
        }
      });
    attach_review(viewer, *review);
  } else if (player) {
    viewer.set_status(player->status());
    viewer.set_extra_help(render::TrialPlayer::keys());
    auto show_frame = [&player](render::Viewer& v) {
      render::Picture pic = player->picture();
      pic.scene.hidden_layers = v.scene().hidden_layers;
      v.set_scene(pic.scene);
      v.set_legend(pic.legend);
      v.set_status(player->status());
      v.set_slider(0.0, player->duration(), player->time());
    };
    show_frame(viewer);
    // Dragging the time slider pauses and seeks, as in MuJoCo's simulate.
    viewer.set_slider_handler([&player, show_frame](double t, render::Viewer& v) {
      player->pause();
      player->seek(t);
      show_frame(v);
    });
    viewer.set_key_handler([&player, show_frame](const render::KeyEvent& e, render::Viewer& v) {
      const render::KeyAction a = player->handle(e);
      if (a != render::KeyAction::kIgnored) show_frame(v);
      return a;
    });
    viewer.set_tick_handler([&player, show_frame](double dt, render::Viewer& v) {
      const bool was_playing = player->playing();
      if (!player->tick(dt) && was_playing == player->playing()) return false;
      show_frame(v);
      return true;
    });
  } else {
    viewer.set_status("h: help, q: quit, shift+click: pick");
  }
  viewer.set_help_visible(o.help);
  viewer.grab();  // the first frame
  const double open_s = seconds_since(t0);
  info_stream(o.flags.talk()) << "view " << kind << ": " << built.camera.width << "x" << built.camera.height << " window, first frame after "
            << render::fixed(open_s, 2) << " s (h: help, q: quit)" << std::endl;
  for (const std::string& k : split_keys(o.keys)) viewer.press_key({k});
  if (!o.drag.empty()) {
    const std::vector<std::string> v = split_keys(o.drag);
    std::array<int, 4> d{};
    if (v.size() != 4) throw InputError("--drag", "expected X0,Y0,X1,Y1 (pixels), got '" + o.drag + "'");
    for (std::size_t i = 0; i < 4; ++i) {
      char* end = nullptr;
      const long x = std::strtol(v[i].c_str(), &end, 10);
      if (end == v[i].c_str() || *end != '\0' || x < 0 || x > 100000)
        throw InputError("--drag", "'" + v[i] + "' is not a pixel coordinate");
      d[i] = static_cast<int>(x);
    }
    viewer.drag(d[0], d[1], d[2], d[3]);
  }
  viewer.run(o.exit_after);
  nlohmann::json j = {{"kind", kind}, {"width", built.camera.width}, {"height", built.camera.height},
                      {"first_frame_s", open_s}, {"screenshot", nullptr}};
  if (!o.screenshot.empty()) {
    render::write_png(viewer.grab(), o.screenshot);
    j["screenshot"] = o.screenshot;
    info_stream(o.flags.talk()) << "wrote " << o.screenshot << "\n";
  }
  if (review) {
    report_approval(args, o, *review, record, j);
    j["executions"] = j_exec;
  }
  if (player) {
    j["frame"] = player->frame();
    j["frames"] = player->frame_count();
    j["time_s"] = player->time();
  }
  if (o.flags.json) {
    std::cout.rdbuf(redirect.saved);  // the JSON, and only it, on stdout
    redirect.saved = nullptr;
    std::cout << j.dump(2) << "\n";
  }
  // A refused approval (and none approved after it) exits 2, as `gengrasp approve` does.
  // An execution (x) that did not lift, or was refused, exits 1, as `gengrasp execute` does.
  bool executed_ok = true;
  if (!j_exec.empty()) {
    const nlohmann::json& last = j_exec.back();
    executed_ok = last.value("lift_success", false) || last.value("state", std::string()) == "succeeded";
  }
  set_exit_code(review && !review->approved_rank() && review->refused() ? 2 : executed_ok ? 0 : 1);
}

}  // namespace

void register_view_command(CLI::App& app) {
  auto* view_cmd = app.add_subcommand(
      "view", "Open a scene in an interactive window (VTK): the kinds of `render`, keys 1-9, h, q; "
              "`view candidates` to review and approve grasps (n, p, b, m, a then y)");
  view_cmd->require_subcommand(1);
  auto o = std::make_shared<ViewOptions>();
  add_scene_kinds(
      view_cmd,
      [o](CLI::App* cmd) {
        cmd->add_option("--exit-after", o->exit_after, "Close the window after this many seconds (0: at once)");
        cmd->add_option("--screenshot", o->screenshot, "Write what the window shows as PNG when it closes");
        cmd->add_option("--keys", o->keys, "Press these keys (X key names, comma-separated) once the scene is shown");
        cmd->add_option("--drag", o->drag, "A left-button drag X0,Y0,X1,Y1 (pixels from the top-left) made after the keys (scripts, tests)");
        cmd->add_flag("--show-help", o->help, "Show the keys in the window from the start");
        add_common_flags(cmd, o->flags, "What the session did (window, screenshot, the approval)", false);
        if (cmd->get_name() != "candidates") return;
        cmd->add_option("--view", o->view, "With -o: the view the approved grasp is for (see `gengrasp approve`)");
        cmd->add_option("-o,--out", o->approval, "With --view: approval record to write when a candidate is approved");
        cmd->add_option("--operator", o->operator_name, "Who approves (default: $USER)");
        cmd->add_option("--audit-log", o->audit_log, "Audit log (default: audit.jsonl beside the approval)");
        cmd->add_flag("--force", o->force, "Replace an approval record already at -o");
        auto* sim = cmd->add_option("--sim", o->execute.sim_scene,
                                    "With --view and -o: x executes the approved grasp in this MuJoCo scene");
        auto* bridge = cmd->add_option("--bridge", o->execute.bridge,
                                       "With --view and -o: x executes it on the controller at HOST:PORT");
        sim->excludes(bridge);
        cmd->add_option("--token", o->execute.token, "Bridge token (default: $GENGRASP_BRIDGE_TOKEN)");
        cmd->add_flag("--allow-remote", o->execute.allow_remote, "Let --bridge connect to an address that is not loopback");
        cmd->add_flag("--no-pushes", o->execute.no_pushes, "--sim: skip the six pushes (lift success only)");
      },
      [o](const std::string& kind, const SceneArgs& args) { run_view(kind, args, *o); });
}

}  // namespace gengrasp::app
