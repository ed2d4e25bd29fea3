// Subcommand registration. Each cmd_*.cc adds its subcommands to the app; a
// subcommand's callback stores the process exit code with set_exit_code().
#pragma once

#include <CLI/CLI.hpp>

namespace gengrasp::app {

void register_hand_commands(CLI::App& app);
void register_cloud_commands(CLI::App& app);
void register_demo_command(CLI::App& app);
void register_sim_commands(CLI::App& app);
void register_render_commands(CLI::App& app);
void register_view_command(CLI::App& app);
void register_learning_commands(CLI::App& app);
void register_plan_command(CLI::App& app);
void register_teach_command(CLI::App& app);
void register_evaluate_command(CLI::App& app);
void register_experiment_command(CLI::App& app);
void register_approve_command(CLI::App& app);
void register_execute_command(CLI::App& app);

void set_exit_code(int code);
int exit_code();

// Folder of the source tree's bundled assets (assets/), or where the program
// finds them relative to its executable.
std::string assets_dir();

}  // namespace gengrasp::app
