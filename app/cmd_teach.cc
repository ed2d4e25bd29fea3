// `gengrasp teach`: a demonstration taught in simulation from a teaching spec.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "hardware/teach/teach.h"

namespace gengrasp::app {

void register_teach_command(CLI::App& app) {
  struct Args {
    std::string spec, out;
    bool no_trial = false, json = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("teach", "Teach a demonstration in simulation: close to contact, capture the views");
  cmd->add_option("SPEC", a->spec, "Teaching spec (JSON, see assets/demos/)")->required();
  cmd->add_option("-o,--output", a->out, "Demonstration folder to write")->required();
  cmd->add_flag("--no-trial", a->no_trial, "Do not try the taught grasp in simulation");
  cmd->add_flag("--json", a->json, "Print the result as JSON");
  cmd->callback([a] {
    hardware::TeachOptions o;
    o.run_trial = !a->no_trial;
    const hardware::TeachResult r = hardware::teach(a->spec, a->out, o);
    if (a->json) {
      nlohmann::json j = {{"demonstration", r.demo.folder + "/demonstration.json"},
                          {"views", r.demo.views.size()},
                          {"touching_links", r.touching_links},
                          {"trial", r.trial_run ? nlohmann::json{{"lift_success", r.lift_success},
                                                                 {"object_rise_m", r.object_rise_m}}
                                                : nlohmann::json(nullptr)}};
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << "taught '" << r.demo.name << "': " << r.demo.views.size() << " views, " << r.touching_links
                << " links touching at the grasp";
      if (r.trial_run) std::cout << "; trial: " << (r.lift_success ? "lifted" : "not lifted") << " (object rose "
                                 << r.object_rise_m * 100 << " cm)";
      std::cout << "\nwrote " << r.demo.folder << "/demonstration.json\n";
    }
    set_exit_code(0);
  });
}

}  // namespace gengrasp::app
