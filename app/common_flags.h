// The flags every command takes (README, "Common flags"):
//   --json      the result as one JSON document on stdout, nothing else there
//   --quiet     no progress and no informational lines (what was done, where it went, timings);
//               the result a command exists to print (an inspection's report, a trial's outcome),
//               warnings and errors are still printed
//   --progress  (commands with long steps) progress on stderr even when it is not a terminal
//               (app/progress.h)
#pragma once

#include <CLI/CLI.hpp>
#include <iostream>
#include <ostream>
#include <string>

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

// Where informational lines go: std::cout when `talk`, else nowhere.
inline std::ostream& info_stream(bool talk) {
  static std::ostream nowhere(nullptr);  // no buffer: everything written is dropped
  return talk ? std::cout : nowhere;
}

}  // namespace gengrasp::app
