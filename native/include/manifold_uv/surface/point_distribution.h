#pragma once
/// \file §7.2: points spread over the embedded manifold with spacing d: every surface point
/// within about d of a sample, no two samples closer than about d, distances measured by
/// SurfaceDistance. Seeded greedily from the partition grid, then the paper's loop: push
/// neighbours apart, and every n-th iteration add points in angular gaps and delete one of
/// each too-close pair.
#include <vector>

#include "manifold_uv/surface/surface_sample.h"

namespace manifold_uv {

struct PointOptions {
  /// d, in the embedding's length units (> 0).
  double spacing = 0;
  /// Creation and deletion only every n-th iteration (the paper: "n is around ten"; fewer
  /// lets just-created points be deleted again).
  int add_delete_every = 10;
  int max_iterations = 60;
  /// Neighbours are the points within this many spacings (the paper's d', twice d).
  double neighbourhood = 2.0;
  /// A gap: two angularly adjacent neighbours more than this apart, radians (the paper's 3π/4).
  double gap_angle = 2.356194490192345;
  /// Pairs closer than push · d push each other apart by half their shortfall, times step.
  double push = 1.1, step = 0.5;
  /// Pairs closer than too_close · d lose one point on the next deletion iteration.
  double too_close = 0.8;
};

struct PointDistribution {
  std::vector<SurfaceSample> points;
  int iterations = 0, added = 0, deleted = 0;
  /// The smallest distance between two points, relative to the spacing.
  double closest = 0;
};

/// Throws InputError for a spacing that is not positive, add_delete_every < 1, or
/// max_iterations < 0. Cost per iteration: #points · (neighbours) surface distances
/// (3 surface jets each) and one jet per moved point.
PointDistribution distribute_points(const Embedding& surface, const PointOptions& options);

}  // namespace manifold_uv
