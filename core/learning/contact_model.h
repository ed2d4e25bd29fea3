// Contact models (Eqs. 11-14, Kopicki 2019): for hand link i, view m and grasp g,
// a kernel density over the link pose u relative to nearby surface features,
// with the features' descriptors, weighted by the receptive field (Eq. 10).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/cloud/features.h"
#include "core/cloud/spatial_grid.h"
#include "core/common/pose.h"
#include "core/density/kernel_density.h"
#include "core/learning/receptive_field.h"

namespace gengrasp {

class LinkSurface;

struct ContactModelParams {
  ReceptiveFieldParams field;          // Eq. 10: delta = 1 cm, lambda = 50
  double sigma_p = 0.005;              // m, the paper's Table 6
  double rotation_sigma = 0.5;         // rad, the paper's sigma_q = 0.5 (angular), as a
                                       // concentration via vmf_kappa_for_rotation_stddev (16)
  double sigma_r_curvature = 10.0;     // 1/m, the paper's sigma_r = 10 for curvatures
  double sigma_r_fpfh = 10.0;          // FPFH bin units (bins of a group sum to 100)
  int min_points = 20;                 // fewer features in the field: no contact model
                                       // (Golem uses 50 at its denser sampling)
  KernelBandwidth bandwidth(DescriptorKind kind) const;
};

// The surface kernels of a contact model in the link frame: where the surface
// lies relative to the link (positions and normals of u^-1), for the distances
// of Eqs. 18-22 and for drawing (the paper's Figs. 10-11).
struct SurfacePatch {
  std::vector<Eigen::Vector3f> p_L;  // surface point positions in the link frame
  std::vector<Eigen::Vector3f> n_L;  // unit surface normals in the link frame
  SpatialGrid grid;                  // over p_L, for nearest-neighbour search
  Eigen::AlignedBox3f box;           // bounds of p_L (empty when there are none)
  // p_L and n_L in grid order (structure of arrays): the entries grid.order()[k]
  // at k, so each of the grid's ranges is one contiguous run for the distances.
  std::vector<float> gx, gy, gz, gnx, gny, gnz;
  void build_index(double cell);
  std::size_t size() const { return p_L.size(); }
};

struct ContactModel {
  int link = -1;       // hand link index i
  int view = -1;       // view m within the grasp; -1 for a registered (A1) model
  int grasp = -1;      // demonstration index g
  double norm = 0.0;   // ||M_img|| = sum_j F_i(v_j) (Eq. 14)
  KernelDensity density{2};  // kernels at u_j = v_j^-1 o s_i with descriptor r_j, weight F_i(v_j)
  SurfacePatch patch;  // the kernels as u_j^-1 positions and normals (the same set, any order)
};

// Eqs. 11-14: the contact model of the link with surface `surface` at pose X_WL
// from the features of one view (positions in the world). Empty density
// (norm 0) when fewer than params.min_points features lie in the receptive field.
ContactModel learn_contact_model(const LinkSurface& surface, const Pose& X_WL,
                                 const SurfaceFeatures& features, const ContactModelParams& params);

// Rebuilds the derived parts (patch and its index) from the density's kernels,
// e.g. after loading a model file.
void rebuild_patch(ContactModel& model, double grid_cell);

}  // namespace gengrasp
