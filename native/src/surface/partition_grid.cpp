#include "manifold_uv/surface/partition_grid.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "manifold_uv/error.h"

namespace manifold_uv {

namespace {
double domain_low(const Atlas& atlas) { return atlas.kind() == ManifoldKind::n_torus ? -0.5 : 0.0; }
}  // namespace

std::vector<PartitionCell> partition_grid(const Embedding& surface, int n) {
  if (n < 1)
    throw InputError("a partition grid needs n >= 1 cells per chart side, got " +
                     std::to_string(n));
  const Atlas& atlas = surface.atlas();
  const double lo = domain_low(atlas), h = 1.0 / n;
  std::vector<PartitionCell> cells;
  for (int c = 0; c < atlas.chart_count(); ++c)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d st(lo + (i + 0.5) * h, lo + (j + 0.5) * h);
        if (!atlas.in_chart(c, st) || !atlas.in_partition(c, st)) continue;
        PartitionCell cell;
        cell.centre = surface_sample(surface, {c, st});
        // The cell's area in chart c, not in the sample's home chart.
        const ChartJet<3> jet = surface.jet(c, st);
        cell.area = jet.d.col(0).cross(jet.d.col(1)).norm() * h * h;
        cells.push_back(std::move(cell));
      }
  return cells;
}

int partition_resolution(const Embedding& surface, double side, int max_n) {
  if (!(side > 0))
    throw InputError("a partition cell side must be positive, got " + std::to_string(side));
  const Atlas& atlas = surface.atlas();
  const double lo = domain_low(atlas);
  double longest = 0;
  for (int c = 0; c < atlas.chart_count(); ++c)
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i < 9; ++i) {
        const Eigen::Vector2d st(lo + (i + 0.5) / 9, lo + (j + 0.5) / 9);
        if (!atlas.in_chart(c, st)) continue;
        try {
          const ChartJet<3> jet = surface.jet(c, st);
          longest = std::max({longest, jet.d.col(0).norm(), jet.d.col(1).norm()});
        } catch (const InputError&) {
        }
      }
  return std::clamp(static_cast<int>(std::ceil(longest / side)), 1, max_n);
}

}  // namespace manifold_uv
