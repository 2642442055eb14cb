#pragma once
/// \file §7.3: the surface divided into roughly circular regions of one requested radius,
/// greedily and iteratively, over the adaptive n-ary partition of the charts' partition regions
/// (cells far below π d² / 10 in area, each linked to the cells it touches, across chart borders
/// too). Grow a disk of radius d/2 (a flood fill over the cells, claiming them in the order of
/// their surface distance from the centre), start the next one where it touches the region
/// grown so far, until every cell is claimed; then repeatedly grow disks from all centres at
/// once up to d/2 until they bump, seed unclaimed pieces that are big enough, drop regions that
/// are too small, and move each centre to the middle of its region.
#include <vector>

#include "manifold_uv/surface/partition_grid.h"

namespace manifold_uv {

/// Where the first regions come from. grown: §7.3's greedy step as the paper words it: a disk
/// of radius d/2 over the free cells, the next one started at a free cell touching the last
/// (re-centred a radius inside), until every cell is held. spaced: cells in order, each a
/// centre unless one lies within d on the surface; rounder start, less even areas.
enum class RegionSeeding { grown, spaced };

struct RegionOptions {
  /// d: the requested region diameter (radius d/2), in the embedding's length units (> 0).
  double spacing = 0;
  /// Relaxation rounds (grow up to d/2, seed, drop, re-centre), then rounds that move each
  /// centre to the middle of its whole region (every cell to its nearest centre); both stop
  /// early once no centre moves.
  int iterations = 20, centroid_rounds = 5;
  /// Unclaimed pieces of at least new_fraction · π(d/2)² get a centre; regions below
  /// drop_fraction · π(d/2)² are dropped, the smallest first and never two neighbours in one
  /// round (0 ≤ drop < new). With 0.7 the count stays below 1.2 · area / π(d/2)² (0.6 lets
  /// squeezed leftovers of the greedy step live on: 79 regions on the unit sphere at d = 0.5,
  /// where that bound is 76.7).
  double new_fraction = 0.8, drop_fraction = 0.7;
  RegionSeeding seeding = RegionSeeding::grown;
  /// Partition cells hold at most π(d/2)² / cells_per_disk of area (≥ 2.5: the paper's bound
  /// π d² / 10), coarser only when the surface would need more than max_cells of them.
  double cells_per_disk = 40;
  int max_cells = 200000;
};

struct AreaRegions {
  std::vector<PartitionCell> cells;
  /// #cells region of each cell (every cell is in one), #regions centre cell and area.
  std::vector<int> cell_region;
  std::vector<int> centre;
  std::vector<double> area;
  /// #regions roundness: the surface distance from the centre to the farthest cell of the
  /// region over that to the nearest cell of another region (1 for a disk, 2/√3 for a regular
  /// hexagon; a region without neighbours counts 1).
  std::vector<double> roundness;
  /// Spread of the region areas: (max − min) / mean and the coefficient of variation; the
  /// median and 90th percentile of the roundness.
  double area_spread = 0, area_cv = 0, roundness_median = 0, roundness_p90 = 0;
};

/// Throws InputError for options out of range and for a diameter whose disk π(d/2)² is larger
/// than the surface. Cost: per round one flood fill over the cells, ≈ 1.5 surface distances
/// per cell; the links between touching cells once (a surface distance per link).
AreaRegions area_regions(const Embedding& surface, const RegionOptions& options);

/// The region of each 3-D point (its nearest cell centre), e.g. of mesh face centroids on the
/// surface. Cost: O(#points · cells within reach).
std::vector<int> region_of(const AreaRegions& regions, const std::vector<Eigen::Vector3d>& points);

/// The median and the 90th percentile (nearest rank) of `values`; 0 for none.
std::pair<double, double> median_and_p90(std::vector<double> values);

}  // namespace manifold_uv
