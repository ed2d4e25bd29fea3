// `gengrasp teach`: a demonstration taught in simulation from a teaching spec.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/common_flags.h"
#include "core/common/error.h"
#include "hardware/sim/physics_close.h"
#include "hardware/teach/teach.h"

namespace gengrasp::app {

namespace {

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

}  // namespace

void register_teach_command(CLI::App& app) {
  struct Args {
    std::string spec, out;
    bool no_trial = false, json = false, quiet = false, try_only = false, trace = false, keep = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("teach", "Teach a demonstration in simulation: close to contact in physics, capture the views");
  cmd->add_option("SPEC", a->spec, "Teaching spec (JSON, see assets/demos/)")->required();
  auto* out = cmd->add_option("-o,--output", a->out, "Demonstration folder to write");
  cmd->add_flag("--try", a->try_only, "Only close the hand and try the grasp in simulation; write nothing");
  cmd->add_flag("--no-trial", a->no_trial, "Do not try the taught grasp in simulation");
  add_json_flag(cmd, a->json, "What was taught and how its trial went");
  add_quiet_flag(cmd, a->quiet);
  add_package_path_flag(cmd);
  cmd->add_flag("--trace", a->trace, "With --json: include the trial's motion trace and the taught joint values");
  cmd->add_flag("--keep", a->keep, "Exit 0 even when the taught grasp does not lift in its trial (with -o it is written either way)");
  cmd->callback([a, out] {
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
