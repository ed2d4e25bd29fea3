#include "core/learning/contact_selection.h"

#include "core/common/check.h"

#include <algorithm>
#include <cstddef>
#include <map>

namespace gengrasp {

SelectionResult select_contact_models(const std::vector<NormEntry>& entries, int num_links,
                                      const std::vector<int>& views_per_grasp,
                                      const SelectionParams& params) {
  SelectionResult r;
  r.kept.assign(entries.size(), 0);
  r.hypothesis.assign(entries.size(), 0);
  double total = 0.0;
  for (const auto& e : entries) total += e.norm;
  if (total <= 0.0) return r;
  const double num_grasps = static_cast<double>(views_per_grasp.size());
  std::map<std::pair<int, int>, int> per_view;  // (grasp, view) -> count of b_img
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const NormEntry& e = entries[k];
    GENGRASP_CHECK(e.grasp >= 0 && e.grasp < static_cast<int>(views_per_grasp.size()), "a contact model of an unknown grasp");
    const double n_views = views_per_grasp[static_cast<std::size_t>(e.grasp)];
    const double normalised = num_links * n_views * num_grasps * e.norm / total;
    r.hypothesis[k] = e.norm > 0.0 && normalised > params.eta;  // Eq. 15
    if (r.hypothesis[k]) per_view[{e.grasp, e.view}]++;
  }
  // Eq. 16's threshold per grasp: zeta, or zeta_fallback where no view of the grasp passes zeta.
  std::vector<int> zeta_g(views_per_grasp.size(), params.zeta);
  if (params.zeta_fallback >= 0) {
    std::vector<int> most(views_per_grasp.size(), 0);
    for (const auto& [gv, count] : per_view)
      most[static_cast<std::size_t>(gv.first)] = std::max(most[static_cast<std::size_t>(gv.first)], count);
    for (std::size_t g = 0; g < zeta_g.size(); ++g)
      if (most[g] <= params.zeta) zeta_g[g] = std::min(params.zeta, params.zeta_fallback);
  }
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const NormEntry& e = entries[k];
    const auto it = per_view.find({e.grasp, e.view});
    const bool view_kept = it != per_view.end() && it->second > zeta_g[static_cast<std::size_t>(e.grasp)];  // Eq. 16
    r.kept[k] = r.hypothesis[k] && view_kept;                                  // Eq. 17
    r.kept_count += r.kept[k];
  }
  return r;
}

}  // namespace gengrasp
