// Binding of parameter-struct members to dotted names ("selection.eta"), so a
// config file, the command line and the viewer read and write the same
// structs. Each module lists its fields once.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gengrasp {

struct ParamField {
  enum class Type { kDouble, kInt, kBool, kUint64, kString };
  std::string path;  // dotted, e.g. "selection.eta"
  Type type;
  void* ptr;
  std::string doc;   // one line: meaning and unit
  // The range a numeric value is accepted in (inclusive): what the quantity can
  // physically be, and what keeps time and memory bounded. Outside it, InputError.
  double lo = 0.0, hi = 0.0;
};

// Every numeric field states its range.
inline ParamField field(std::string path, double& v, std::string doc, double lo, double hi) {
  return {std::move(path), ParamField::Type::kDouble, &v, std::move(doc), lo, hi};
}
inline ParamField field(std::string path, int& v, std::string doc, int lo, int hi) {
  return {std::move(path), ParamField::Type::kInt, &v, std::move(doc), static_cast<double>(lo), static_cast<double>(hi)};
}
inline ParamField field(std::string path, bool& v, std::string doc) {
  return {std::move(path), ParamField::Type::kBool, &v, std::move(doc)};
}
inline ParamField field(std::string path, std::uint64_t& v, std::string doc) {  // seeds: any value
  return {std::move(path), ParamField::Type::kUint64, &v, std::move(doc)};
}
inline ParamField field(std::string path, std::string& v, std::string doc) {
  return {std::move(path), ParamField::Type::kString, &v, std::move(doc)};
}

// Nested JSON of the fields' current values.
nlohmann::json fields_to_json(const std::vector<ParamField>& fields);

// Sets fields from nested JSON. Unknown keys and values of the wrong type
// throw InputError naming `source` and the dotted key.
void apply_fields_json(const std::vector<ParamField>& fields, const nlohmann::json& j,
                       const std::string& source);

// Sets one field from "path=value" text (the command line's --set, or the option
// named). Throws InputError naming the option.
void apply_field_assignment(const std::vector<ParamField>& fields, const std::string& assignment,
                            const std::string& option = "--set");

}  // namespace gengrasp
