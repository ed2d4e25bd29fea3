// gengrasp: learn dexterous grasps from demonstration and transfer them to
// novel objects seen from a single depth view.
#include <nlohmann/json.hpp>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>

#include "app/commands.h"
#include "core/common/error.h"

namespace gengrasp::app {
namespace {
int g_exit_code = 0;
}
void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }

std::string assets_dir() {
  if (const char* env = std::getenv("GENGRASP_ASSETS")) return env;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    // build/app/gengrasp -> ../../assets; installed: ../share/gengrasp/assets
    for (const fs::path& candidate :
         {exe.parent_path() / "../../assets", exe.parent_path() / "../share/gengrasp/assets"}) {
      if (fs::is_directory(candidate)) return fs::weakly_canonical(candidate).string();
    }
  }
  return std::string(GENGRASP_SOURCE_DIR) + "/assets";
}
}  // namespace gengrasp::app

int main(int argc, char** argv) {
  CLI::App app{
      "gengrasp: learns dexterous grasps from demonstration and transfers them to novel\n"
      "objects seen from a single depth view (after Kopicki, Belter & Wyatt, IJRR 2019)."};
  app.set_version_flag("--version", std::string("gengrasp ") + GENGRASP_VERSION);
  app.require_subcommand(1);
  gengrasp::app::register_demo_command(app);
  gengrasp::app::register_hand_commands(app);
  gengrasp::app::register_cloud_commands(app);
  gengrasp::app::register_sim_commands(app);
  gengrasp::app::register_render_commands(app);
  gengrasp::app::register_view_command(app);
  gengrasp::app::register_learning_commands(app);
  gengrasp::app::register_plan_command(app);
  gengrasp::app::register_teach_command(app);
  gengrasp::app::register_evaluate_command(app);
  gengrasp::app::register_experiment_command(app);
  gengrasp::app::register_approve_command(app);
  gengrasp::app::register_execute_command(app);
  // A word that is no command: say which (CLI11 would say only that a subcommand is required).
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    const CLI::App& root = app;
    for (const CLI::App* sub : root.get_subcommands(std::function<bool(const CLI::App*)>())) {
      known = known || sub->check_name(argv[1]);
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "gengrasp: error: unknown command '" << argv[1] << "' (commands: " << names << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a command-line mistake (an unknown or misspelt flag, a missing
    // value) is printed by CLI11 and exits 2, as every input error does.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const gengrasp::InputError& e) {
    std::cerr << "gengrasp: error: " << e.what() << "\n";
    return 2;
  } catch (const nlohmann::json::exception& e) {
    // A reader that did not name its file still must not report input as a program failure.
    std::cerr << "gengrasp: error: malformed input: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gengrasp: error: " << e.what() << "\n";
    return 1;
  }
  return gengrasp::app::exit_code();
}
