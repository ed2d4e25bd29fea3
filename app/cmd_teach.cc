// `gengrasp teach`: a demonstration taught in simulation from a teaching spec.
#include <cctype>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

#include "app/commands.h"
#include "app/common_flags.h"
#include "app/teach_window.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_input.h"
#include "hardware/sim/trial/physics_close.h"
#include "hardware/teach/teach.h"
#include "hardware/teach/teach_session.h"
#include "render/osmesa/osmesa_renderer.h"
#include "render/viewer/viewer.h"

namespace gengrasp::app {

namespace {
namespace fs = std::filesystem;

// What closing in physics found: which links touch with what force, how far the object moved.
void print_physics_close(const sim::PhysicsCloseResult& c) {
  std::printf("closed in physics in %.2f s: touching", c.closing_time_s);
  if (c.touching.empty()) std::printf(" nothing");
  for (size_t i = 0; i < c.touching.size(); ++i)
    std::printf("%s %s %.2f N", i ? "," : "", c.touching[i].link.c_str(), c.touching[i].normal_force_n);
  int on_contact = 0, at_target = 0, timed_out = 0;
  for (const sim::DofClosing& d : c.dofs) {
    on_contact += d.stop == sim::DofStop::kContact;
    at_target += d.stop == sim::DofStop::kTarget;
    timed_out += d.stop == sim::DofStop::kTimeLimit;
  }
  std::printf(" (peak %.2f N)\n  object moved %.2f mm, %.2f deg while closing (%.2f mm, %.2f deg as the hand moved in)",
              c.peak_force_n, c.object_displacement_m * 1000, c.object_rotation_deg,
              c.approach_displacement_m * 1000, c.approach_rotation_deg);
  std::printf("; dofs stopped on contact %d, at their target %d", on_contact, at_target);
  if (timed_out) std::printf(", still closing at the time limit %d", timed_out);
  if (c.hand_table_contact) std::printf("; the hand touched the table");
  std::printf("\n");
  std::fflush(stdout);
}

struct InteractiveArgs {
  std::string hand, name, spec_out, keys, snapshot;
  bool headless = false;
  double exit_after = -1.0;
};

// Saving from the window: the spec (paths relative to its folder), then `teach` on it, so the
// demonstration is the one `gengrasp teach SPEC -o DIR` makes.
TeachSaver make_saver(const std::string& out_dir, const std::string& spec_out, const std::string& name,
                      bool* lifted) {
  return [out_dir, spec_out, name, lifted](const hardware::TeachSession& s) {
    const fs::path spec_dir = fs::absolute(spec_out).parent_path();
    fs::create_directories(spec_dir);
    write_file_atomic(spec_out, s.spec_json(name, spec_dir.string()).dump(2) + "\n");
    const hardware::TeachResult r = hardware::teach(spec_out, out_dir);
    *lifted = r.lift_success;
    return "saved " + spec_out + " and " + r.demo.folder + "/demonstration.json (" + std::to_string(r.demo.views.size()) +
           " views; its trial " + (r.lift_success ? "lifted" : "did not lift") + ")";
  };
}

void run_interactive(const std::string& scene, const std::string& out_arg, const InteractiveArgs& ia, bool json_out,
                     bool quiet, bool keep) {
  // DIR/ names DIR (its name is the demonstration's, DIR.json the spec's default).
  fs::path out_path = fs::path(out_arg).lexically_normal();
  if (out_path.filename().empty()) out_path = out_path.parent_path();
  const std::string out = out_arg.empty() ? std::string() : out_path.string();
  if (ia.headless && ia.keys.empty()) throw InputError("teach", "--headless needs --keys (what to press)");
  std::string why;
  const bool window = !ia.headless;
  if (window && !render::display_available(&why))
    throw InputError("teach", "--interactive needs a window (" + why + "); --headless --keys K,... presses keys without one");
  const std::string hand = ia.hand.empty() ? assets_dir() + "/hands/five_finger/five_finger.urdf" : ia.hand;
  // A teaching spec (it names a "scene") is edited; otherwise SPEC is the scene.
  const bool is_spec = read_json_file(scene).contains("wrist_in_object");
  if (is_spec && !ia.hand.empty()) throw InputError("teach", "--hand: the spec " + scene + " names its hand");
  const hardware::TeachSpec from = is_spec ? hardware::read_teach_spec(scene) : hardware::TeachSpec{};
  hardware::TeachSession session = is_spec ? hardware::TeachSession(from) : hardware::TeachSession(scene, hand);
  bool lifted = false;
  const std::string name = !ia.name.empty() ? ia.name
                           : is_spec        ? from.name
                           : out.empty()    ? "taught"
                                            : fs::path(out).filename().string();
  const std::string spec_out = !ia.spec_out.empty() ? ia.spec_out : out.empty() ? "" : (fs::path(out).string() + ".json");
  TeachWindow tw(session, out.empty() ? TeachSaver{} : make_saver(out, spec_out, name, &lifted));
  std::vector<render::KeyEvent> keys;
  std::stringstream ks(ia.keys);
  for (std::string k; std::getline(ks, k, ',');)
    if (!k.empty()) keys.push_back({k, false, false, k.size() == 1 && std::isupper(static_cast<unsigned char>(k[0]))});
  const render::Picture first = tw.picture();
  const render::Camera camera = render::frame_picture(first, 960, 720);
  if (window) {
    render::ViewerOptions vo;
    vo.title = "gengrasp teach: " + fs::path(scene).filename().string() + " (h: keys)";
    render::Viewer viewer(vo);
    auto show = [&tw](render::Viewer& v) {
      render::Picture pic = tw.picture();
      pic.scene.hidden_layers = v.scene().hidden_layers;
      v.set_scene(pic.scene);
      v.set_legend(pic.legend);
      v.set_status(tw.status());
      const auto slider = tw.slider();  // the trial's time, dragged with the mouse
      v.set_slider(0.0, slider ? slider->first : 0.0, slider ? slider->second : 0.0);
    };
    viewer.set_scene(first.scene);
    viewer.set_camera(camera);
    viewer.set_legend(first.legend);
    viewer.set_status(tw.status());
    viewer.set_extra_help(TeachWindow::keys());
    viewer.set_key_handler([&tw, show](const render::KeyEvent& e, render::Viewer& v) {
      const render::KeyAction a = tw.handle(e);
      if (a != render::KeyAction::kIgnored) show(v);
      if (a != render::KeyAction::kIgnored && !tw.message().empty()) std::cerr << "teach: " << tw.message() << "\n";
      return a;
    });
    viewer.set_slider_handler([&tw, show](double t, render::Viewer& v) {
      tw.seek_to(t);
      show(v);
    });
    viewer.set_pick_handler([&tw, show](const render::PickEvent& p, render::Viewer& v) {
      if (tw.pick(p)) show(v);
    });
    viewer.set_tick_handler([&tw, show](double dt, render::Viewer& v) {
      if (!tw.tick(dt)) return false;
      show(v);
      return true;
    });
    viewer.grab();
    for (const render::KeyEvent& k : keys) viewer.press_key(k);
    viewer.run(ia.exit_after);
  } else {
    for (const render::KeyEvent& k : keys) {
      tw.handle(k);
      if (!tw.last_key_known()) throw InputError("teach", "--keys: '" + k.key + "' is not a teaching key");
    }
  }
  if (!ia.snapshot.empty()) {
    if (!render::osmesa_available(&why)) throw InputError("teach", "--snapshot: no off-screen renderer (" + why + ")");
    const render::Picture pic = tw.picture();
    const render::Camera cam = tw.mode() == TeachWindow::Mode::kEdit ? camera : render::frame_picture(pic, 960, 720);
    render::render_png(render::scene_with_legend(pic, cam), cam, ia.snapshot);
  }
  const Pose& X_OH = session.X_OH();
  if (json_out) {
    nlohmann::json j = {{"saved", tw.saved()},
                        {"spec", tw.saved() ? nlohmann::json(spec_out) : nlohmann::json(nullptr)},
                        {"demonstration", tw.saved() ? nlohmann::json(out + "/demonstration.json") : nlohmann::json(nullptr)},
                        {"edits", session.edits()},
                        {"message", tw.message()},
                        {"wrist_in_object", session.spec_json(name, ".")["wrist_in_object"]},
                        {"preshape", session.spec_json(name, ".")["preshape"]},
                        {"closed", session.spec_json(name, ".")["closed"]},
                        {"physics_close", session.last_close() ? sim::physics_close_json(*session.last_close())
                                                               : nlohmann::json(nullptr)},
                        {"trial", tw.last_trial() ? sim::outcome_json(*tw.last_trial()) : nlohmann::json(nullptr)}};
    if (!ia.snapshot.empty()) j["snapshot"] = ia.snapshot;
    std::cout << j.dump(2) << "\n";
  } else if (!quiet) {
    if (!tw.message().empty()) std::cout << tw.message() << "\n";
    if (!tw.saved()) std::cout << "nothing saved (discarded)\n";
    const Eigen::Vector3d p = X_OH.translation();
    std::printf("wrist in the object's frame: (%.5f, %.5f, %.5f) m after %d edits\n", p.x(), p.y(), p.z(), session.edits());
  }
  if (tw.saved() && !lifted && !keep) {
    std::cerr << "gengrasp teach: " << spec_out << ": the taught grasp did not lift its object in the trial (written anyway; --keep accepts it with exit 0)\n";
    set_exit_code(1);
    return;
  }
  set_exit_code(0);
}

}  // namespace

void register_teach_command(CLI::App& app) {
  struct Args {
    std::string spec, out;
    bool no_trial = false, json = false, quiet = false, try_only = false, trace = false, keep = false;
  };
  auto a = std::make_shared<Args>();
  auto ia = std::make_shared<InteractiveArgs>();
  auto interactive = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("teach", "Teach a demonstration in simulation: close to contact in physics, capture the views");
  cmd->add_option("SPEC", a->spec, "Teaching spec (JSON, see assets/demos/); with --interactive a scene, or a spec to edit")->required();
  cmd->add_flag("--interactive", *interactive,
                "Teach on screen: SPEC is a scene; place the hand with keys, close in physics, try the lift, save (-o)");
  cmd->add_option("--hand", ia->hand, "With --interactive on a scene: the hand's URDF (default: the bundled five-finger hand)");
  cmd->add_option("--name", ia->name, "With --interactive: the demonstration's name (default: the output folder's name)");
  cmd->add_option("--spec-out", ia->spec_out, "With --interactive: where the spec is saved (default: DEMO_DIR.json)");
  cmd->add_option("--keys", ia->keys, "With --interactive: keys pressed first, comma-separated (e.g. x,x,Up,c,Return)");
  cmd->add_flag("--headless", ia->headless, "With --interactive: no window; only the --keys are pressed");
  cmd->add_option("--snapshot", ia->snapshot, "With --interactive: the picture shown at the end as a PNG (off-screen)");
  cmd->add_option("--exit-after", ia->exit_after, "With --interactive: close the window after this many seconds");
  auto* out = cmd->add_option("-o,--output", a->out, "Demonstration folder to write");
  cmd->add_flag("--try", a->try_only, "Only close the hand and try the grasp in simulation; write nothing");
  cmd->add_flag("--no-trial", a->no_trial, "Do not try the taught grasp in simulation");
  add_json_flag(cmd, a->json, "What was taught and how its trial went");
  add_quiet_flag(cmd, a->quiet);
  add_package_path_flag(cmd);
  cmd->add_flag("--trace", a->trace, "With --json: include the trial's motion trace and the taught joint values");
  cmd->add_flag("--keep", a->keep, "Exit 0 even when the taught grasp does not lift in its trial (with -o it is written either way)");
  cmd->callback([a, out, ia, interactive] {
    if (*interactive) {
      if (a->try_only || a->no_trial) throw InputError("teach", "--try and --no-trial are not for --interactive");
      run_interactive(a->spec, a->out, *ia, a->json, a->quiet, a->keep);
      return;
    }
    if (!ia->hand.empty() || !ia->keys.empty() || ia->headless || !ia->snapshot.empty() || !ia->spec_out.empty() ||
        !ia->name.empty() || ia->exit_after >= 0)
      throw InputError("teach", "--hand, --name, --keys, --headless, --snapshot, --spec-out and --exit-after are for --interactive");
    if (!a->try_only && out->count() == 0) throw InputError("teach", "--output is required (or --try)");
    if (a->try_only && a->no_trial) throw InputError("teach", "--try and --no-trial exclude each other");
    hardware::TeachOptions o;
    o.run_trial = !a->no_trial;
    o.record = !a->try_only;
    const hardware::TeachResult r = hardware::teach(a->spec, a->out, o);
    if (a->json) {
      nlohmann::json j = {{"demonstration", r.demo.folder + "/demonstration.json"},
                          {"views", r.demo.views.size()},
                          {"touching_links", r.touching_links},
                          {"touching", r.touching_link_names},
                          {"close", r.close_method},
                          {"physics_close", r.closed_in_physics ? sim::physics_close_json(r.physics_close)
                                                                : nlohmann::json(nullptr)},
                          {"trial", r.trial_run ? sim::outcome_json(r.trial, a->trace) : nlohmann::json(nullptr)}};
      if (a->trace && r.demo.trajectory.size() >= 2) j["grasp_joints"] = r.demo.trajectory.back().joints;
      if (a->try_only) j.erase("demonstration");
      std::cout << j.dump(2) << "\n";
    } else if (!a->quiet) {
      std::cout << "taught '" << r.demo.name << "': " << r.demo.views.size() << " views, " << r.touching_links
                << " links touching at the grasp";
      if (r.trial_run) std::cout << "; trial: " << (r.lift_success ? "lifted" : "not lifted") << " (object rose "
                                 << r.object_rise_m * 100 << " cm)";
      if (r.trial_run)
        std::cout << "; robust " << (r.trial.robust_success ? "yes" : "no") << ", touching after the hold: "
                  << r.trial.links_in_contact.size() << " links";
      std::cout << "\n";
      if (r.closed_in_physics) print_physics_close(r.physics_close);
      else std::cout << "closed kinematically (\"close\": \"kinematic\")\n";
      if (a->try_only) std::cout << "(--try: nothing written)\n";
      else std::cout << "wrote " << r.demo.folder << "/demonstration.json\n";
    }
    // A demonstration whose own grasp does not lift teaches grasps that do not hold.
    if (r.trial_run && !r.lift_success && !a->keep) {
      std::cerr << "gengrasp teach: " << a->spec << ": the taught grasp did not lift its object in the trial"
                << (a->try_only ? "" : " (written anyway; --keep accepts it with exit 0)") << "\n";
      set_exit_code(1);
      return;
    }
    set_exit_code(0);
  });
}

}  // namespace gengrasp::app
