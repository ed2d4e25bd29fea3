#include "hardware/experiment/testset.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "core/common/json_input.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace gengrasp::sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t kMaxCases = 10000;

bool safe_name(const std::string& s) {
  if (s.empty() || s.size() > 100 || s[0] == '.') return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

std::string string_of(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key)) return {};
  if (!j.at(key).is_string()) throw InputError(where, "'" + key + "' must be a string");
  return j.at(key).get<std::string>();
}

}  // namespace

static TestSet load_testset_walk(const std::string& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::exception& e) {
    throw InputError(path, std::string("cannot be read: ") + e.what());
  }
  const json j = parse_json_input(text, path);
  if (!j.is_object()) throw InputError(path, "must be a JSON object");
  for (const auto& [key, value] : j.items())
    if (!std::set<std::string>{"format", "version", "name", "description", "camera", "seed", "table", "cases"}.count(key))
      throw InputError(path, "'" + key + "' is not a known key");
  if (string_of(j, "format", path) != "gengrasp-testset") throw InputError(path, "'format' must be \"gengrasp-testset\"");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<long>() != 1)
    throw InputError(path, "'version' must be 1");
  if (!j.contains("camera")) throw InputError(path, "'camera' is missing (the one viewpoint of every case)");
  if (!j.contains("cases") || !j["cases"].is_array() || j["cases"].empty())
    throw InputError(path, "'cases' must be a non-empty list");
  if (j["cases"].size() > kMaxCases) throw InputError(path, "has more than 10000 cases");
  std::uint64_t seed = 0;
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned() || j["seed"].get<std::uint64_t>() > (1ull << 40))
      throw InputError(path, "'seed' must be a non-negative integer below 2^40");
    seed = j["seed"].get<std::uint64_t>();
  }
  TestSet t;
  t.path = path;
  t.name = string_of(j, "name", path);
  if (t.name.empty()) t.name = fs::path(path).stem().string();
  t.description = string_of(j, "description", path);
  const std::string base = fs::absolute(path).parent_path().string();
  std::set<std::string> names;
  for (std::size_t k = 0; k < j["cases"].size(); ++k) {
    const json& c = j["cases"][k];
    const std::string where = path + ": case " + std::to_string(k);
    if (!c.is_object()) throw InputError(where, "must be a JSON object");
    for (const auto& [key, value] : c.items())
      if (!std::set<std::string>{"name", "object", "pose", "thick", "note"}.count(key))
        throw InputError(where, "'" + key + "' is not a known key");
    TestCase tc;
    tc.name = string_of(c, "name", where);
    if (!safe_name(tc.name)) throw InputError(where, "'name' must be 1-100 characters of [A-Za-z0-9_.-], not starting with '.'");
    if (!names.insert(tc.name).second) throw InputError(where, "name '" + tc.name + "' is used twice");
    tc.note = string_of(c, "note", where);
    if (c.contains("thick")) {
      if (!c["thick"].is_boolean()) throw InputError(where, "'thick' must be true or false");
      tc.thick = c["thick"].get<bool>();
    }
    if (!c.contains("object")) throw InputError(where, "'object' is missing");
    json scene = {{"object", c["object"]}, {"camera", j["camera"]}, {"seed", seed + k}};
    if (c.contains("pose")) scene["pose"] = c["pose"];
    if (j.contains("table")) scene["table"] = j["table"];
    tc.scene = parse_scene(scene.dump(), path + ": case '" + tc.name + "'", base);
    t.cases.push_back(std::move(tc));
  }
  return t;
}

TestSet load_testset(const std::string& path) {
  return interpret_json(path, [&] { return load_testset_walk(path); });
}

}  // namespace gengrasp::sim
