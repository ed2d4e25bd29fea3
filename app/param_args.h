// Parameter input shared by the commands that take --config FILE and --set NAME=VALUE.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/common/json_input.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace gengrasp::app {

using gengrasp::read_json_file;  // bounded, names the file (core/common/json_input.h)

// "a.b=VALUE" as the nested object {"a": {"b": VALUE}}; VALUE is JSON, or a
// string when it does not parse as JSON.
inline nlohmann::json assignment_to_json(const std::string& s) {
  const auto eq = s.find('=');
  if (eq == std::string::npos) throw InputError("--set", "expected NAME=VALUE, got '" + s + "'");
  nlohmann::json v;
  try {
    v = parse_json_input(s.substr(eq + 1), "--set");
  } catch (const InputError&) {
    v = s.substr(eq + 1);
  }
  std::string path = s.substr(0, eq);
  for (auto& c : path)
    if (c == '.') c = '/';
  nlohmann::json j = nlohmann::json::object();
  j[nlohmann::json::json_pointer("/" + path)] = v;
  return j;
}

}  // namespace gengrasp::app
