#include "manifold_uv/surface/partition_grid.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "manifold_uv/error.h"

namespace manifold_uv {

namespace {

double domain_low(const Atlas& atlas) { return atlas.kind() == ManifoldKind::n_torus ? -0.5 : 0.0; }

PartitionCell make_cell(const Embedding& surface, int c, const Eigen::Vector2d& st, double h) {
  PartitionCell cell;
  cell.centre = surface_sample(surface, {c, st});
  // The cell's area and extent in chart c, not in the sample's home chart.
  const ChartJet<3> jet = surface.jet(c, st);
  cell.area = jet.d.col(0).cross(jet.d.col(1)).norm() * h * h;
  cell.side = h;
  cell.radius =
      0.5 * h *
      std::max((jet.d.col(0) + jet.d.col(1)).norm(), (jet.d.col(0) - jet.d.col(1)).norm());
  return cell;
}

// Squares at least this many levels deep are dropped when none of their 3 × 3 probes lies in the
// partition region: a chart's partition region is far wider than an eighth of the chart.
constexpr int kProbeDepth = 3;

bool meets_partition(const Atlas& atlas, int c, const Eigen::Vector2d& corner, double h) {
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) {
      const Eigen::Vector2d st = corner + 0.5 * h * Eigen::Vector2d(i, j);
      if (atlas.in_chart(c, st) && atlas.in_partition(c, st)) return true;
    }
  return false;
}

struct Splitter {
  const Embedding& surface;
  double max_area;
  int branching, max_depth;
  std::vector<PartitionCell>& out;

  void visit(int c, const Eigen::Vector2d& corner, double h, int depth) const {
    const Atlas& atlas = surface.atlas();
    const Eigen::Vector2d st = corner + Eigen::Vector2d::Constant(h / 2);
    const int branching_depth =
        static_cast<int>(std::ceil(kProbeDepth * std::log(2.0) / std::log(branching)));
    if (depth >= branching_depth && !meets_partition(atlas, c, corner, h)) return;
    const bool centre_held = atlas.in_chart(c, st) && atlas.in_partition(c, st);
    bool split = depth < branching_depth;
    if (!split && depth < max_depth) {
      // Where the centre gives no area (outside the chart, or no fitted neighbourhood there)
      // part of the square may still lie in the partition: look closer, a few levels only.
      const bool look_closer = depth < branching_depth + kProbeDepth;
      if (!atlas.in_chart(c, st)) {
        split = look_closer;
      } else {
        try {
          const ChartJet<3> jet = surface.jet(c, st);
          split = jet.d.col(0).cross(jet.d.col(1)).norm() * h * h > max_area;
        } catch (const InputError&) {
          split = look_closer;
        }
      }
    }
    if (!split) {
      if (centre_held) out.push_back(make_cell(surface, c, st, h));
      return;
    }
    const double child = h / branching;
    for (int j = 0; j < branching; ++j)
      for (int i = 0; i < branching; ++i)
        visit(c, corner + child * Eigen::Vector2d(i, j), child, depth + 1);
  }
};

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
        cells.push_back(make_cell(surface, c, st, h));
      }
  return cells;
}

std::vector<PartitionCell> partition_cells(const Embedding& surface, double max_area, int branching,
                                           int max_depth) {
  if (!(max_area > 0))
    throw InputError("a partition cell's area bound must be positive, got " +
                     std::to_string(max_area));
  if (branching < 2)
    throw InputError("an n-ary partition splits a square into n x n with n >= 2, got " +
                     std::to_string(branching));
  if (max_depth < 1 || max_depth > 16)
    throw InputError("an n-ary partition's depth must lie in 1..16, got " +
                     std::to_string(max_depth));
  const Atlas& atlas = surface.atlas();
  const double lo = domain_low(atlas);
  std::vector<PartitionCell> cells;
  const Splitter splitter{surface, max_area, branching, max_depth, cells};
  for (int c = 0; c < atlas.chart_count(); ++c) splitter.visit(c, Eigen::Vector2d(lo, lo), 1.0, 0);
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
