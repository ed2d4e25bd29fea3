// Parameter input shared by the commands that take --config FILE and --set NAME=VALUE.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace gengrasp::app {

// A JSON file; InputError naming it when malformed.
inline nlohmann::json read_json_file(const std::string& path) {
  try {
    return nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, std::string("malformed JSON: ") + e.what());
  }
}

// "a.b=VALUE" as the nested object {"a": {"b": VALUE}}; VALUE is JSON, or a
// string when it does not parse as JSON.
inline nlohmann::json assignment_to_json(const std::string& s) {
  const auto eq = s.find('=');
  if (eq == std::string::npos) throw InputError("--set", "expected NAME=VALUE, got '" + s + "'");
  nlohmann::json v;
  try {
    v = nlohmann::json::parse(s.substr(eq + 1));
  } catch (const nlohmann::json::parse_error&) {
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
