#include "core/learning/variant.h"

#include <algorithm>
#include <cctype>

#include "core/common/error.h"

namespace gengrasp {

Variant variant_preset(const std::string& name_in) {
  std::string name = name_in;
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::toupper(c); });
  Variant v;
  v.name = name;
  using D = DescriptorKind;
  if (name == "A1") {
    v.view_based = false, v.new_evaluation = false, v.merging = false, v.descriptor = D::kCurvature;
  } else if (name == "A2") {
    v.view_based = true, v.new_evaluation = false, v.merging = false, v.descriptor = D::kCurvature;
  } else if (name == "A3") {
    v.view_based = true, v.new_evaluation = true, v.merging = false, v.descriptor = D::kCurvature;
  } else if (name == "A4") {
    v.view_based = true, v.new_evaluation = true, v.merging = true, v.descriptor = D::kCurvature;
  } else if (name == "A5") {
    v.view_based = true, v.new_evaluation = true, v.merging = false, v.descriptor = D::kFpfh;
  } else if (name == "A6") {
    v.view_based = true, v.new_evaluation = true, v.merging = true, v.descriptor = D::kFpfh;
  } else {
    throw InputError("--variant", "unknown variant '" + name_in + "' (expected one of A1 A2 A3 A4 A5 A6)");
  }
  return v;
}

std::vector<std::string> variant_names() { return {"A1", "A2", "A3", "A4", "A5", "A6"}; }

std::string describe(const Variant& v) {
  for (const auto& n : variant_names()) {
    const Variant p = variant_preset(n);
    if (p.view_based == v.view_based && p.new_evaluation == v.new_evaluation &&
        p.merging == v.merging && p.descriptor == v.descriptor)
      return n;
  }
  return std::string("custom(") + (v.view_based ? "view" : "registered") + "," +
         (v.new_evaluation ? "new-eval" : "vanilla-eval") + "," + (v.merging ? "merge" : "no-merge") +
         "," + descriptor_name(v.descriptor) + ")";
}

}  // namespace gengrasp
