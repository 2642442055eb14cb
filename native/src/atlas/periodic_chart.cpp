#include "periodic_chart.h"

#include <limits>

#include "manifold_uv/error.h"
#include "square_chart.h"

namespace manifold_uv::detail {

int partition_by_charts(const Atlas& atlas, const Eigen::Vector3d& P,
                        const std::function<double(const Eigen::Vector2d&)>& excess) {
  if (!P.allFinite()) {
    throw InputError("the point " + describe(P) + " has a coordinate that is not finite");
  }
  int nearest = -1;
  double least = std::numeric_limits<double>::infinity();
  for (int c = 0; c < atlas.chart_count(); ++c) {
    const std::optional<CanonicalJet> jet = atlas.canonical_to_chart(c, P);
    if (!jet) continue;
    if (atlas.in_partition(c, jet->value)) return c;
    const double e = excess(jet->value);
    if (e < least) {
      least = e;
      nearest = c;
    }
  }
  if (nearest < 0) {
    throw InputError("the point " + describe(P) + " is held by no chart of the " +
                     to_string(atlas.kind()) + " atlas: it is off the canonical surface");
  }
  return nearest;
}

}  // namespace manifold_uv::detail
