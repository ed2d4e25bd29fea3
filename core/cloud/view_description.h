// One view prepared and described (Sec. 4): the step learning applies to every demonstration view
// and planning to the test view, so that both see the object the same way.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/cloud/features.h"
#include "core/cloud/point_cloud.h"
#include "core/cloud/view_prep.h"

namespace gengrasp {

struct DescribedView {
  PreparedView prepared;     // the object's points, the table plane, statistics (view_prep.h)
  SurfaceFeatures features;  // of the object's points, seen from the cloud's viewpoint
};

// prepare_view (with `seed` for its sampling), then compute_features with `descriptor` (the
// model's variant) on `threads` workers (0: all), from the cloud's viewpoint.
DescribedView describe_view(const PointCloud& cloud, ViewPrepParams prep, FeatureParams features,
                            DescriptorKind descriptor, std::uint64_t seed, int threads);

// The fewest surface features a test view must yield to build query densities from it.
constexpr std::size_t kMinQueryFeatures = 50;

// Throws InputError naming the view when it has fewer than kMinQueryFeatures features.
void require_query_features(const SurfaceFeatures& features, const PointCloud& view);

}  // namespace gengrasp
