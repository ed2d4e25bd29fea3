// Named fields (param_fields.h) of the parameter structs that learning and planning both hold:
// view preparation, features and the model distance. Listed once, so a quantity has one range
// and one meaning whether a demonstration view or a test view is prepared.
#pragma once

#include <string>
#include <vector>

#include "core/cloud/features.h"
#include "core/cloud/view_prep.h"
#include "core/common/param_fields.h"
#include "core/learning/model_distance.h"

namespace gengrasp {

// "prep.voxel_size", "prep.unit_scale", "prep.remove_plane"; `views` names the views prepared
// ("demonstration views", "the test view").
std::vector<ParamField> view_prep_fields(ViewPrepParams& p, const std::string& views);

// "features.normal_radius", "features.fpfh_radius".
std::vector<ParamField> feature_fields(FeatureParams& p);

// "distance.w_lin", "distance.w_ang", "distance.search_radius" (Eqs. 18-20).
std::vector<ParamField> model_distance_fields(ModelDistanceParams& p);

// `more` appended to `fields`.
void append_fields(std::vector<ParamField>& fields, std::vector<ParamField> more);

}  // namespace gengrasp
