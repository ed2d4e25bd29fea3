// LearnParams as named fields: the model file's record, config files and --set.
#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/common/param_fields.h"
#include "core/learning/learner.h"

namespace gengrasp {

namespace {

std::vector<ParamField> learn_fields(LearnParams& p) {
  return {
      field("prep.voxel_size", p.prep.voxel_size, "voxel grid of demonstration views [m]"),
      field("prep.unit_scale", p.prep.unit_scale, "cloud units to metres"),
      field("prep.remove_plane", p.prep.remove_plane, "remove the supporting plane (RANSAC)"),
      field("features.normal_radius", p.features.normal_radius, "PCA normals and curvatures [m]"),
      field("features.fpfh_radius", p.features.fpfh_radius, "FPFH neighbourhood [m]"),
      field("contact.delta", p.contact.field.delta, "receptive-field cut-off, Eq. 10 [m]"),
      field("contact.lambda", p.contact.field.lambda, "receptive-field falloff, Eq. 10 [1/m^2]"),
      field("contact.sigma_p", p.contact.sigma_p, "contact-model position bandwidth [m]"),
      field("contact.rotation_sigma", p.contact.rotation_sigma, "contact-model orientation bandwidth [rad]"),
      field("contact.sigma_r_curvature", p.contact.sigma_r_curvature, "curvature descriptor bandwidth [1/m]"),
      field("contact.sigma_r_fpfh", p.contact.sigma_r_fpfh, "FPFH descriptor bandwidth [bin units]"),
      field("contact.min_points", p.contact.min_points, "fewest features for a contact model"),
      field("selection.eta", p.selection.eta, "Eq. 15 threshold"),
      field("selection.zeta", p.selection.zeta, "Eq. 16: views need more kept models than this"),
      field("distance.w_lin", p.distance.w_lin, "Eq. 18 position weight [1/m^2]"),
      field("distance.w_ang", p.distance.w_ang, "Eq. 18 normal weight"),
      field("distance.search_radius", p.distance.search_radius, "nearest-neighbour radius, Eq. 20 [m]"),
      field("clustering.damping", p.clustering.damping, "affinity propagation damping"),
      field("clustering.max_iterations", p.clustering.max_iterations, "affinity propagation iterations"),
      field("clustering.convergence_iterations", p.clustering.convergence_iterations,
            "iterations with unchanged exemplars"),
      field("clustering.preference_scale", p.clustering.preference_scale, "multiplier of the median preference"),
      field("prototype.xi", p.prototype.xi, "Eq. 24 spread"),
      field("prototype.max_kernels", p.prototype.max_kernels, "kernels kept per prototype"),
      field("hand_config.alpha", p.hand_config.alpha, "Eq. 26 weight falloff [1/rad^2]"),
      field("hand_config.beta", p.hand_config.beta, "Eq. 25 gamma range"),
      field("hand_config.num_kernels", p.hand_config.num_kernels, "Eq. 26 kernels"),
      field("hand_config.sigma", p.hand_config.sigma, "hand-configuration kernel width [rad]"),
      field("seed", p.seed, "random seed"),
  };
}

}  // namespace

nlohmann::json to_json(const LearnParams& p_in) {
  LearnParams p = p_in;
  nlohmann::json j = fields_to_json(learn_fields(p));
  j["variant"] = {{"name", p.variant.name},
                  {"view_based", p.variant.view_based},
                  {"new_evaluation", p.variant.new_evaluation},
                  {"merging", p.variant.merging},
                  {"descriptor", descriptor_name(p.variant.descriptor)}};
  return j;
}

void apply_json(const nlohmann::json& j_in, LearnParams& p, const std::string& source) {
  nlohmann::json j = j_in;
  if (j.contains("variant")) {
    const auto& v = j["variant"];
    if (v.is_string()) {
      p.variant = variant_preset(v.get<std::string>());
    } else if (v.is_object() && v.contains("name")) {
      p.variant = variant_preset(v["name"].get<std::string>());
    } else {
      throw InputError(source, "\"variant\" must be a name such as \"A4\"");
    }
    j.erase("variant");
  }
  apply_fields_json(learn_fields(p), j, source);
}

}  // namespace gengrasp
