#pragma once
/// \file §7.3: the surface divided into roughly circular regions of one requested radius,
/// greedily and iteratively, over the n-ary partition of the charts' partition regions (cells
/// under π d² / 10 in area, linked to their neighbours across chart borders). Grow a disk of
/// radius d/2 (a flood fill by surface distance), start the next one where it touches the
/// region grown so far, until every cell is claimed; then repeatedly grow disks from all
/// centres at once up to d/2, seed unclaimed pieces that are big enough, drop regions that are
/// too small, and move each centre to the middle of its region.
#include <vector>

#include "manifold_uv/surface/partition_grid.h"

namespace manifold_uv {

/// Where the first regions come from. spaced: cells in order, each a centre unless one lies
/// within d (one flood fill per cell). grown: §7.3's greedy step as the paper words it: a disk
/// of radius d/2 over the free cells, the next one started at a free cell touching the last
/// (re-centred a radius inside), until every cell is held; cheaper, and more even areas (cv
/// 0.18 against 0.33 on the canonical torus), but its leftover pieces survive the relaxation
/// as regions of about 0.65 of a disk (181 regions where spaced makes 140 of 0.84).
enum class RegionSeeding { spaced, grown };

struct RegionOptions {
  /// d: the requested region diameter (radius d/2), in the embedding's length units (> 0).
  double spacing = 0;
  int iterations = 10;
  /// Unclaimed pieces of at least new_fraction · π(d/2)² get a centre; regions below
  /// drop_fraction · π(d/2)² are dropped (0 ≤ drop < new).
  double new_fraction = 0.8, drop_fraction = 0.4;
  RegionSeeding seeding = RegionSeeding::spaced;
};

struct AreaRegions {
  std::vector<PartitionCell> cells;
  /// #cells region of each cell (every cell is in one), #regions centre cell and area.
  std::vector<int> cell_region;
  std::vector<int> centre;
  std::vector<double> area;
  /// Spread of the region areas: (max − min) / mean and the coefficient of variation.
  double area_spread = 0, area_cv = 0;
};

/// Throws InputError for options out of range. Cost: per iteration one multi-source Dijkstra
/// over the cells (≈ 8 surface distances per cell, computed once).
AreaRegions area_regions(const Embedding& surface, const RegionOptions& options);

/// The region of each 3-D point (its nearest cell centre), e.g. of mesh face centroids on the
/// surface. Cost: O(#points · cells within reach).
std::vector<int> region_of(const AreaRegions& regions, const std::vector<Eigen::Vector3d>& points);

}  // namespace manifold_uv
