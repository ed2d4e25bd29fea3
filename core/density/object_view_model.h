// The object-view model (Eq. 8): the surface of one view of an object as an
// equal-weight kernel density over surface-feature poses and descriptors,
//   O(v, r) = sum_j (1/N) K(v, r | x_j, sigma_x),  x_j = (p_j, q_j, r_j),
// with the kernel of Eq. 4 and one feature per point of the prepared view.
#pragma once

#include "core/cloud/features.h"
#include "core/cloud/point_cloud.h"
#include "core/density/kernel_density.h"

namespace gengrasp {

struct ObjectViewModelParams {
  double sigma_p = 0.005;            // m: position bandwidth (about the 5 mm voxel spacing)
  double kappa = 100.0;              // orientation concentration (~0.2 rad per axis)
  double sigma_r_curvature = 5.0;    // 1/m: descriptor bandwidth for (k1, k2)
  double sigma_r_fpfh = 10.0;        // FPFH bin units (each 11-bin group sums to 100)
  DensityCutoffs cutoffs;
};

struct ObjectViewModel {
  SurfaceFeatures features;  // the view's features; kernel j is features.points[density.source_index(j)]
  KernelDensity density;     // Eq. 8; descriptor_dim() = features.descriptor_dim()
};

// Eq. 8 from computed features. Throws InputError when `features` is empty.
ObjectViewModel build_object_view_model(SurfaceFeatures features,
                                        const ObjectViewModelParams& params = {});

// Features of `view` (facing its camera) then Eq. 8.
ObjectViewModel build_object_view_model(const PointCloud& view, const FeatureParams& features,
                                        const ObjectViewModelParams& params = {});

}  // namespace gengrasp
