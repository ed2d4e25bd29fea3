#include "core/common/param_fields.h"

#include <cmath>
#include <functional>
#include <sstream>

#include "core/common/json_input.h"
#include "core/common/error.h"

namespace gengrasp {
using nlohmann::json;

namespace {

const ParamField* find_field(const std::vector<ParamField>& fields, const std::string& path) {
  for (const auto& f : fields)
    if (f.path == path) return &f;
  return nullptr;
}

std::string number_text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

void check_range(const ParamField& f, double x, const std::string& source) {
  if (x >= f.lo && x <= f.hi) return;
  throw InputError(source, "\"" + f.path + "\" must lie in [" + number_text(f.lo) + ", " + number_text(f.hi) +
                               "], got " + number_text(x) + (f.doc.empty() ? "" : " (" + f.doc + ")"));
}

void set_from_json(const ParamField& f, const json& v, const std::string& source) {
  const auto bad = [&](const char* want) {
    throw InputError(source, "\"" + f.path + "\" must be " + want + ", got " + v.dump());
  };
  switch (f.type) {
    case ParamField::Type::kDouble:
      if (!v.is_number() || !std::isfinite(v.get<double>())) bad("a finite number");
      check_range(f, v.get<double>(), source);
      *static_cast<double*>(f.ptr) = v.get<double>();
      break;
    case ParamField::Type::kInt:
      if (!v.is_number_integer()) bad("an integer");
      // Compared as a double first: a value past int's range must not wrap into it.
      check_range(f, v.get<double>(), source);
      *static_cast<int*>(f.ptr) = static_cast<int>(v.get<double>());
      break;
    case ParamField::Type::kBool:
      if (!v.is_boolean()) bad("true or false");
      *static_cast<bool*>(f.ptr) = v.get<bool>();
      break;
    case ParamField::Type::kUint64:
      if (!v.is_number_unsigned()) bad("a non-negative integer");
      *static_cast<std::uint64_t*>(f.ptr) = v.get<std::uint64_t>();
      break;
    case ParamField::Type::kString:
      if (!v.is_string()) bad("a string");
      *static_cast<std::string*>(f.ptr) = v.get<std::string>();
      break;
  }
}

json value_of(const ParamField& f) {
  switch (f.type) {
    case ParamField::Type::kDouble: return *static_cast<const double*>(f.ptr);
    case ParamField::Type::kInt: return *static_cast<const int*>(f.ptr);
    case ParamField::Type::kBool: return *static_cast<const bool*>(f.ptr);
    case ParamField::Type::kUint64: return *static_cast<const std::uint64_t*>(f.ptr);
    case ParamField::Type::kString: return *static_cast<const std::string*>(f.ptr);
  }
  return nullptr;
}

}  // namespace

json fields_to_json(const std::vector<ParamField>& fields) {
  json out = json::object();
  for (const auto& f : fields) out[json::json_pointer("/" + [&] {
        std::string p = f.path;
        for (auto& c : p) if (c == '.') c = '/';
        return p;
      }())] = value_of(f);
  return out;
}

void apply_fields_json(const std::vector<ParamField>& fields, const json& j,
                       const std::string& source) {
  std::function<void(const json&, const std::string&)> walk = [&](const json& node,
                                                                  const std::string& prefix) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
      const ParamField* f = find_field(fields, path);
      if (f) {
        set_from_json(*f, it.value(), source);
      } else if (it.value().is_object()) {
        walk(it.value(), path);
      } else {
        throw InputError(source, "unknown parameter \"" + path + "\"");
      }
    }
  };
  if (!j.is_object()) throw InputError(source, "parameters must be a JSON object");
  walk(j, "");
}

void apply_field_assignment(const std::vector<ParamField>& fields, const std::string& assignment,
                            const std::string& option) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw InputError(option, "expected NAME=VALUE, got '" + assignment + "'");
  const std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  const ParamField* f = find_field(fields, path);
  if (!f) throw InputError(option, "unknown parameter \"" + path + "\"");
  json v;
  if (f->type == ParamField::Type::kString) {
    v = text;
  } else {
    try {
      v = parse_json_input(text, option);
    } catch (const InputError&) {
      throw InputError(option, "\"" + path + "\": '" + text + "' is not a value");
    }
  }
  set_from_json(*f, v, option);
}

}  // namespace gengrasp
