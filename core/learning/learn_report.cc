#include "core/learning/learn_report.h"

#include <nlohmann/json.hpp>
#include <set>

#include "core/learning/grasp_model.h"

namespace gengrasp {

nlohmann::json learn_timing_json(const LearnTiming& t) {
  return {{"views", t.views},           {"contact_models", t.contact_models}, {"hand_configs", t.hand_configs},
          {"selection", t.selection},   {"distances", t.distances},           {"clustering", t.clustering},
          {"prototypes", t.prototypes}, {"total", t.total}};
}

nlohmann::json learn_report_json(const LearnReport& r, const GraspModel& model) {
  using nlohmann::json;
  const auto link_name = [&](int l) {
    return l >= 0 && l < static_cast<int>(model.link_names.size()) ? model.link_names[static_cast<size_t>(l)] : "?";
  };
  const auto demo_name = [&](int g) {
    const std::string* name = model.demonstration_name(g);
    return name ? *name : std::string("?");
  };
  json j;
  j["models"] = json::array();
  j["kept"] = json::array();
  std::map<std::string, std::set<int>> views_kept;
  for (size_t k = 0; k < r.models.size(); ++k) {
    const LearnReport::Model& m = r.models[k];
    j["models"].push_back({{"link", link_name(m.link)}, {"view", m.view}, {"grasp", m.grasp},
                           {"demonstration", demo_name(m.grasp)}, {"norm", m.norm}, {"kept", m.kept}});
    if (m.kept) {
      j["kept"].push_back(k);
      views_kept[demo_name(m.grasp)].insert(m.view);
    }
  }
  j["views_kept"] = json::object();
  for (const auto& [name, views] : views_kept) j["views_kept"][name] = std::vector<int>(views.begin(), views.end());
  j["distance_matrix"] = json::array();
  for (Eigen::Index a = 0; a < r.distance_matrix.rows(); ++a) {
    json row = json::array();
    for (Eigen::Index b = 0; b < r.distance_matrix.cols(); ++b) row.push_back(r.distance_matrix(a, b));
    j["distance_matrix"].push_back(row);
  }
  j["clusters"] = json::array();
  for (size_t c = 0; c < model.prototypes.size(); ++c) {
    const ContactPrototype& p = model.prototypes[c];
    j["clusters"].push_back({{"exemplar", p.exemplar}, {"members", p.members},
                             {"link", link_name(model.contact_models[static_cast<size_t>(p.exemplar)].link)}});
  }
  j["affinity_propagation"] = {{"preference", r.ap.preference}, {"damping", r.damping},
                               {"iterations", r.ap.iterations}, {"converged", r.ap.converged}};
  j["stage_s"] = learn_timing_json(model.timing);
  return j;
}

}  // namespace gengrasp
