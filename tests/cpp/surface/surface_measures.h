#pragma once
// Independent measures of a point set on a surface, by brute force over dense partition cells.
#include <algorithm>
#include <limits>
#include <vector>

#include "manifold_uv/surface/partition_grid.h"
#include "manifold_uv/surface/surface_distance.h"

namespace manifold_uv::testing {

struct Spread {
  /// Largest distance from a dense surface sample to its nearest point, / d.
  double coverage = 0;
  /// Smallest distance between two points, / d.
  double closest = std::numeric_limits<double>::infinity();
};

inline Spread spread(const Embedding& surface, const std::vector<SurfaceSample>& points, double d) {
  const SurfaceDistance distance(surface);
  Spread s;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      if ((points[i].position - points[j].position).norm() < 2 * d)
        s.closest = std::min(s.closest, distance(points[i], points[j]) / d);
  for (const PartitionCell& cell : partition_grid(surface, partition_resolution(surface, d / 6))) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const SurfaceSample& p : points)
      if ((p.position - cell.centre.position).norm() < std::min(nearest, 3 * d))
        nearest = std::min(nearest, distance(cell.centre, p));
    s.coverage = std::max(s.coverage, nearest / d);
  }
  return s;
}

}  // namespace manifold_uv::testing
