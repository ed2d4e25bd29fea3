#include "core/density/object_view_model.h"

#include <vector>

#include "core/common/error.h"

namespace gengrasp {

ObjectViewModel build_object_view_model(SurfaceFeatures features,
                                        const ObjectViewModelParams& params) {
  if (features.empty()) throw InputError("object-view model", "the view has no surface features");
  ObjectViewModel model;
  const int nr = features.descriptor_dim();
  model.density = KernelDensity(nr);
  model.density.reserve(features.size());
  std::vector<float> r(nr);
  const double w = 1.0 / static_cast<double>(features.size());  // Eq. 8: equal weights
  for (std::size_t i = 0; i < features.size(); ++i) {
    features.descriptor_of(i, r.data());
    model.density.add(features.points[i].p, features.points[i].q, r.data(), w);
  }
  KernelBandwidth bw;
  bw.sigma_p = params.sigma_p;
  bw.kappa = params.kappa;
  bw.sigma_r = features.descriptor == DescriptorKind::kFpfh ? params.sigma_r_fpfh
                                                           : params.sigma_r_curvature;
  model.density.finalize(bw, params.cutoffs);
  model.features = std::move(features);
  return model;
}

ObjectViewModel build_object_view_model(const PointCloud& view, const FeatureParams& features,
                                        const ObjectViewModelParams& params) {
  return build_object_view_model(compute_features(view, features), params);
}

}  // namespace gengrasp
