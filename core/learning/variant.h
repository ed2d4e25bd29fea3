// The paper's algorithmic variants A1-A6 (Table 6, Kopicki 2019).
#pragma once

#include <string>
#include <vector>

#include "core/cloud/features.h"

namespace gengrasp {

struct Variant {
  std::string name = "A4";
  bool view_based = true;      // one grasp model per training view (A2-A6); A1 registers all views
  bool new_evaluation = true;  // query-density weights exp(-phi d_dd) (A3-A6) instead of M(r)
  bool merging = true;         // contact-model clustering into prototypes (A4, A6)
  DescriptorKind descriptor = DescriptorKind::kCurvature;  // A5, A6: FPFH
};

// A1 ... A6 by name (case-insensitive). Throws InputError naming the valid ones otherwise.
Variant variant_preset(const std::string& name);
std::vector<std::string> variant_names();
// "A4" for a preset, or "custom(view,new-eval,merge,curvature)" otherwise.
std::string describe(const Variant& v);

}  // namespace gengrasp
