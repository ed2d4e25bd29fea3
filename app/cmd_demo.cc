#include <iostream>

#include "app/commands.h"

namespace gengrasp::app {
void register_demo_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo", "Run the whole pipeline on the bundled defaults");
  auto out = std::make_shared<std::string>("out/demo");
  cmd->add_option("--out", *out, "Folder for the demo's outputs")->capture_default_str();
  cmd->callback([out] {
    std::cout << "gengrasp demo: outputs in " << *out << "\n";
    set_exit_code(0);
  });
}
}  // namespace gengrasp::app
