// Contact-model selection (Eqs. 15-17, Alg. 1 lines 1-13, Kopicki 2019).
#pragma once

#include <vector>

namespace gengrasp {

struct SelectionParams {
  double eta = 0.2;  // Eq. 15 threshold on the normalised contact-model norm
  int zeta = 3;      // Eq. 16: a view is kept when it has MORE than zeta kept contact models
  // A grasp none of whose views has more than zeta (a rim held by the thumb and one finger)
  // would lose the demonstration whole; its views are kept when they have more than
  // zeta_fallback instead (< 0: off, Eq. 16 as written for every grasp).
  int zeta_fallback = -1;
};

// The norm of one candidate contact model with its indices.
struct NormEntry {
  int link = -1, view = -1, grasp = -1;
  double norm = 0.0;  // ||M_img|| (Eq. 14); 0 for an empty model
};

struct SelectionResult {
  std::vector<char> kept;  // per entry: b_img && c_mg (Eq. 17)
  std::vector<char> hypothesis;  // per entry: b_img (Eq. 15)
  int kept_count = 0;
};

// Eq. 15: b_img = [N_L N_Vg N_G ||M_img|| / sum ||M|| > eta]; Eq. 16:
// c_mg = [sum_i b_img > zeta] (zeta_fallback for a grasp where no view passes);
// Eq. 17: keep (i, m, g) when both hold.
// num_links is N_L; views_per_grasp[g] is N_Vg.
SelectionResult select_contact_models(const std::vector<NormEntry>& entries, int num_links,
                                      const std::vector<int>& views_per_grasp,
                                      const SelectionParams& params);

}  // namespace gengrasp
