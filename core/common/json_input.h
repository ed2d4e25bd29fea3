// Reading JSON from files and peers without trusting it (issue 19).
//
// nlohmann::json parses iteratively but copies, compares and dumps recursively, so a document
// nested 65,000 deep overflows the stack long after parsing; a number like 1e999 throws
// out_of_range, not parse_error; a value of the wrong type throws type_error from deep inside a
// reader. Every reader of outside JSON goes through parse_json_input / read_json_file, which
// bound the size and the nesting before parsing and turn every nlohmann error into an
// InputError naming the file.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/common/error.h"

namespace gengrasp {

struct JsonLimits {
  int max_depth = 64;                            // arrays and objects inside each other
  std::size_t max_bytes = std::size_t{1} << 30;  // 1 GiB: a TRIAL.json of a large scan is ~100 MB
};

// The deepest nesting of arrays and objects in `text` (strings skipped, escapes honoured);
// stops counting once past `stop_after`. Linear, no allocation.
int json_nesting_depth(std::string_view text, int stop_after);

// Parses `text` read from `source` (a file name, or "controller" for a peer). Throws InputError
// "source: ..." when it is too large, nested deeper than limits.max_depth, not valid JSON
// (invalid UTF-8 included) or holds a number out of range.
nlohmann::json parse_json_input(std::string_view text, const std::string& source, const JsonLimits& limits = {});

// read_file + parse_json_input; the file's size is checked before it is read.
nlohmann::json read_json_file(const std::string& path, const JsonLimits& limits = {});

// j[key] when `j` is an object that holds `key`; otherwise InputError(where, "WHAT has no \"KEY\"")
// (`what` says which part of the file, e.g. "the grasp"; empty: the file itself).
const nlohmann::json& json_member(const nlohmann::json& j, const std::string& key, const std::string& where,
                                  const std::string& what = "");

// Runs `interpret` (a reader's walk over parsed JSON) and turns the nlohmann errors it throws
// (a key of the wrong type, a missing key read with at()) into InputError naming `source`.
template <class F>
auto interpret_json(const std::string& source, F&& interpret) -> decltype(interpret()) {
  try {
    return interpret();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, std::string("unexpected content: ") + e.what());
  }
}

}  // namespace gengrasp
