// LearnParams as named fields: the model file's record, config files and --set.
#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/common/param_fields.h"
#include "core/learning/learner.h"
#include "core/learning/view_param_fields.h"

namespace gengrasp {

namespace {

std::vector<ParamField> learn_fields(LearnParams& p) {
  std::vector<ParamField> fields = view_prep_fields(p.prep, "demonstration views");
  append_fields(fields, feature_fields(p.features));
  append_fields(fields, model_distance_fields(p.distance));
  append_fields(fields, {
      field("contact.delta", p.contact.field.delta, "receptive-field cut-off, Eq. 10 [m]", 1e-4, 0.5),
      field("contact.lambda", p.contact.field.lambda, "receptive-field falloff, Eq. 10 [1/m^2]", 0.0, 1e8),
      field("contact.sigma_p", p.contact.sigma_p, "contact-model position bandwidth [m]", 1e-5, 0.1),
      field("contact.rotation_sigma", p.contact.rotation_sigma, "contact-model orientation bandwidth [rad]", 1e-3, 3.2),
      field("contact.sigma_r_curvature", p.contact.sigma_r_curvature, "curvature descriptor bandwidth [1/m]", 1e-6, 1e6),
      field("contact.sigma_r_fpfh", p.contact.sigma_r_fpfh, "FPFH descriptor bandwidth [bin units]", 1e-6, 1e6),
      field("contact.min_points", p.contact.min_points, "fewest features for a contact model", 1, 100000),
      field("selection.eta", p.selection.eta, "Eq. 15 threshold", 0.0, 1.0),
      field("selection.zeta", p.selection.zeta, "Eq. 16: views need more kept models than this", 0, 1000),
      field("selection.zeta_fallback", p.selection.zeta_fallback,
            "Eq. 16 for a grasp none of whose views passes zeta (< 0: off)", -1, 1000),
      field("clustering.damping", p.clustering.damping, "affinity propagation damping", 0.5, 0.999),
      field("clustering.max_iterations", p.clustering.max_iterations, "affinity propagation iterations", 1, 100000),
      field("clustering.convergence_iterations", p.clustering.convergence_iterations,
            "iterations with unchanged exemplars", 1, 100000),
      field("clustering.preference_scale", p.clustering.preference_scale, "multiplier of the median preference", -1e6, 1e6),
      field("prototype.xi", p.prototype.xi, "Eq. 24 spread", 0.0, 1e6),
      field("prototype.max_kernels", p.prototype.max_kernels, "kernels kept per prototype", 1, 1000000),
      field("hand_config.alpha", p.hand_config.alpha, "Eq. 26 weight falloff [1/rad^2]", 0.0, 1e6),
      field("hand_config.beta", p.hand_config.beta, "Eq. 25 gamma range", 0.0, 10.0),
      field("hand_config.num_kernels", p.hand_config.num_kernels, "Eq. 26 kernels", 1, 100000),
      field("hand_config.sigma", p.hand_config.sigma, "hand-configuration kernel width [rad]", 1e-6, 10.0),
      field("seed", p.seed, "random seed"),
  });
  return fields;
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
