#include "core/common/json_input.h"

#include <filesystem>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace gengrasp {

int json_nesting_depth(std::string_view text, int stop_after) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) deepest = depth;
      if (deepest > stop_after) return deepest;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

nlohmann::json parse_json_input(std::string_view text, const std::string& source, const JsonLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw InputError(source, "JSON of " + std::to_string(text.size()) + " bytes is over the limit of " +
                                 std::to_string(limits.max_bytes));
  if (json_nesting_depth(text, limits.max_depth) > limits.max_depth)
    throw InputError(source, "JSON nested deeper than " + std::to_string(limits.max_depth) + " levels");
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {  // out_of_range: a number like 1e999
    throw InputError(source, std::string("JSON value out of range: ") + e.what());
  }
}

nlohmann::json read_json_file(const std::string& path, const JsonLimits& limits) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > limits.max_bytes)
    throw InputError(path, "file of " + std::to_string(size) + " bytes is over the limit of " +
                               std::to_string(limits.max_bytes) + " for JSON");
  return parse_json_input(read_file(path), path, limits);
}

const nlohmann::json& json_member(const nlohmann::json& j, const std::string& key, const std::string& where,
                                  const std::string& what) {
  if (!j.is_object() || !j.contains(key))
    throw InputError(where, (what.empty() ? std::string() : what + " ") + "has no \"" + key + "\"");
  return j[key];
}

}  // namespace gengrasp
