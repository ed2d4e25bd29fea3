// gengrasp: learn dexterous grasps from demonstration and transfer them to
// novel objects seen from a single depth view.
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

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
namespace {

// Edit distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// "; did you mean X?" for the closest of `names` to `word`, when it is close.
std::string suggestion(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& n : names) {
    const std::size_t d = edit_distance(word, n);
    if (d < best_d) best_d = d, best = n;
  }
  return best.empty() ? "" : "; did you mean " + best + "?";
}

bool looks_like_option(const std::string& arg) {
  if (arg.size() < 2 || arg[0] != '-') return false;
  try {  // a negative number is a value
    std::size_t used = 0;
    std::stod(arg, &used);
    return used != arg.size();
  } catch (const std::exception&) {
    return true;
  }
}

// The command-line mistake to name: an argument no command takes (a misspelt flag, a word that is
// no subcommand), even where CLI11 stopped first at a required option it found missing (often the
// misspelt one). Prints it and returns true; false when there is none.
bool report_unexpected(const CLI::App& root) {
  const CLI::App* cmd = &root;
  std::string path = "gengrasp";
  for (;;) {
    const std::vector<std::string> left = cmd->remaining(false);
    std::vector<const CLI::App*> subs;
    for (const CLI::App* sub : cmd->get_subcommands(std::function<bool(const CLI::App*)>()))
      if (!sub->get_name().empty()) subs.push_back(sub);
    for (const std::string& arg : left) {
      if (!looks_like_option(arg)) continue;
      const std::string name = arg.substr(0, arg.find('='));
      std::vector<std::string> names;
      for (const CLI::Option* o : cmd->get_options()) {
        for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
        for (const std::string& s : o->get_snames()) names.push_back("-" + s);
      }
      std::cerr << path << ": error: unknown option '" << name << "'" << suggestion(name, names) << " (see "
                << path << " --help)\n";
      return true;
    }
    const std::vector<CLI::App*> parsed = cmd->get_subcommands();
    if (!left.empty() && !subs.empty() && parsed.empty()) {
      std::string names;
      std::vector<std::string> list;
      for (const CLI::App* sub : subs) {
        names += (names.empty() ? "" : ", ") + sub->get_name();
        list.push_back(sub->get_name());
      }
      std::cerr << path << ": error: unknown command '" << left.front() << "'" << suggestion(left.front(), list)
                << " (commands: " << names << ")\n";
      return true;
    }
    if (!left.empty()) {
      std::cerr << path << ": error: unexpected argument '" << left.front() << "' (see " << path << " --help)\n";
      return true;
    }
    if (parsed.empty()) return false;
    cmd = parsed.front();
    path += " " + cmd->get_name();
  }
}

}  // namespace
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
    std::vector<std::string> list;
    const CLI::App& root = app;
    for (const CLI::App* sub : root.get_subcommands(std::function<bool(const CLI::App*)>())) {
      known = known || sub->check_name(argv[1]);
      names += (names.empty() ? "" : ", ") + sub->get_name();
      list.push_back(sub->get_name());
    }
    if (!known) {
      std::cerr << "gengrasp: error: unknown command '" << argv[1] << "'" << gengrasp::app::suggestion(argv[1], list)
                << " (commands: " << names << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a command-line mistake (an unknown or misspelt flag, a missing
    // value) exits 2, as every input error does, with a message naming it: an unknown argument
    // first, else CLI11's message.
    if (e.get_exit_code() == 0) return app.exit(e);
    if (gengrasp::app::report_unexpected(app)) return 2;
    app.exit(e);
    return 2;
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
