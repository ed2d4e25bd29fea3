#include "core/cloud/view_description.h"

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

}  // namespace gengrasp
