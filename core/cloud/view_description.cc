#include "core/cloud/view_description.h"

#include <string>

#include "core/common/error.h"

namespace gengrasp {

DescribedView describe_view(const PointCloud& cloud, ViewPrepParams prep, FeatureParams features,
                            DescriptorKind descriptor, std::uint64_t seed, int threads) {
  prep.seed = seed;
  features.descriptor = descriptor;
  features.threads = threads;
  DescribedView v;
  v.prepared = prepare_view(cloud, prep);
  v.features = compute_features(v.prepared.object, cloud.viewpoint(), features);
  return v;
}

void require_query_features(const SurfaceFeatures& features, const PointCloud& view) {
  if (features.size() < kMinQueryFeatures)
    throw InputError(view.name(), "only " + std::to_string(features.size()) +
                                      " surface features on the object: too few points to plan a grasp");
}

}  // namespace gengrasp
