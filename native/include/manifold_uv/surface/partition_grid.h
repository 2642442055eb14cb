#pragma once
/// \file The n-ary partition of §7.3 (Fig. 9): squares marked out in the domain of every chart,
/// kept where their centre lies in the chart's partition region. Since the partition regions
/// tile the manifold, the cells cover the surface once. The §7 algorithms start from them and
/// the tests use them as dense surface samples.
#include <vector>

#include "manifold_uv/surface/surface_sample.h"

namespace manifold_uv {

struct PartitionCell {
  SurfaceSample centre;
  /// Area of the cell on the surface: 𝒜(centre) · (cell side)², in the cell's own chart.
  double area = 0;
  /// The cell's side in parameter space, and half its longer diagonal on the surface
  /// (|E_s ± E_t| · side / 2 at the centre): cells whose centres are further apart than the sum
  /// of their radii do not touch.
  double side = 0, radius = 0;
};

/// Cells of an n × n grid over each chart's bounding square [0,1]² (the plane, sphere, torus,
/// cylinder charts) or [−½,½]² (n-holed torus charts), in chart order then row order.
/// Throws InputError unless n ≥ 1. Cost: n² · charts partition tests, one sample per cell.
std::vector<PartitionCell> partition_grid(const Embedding& surface, int n);

/// §7.3's adaptive n-ary partition: each chart's bounding square is cut into branching ×
/// branching squares, and so on, until a square's surface area (𝒜 at its centre · side²) is
/// at most max_area, so that cells are small on the surface rather than in parameter space
/// (and at most max_depth levels deep). Leaves are kept where their centre lies in the chart's
/// partition region; in chart order, then depth-first in row order. Throws InputError unless
/// max_area > 0, branching ≥ 2 and 1 ≤ max_depth ≤ 16. Cost: one surface jet per square
/// visited, about (4/3) · surface area / max_area · (charts' overlap) of them.
std::vector<PartitionCell> partition_cells(const Embedding& surface, double max_area,
                                           int branching = 2, int max_depth = 12);

/// The grid resolution n for which the longest cell side on the surface is at most `side`
/// (read from the largest |E_s|, |E_t| over a 9 × 9 probe of each chart), at most max_n.
/// Throws InputError unless side > 0.
int partition_resolution(const Embedding& surface, double side, int max_n = 400);

}  // namespace manifold_uv
