// The flags every command takes (README, "Common flags"):
//   --json      the result as one JSON document on stdout, nothing else there
//   --quiet     no progress and no informational lines (what was done, where it went, timings);
//               the result a command exists to print (an inspection's report, a trial's outcome),
//               warnings and errors are still printed
//   --progress  (commands with long steps) progress on stderr even when it is not a terminal
//               (app/progress.h)
//   --package-path DIR  (commands that read a hand) folders searched for package://NAME/... meshes,
//               before ROS_PACKAGE_PATH (core/hand/resource_path.h); repeatable
#pragma once

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <ostream>
#include <string>
#include <vector>

namespace gengrasp::app {

struct CommonFlags {
  bool json = false;
  bool quiet = false;
  bool progress = false;
  // Informational lines on stdout: not with --json (stdout holds the JSON) nor with --quiet.
  bool talk() const { return !json && !quiet; }
};

inline void add_json_flag(CLI::App* cmd, bool& json, const std::string& what) {
  cmd->add_flag("--json", json, what + " as JSON on standard output (nothing else is printed there)");
}

inline void add_quiet_flag(CLI::App* cmd, bool& quiet) {
  cmd->add_flag("--quiet", quiet,
                "No progress and no informational lines; the result, warnings and errors are still printed");
}

inline void add_progress_flag(CLI::App* cmd, bool& progress) {
  cmd->add_flag("--progress", progress,
                "Progress of the long steps on stderr even when it is not a terminal (not with --quiet)");
}

// --json, --quiet and, where `progress`, --progress.
inline void add_common_flags(CLI::App* cmd, CommonFlags& f, const std::string& json_what, bool progress) {
  add_json_flag(cmd, f.json, json_what);
  add_quiet_flag(cmd, f.quiet);
  if (progress) add_progress_flag(cmd, f.progress);
}

// --package-path DIR (repeatable) for a command that reads a hand, wherever the hand comes from
// (a URDF given, a model's, a GRASPS.json's, a demonstration's): the folders are put before
// ROS_PACKAGE_PATH in this process, which every hand loader searches after its own list.
inline void add_package_path_flag(CLI::App* cmd) {
  cmd->add_option_function<std::vector<std::string>>(
         "--package-path",
         [](const std::vector<std::string>& dirs) {
           std::string path;
           for (const std::string& d : dirs) path += (path.empty() ? "" : ":") + d;
           if (const char* old = std::getenv("ROS_PACKAGE_PATH"); old && *old) path += std::string(":") + old;
           setenv("ROS_PACKAGE_PATH", path.c_str(), 1);
         },
         "Folder searched for a hand's package://NAME/... meshes (DIR/NAME/... or DIR/... when DIR is "
         "named NAME), before ROS_PACKAGE_PATH; repeatable")
      ->check(CLI::ExistingDirectory)
      ->allow_extra_args(false);
}

// Where informational lines go: std::cout when `talk`, else nowhere.
inline std::ostream& info_stream(bool talk) {
  static std::ostream nowhere(nullptr);  // no buffer: everything written is dropped
  return talk ? std::cout : nowhere;
}

}  // namespace gengrasp::app
