#include "core/learning/view_param_fields.h"

#include <iterator>

namespace gengrasp {

std::vector<ParamField> view_prep_fields(ViewPrepParams& p, const std::string& views) {
  return {field("prep.voxel_size", p.voxel_size, "voxel grid of " + views + " [m]", 0.0, 0.05),
          field("prep.unit_scale", p.unit_scale, "cloud units to metres", 1e-6, 1e3),
          field("prep.remove_plane", p.remove_plane, "remove the supporting plane (RANSAC)")};
}

std::vector<ParamField> feature_fields(FeatureParams& p) {
  return {field("features.normal_radius", p.normal_radius, "PCA normals and curvatures [m]", 0.001, 0.2),
          field("features.fpfh_radius", p.fpfh_radius, "FPFH neighbourhood [m]", 0.001, 0.2)};
}

std::vector<ParamField> model_distance_fields(ModelDistanceParams& p) {
  return {field("distance.w_lin", p.w_lin, "Eq. 18 position weight [1/m^2]", 0.0, 1e8),
          field("distance.w_ang", p.w_ang, "Eq. 18 normal weight", 0.0, 1e4),
          field("distance.search_radius", p.search_radius, "nearest-neighbour radius, Eq. 20 [m]", 1e-4, 0.5)};
}

void append_fields(std::vector<ParamField>& fields, std::vector<ParamField> more) {
  fields.insert(fields.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
}

}  // namespace gengrasp
