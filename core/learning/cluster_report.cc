#include "core/learning/cluster_report.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/common/error.h"

namespace gengrasp {

std::vector<ClusterSummary> cluster_report(const GraspModel& m, const ClusterReportParams& params) {
  double xi = 1.0;
  if (m.params.is_object() && m.params.contains("prototype") && m.params["prototype"].is_object() &&
      m.params["prototype"].contains("xi") && m.params["prototype"]["xi"].is_number())
    xi = m.params["prototype"]["xi"].get<double>();
  if (!(xi > 0) || !std::isfinite(xi)) xi = 1.0;
  const int n_models = static_cast<int>(m.contact_models.size());
  std::vector<ClusterSummary> out;
  for (std::size_t l = 0; l < m.prototypes.size(); ++l) {
    const ContactPrototype& p = m.prototypes[l];
    const std::string where = "prototype " + std::to_string(l);
    if (p.exemplar < 0 || p.exemplar >= n_models || p.members.size() != p.member_weights.size())
      throw InputError(where, "its exemplar or member weights do not fit the model's contact models");
    double w_exemplar = 0.0;
    for (std::size_t k = 0; k < p.members.size(); ++k)
      if (p.members[k] == p.exemplar) w_exemplar = p.member_weights[k];
    ClusterSummary s;
    s.prototype = static_cast<int>(l);
    auto link_name = [&](int link) {
      return link >= 0 && link < static_cast<int>(m.link_names.size()) ? m.link_names[static_cast<std::size_t>(link)]
                                                                       : std::string("?");
    };
    s.link = link_name(m.contact_models[static_cast<std::size_t>(p.exemplar)].link);
    std::set<std::string> links, demos;
    for (std::size_t k = 0; k < p.members.size(); ++k) {
      const int i = p.members[k];
      if (i < 0 || i >= n_models) throw InputError(where, "member " + std::to_string(i) + " is not a contact model");
      const ContactModel& c = m.contact_models[static_cast<std::size_t>(i)];
      ClusterMember mem;
      mem.model = i;
      mem.grasp = c.grasp;
      mem.view = c.view;
      mem.link = link_name(c.link);
      if (const std::string* name = m.demonstration_name(c.grasp)) mem.demonstration = *name;
      mem.weight = p.member_weights[k];
      mem.exemplar = i == p.exemplar;
      // Eq. 24: w_k = exp(-xi d_k) / Z, the exemplar's d = 0.
      mem.distance = mem.exemplar || !(w_exemplar > 0) || !(mem.weight > 0)
                         ? (mem.exemplar ? 0.0 : 1.0)
                         : std::clamp(-std::log(mem.weight / w_exemplar) / xi, 0.0, 1.0);
      mem.outlier = !mem.exemplar && mem.distance >= params.outlier_distance;
      s.outliers += mem.outlier;
      s.farthest = std::max(s.farthest, mem.distance);
      links.insert(mem.link);
      demos.insert(mem.demonstration + "#" + std::to_string(mem.grasp));
      s.members.push_back(std::move(mem));
    }
    std::stable_sort(s.members.begin(), s.members.end(), [](const ClusterMember& a, const ClusterMember& b) {
      return a.exemplar != b.exemplar ? a.exemplar : a.distance < b.distance;
    });
    s.links = static_cast<int>(links.size());
    s.demonstrations = static_cast<int>(demos.size());
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace gengrasp
