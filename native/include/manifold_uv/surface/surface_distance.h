#pragma once
/// \file §7.2's distance between two points of the embedded manifold, measured along the
/// straight line in parameter space that joins them: the length ∫₀¹ |J(st(τ)) Δst| dτ of its
/// image, i.e. the parameter length weighted by the area element (for a conformal chart
/// |J Δst| = √𝒜 |Δst|). When the two points share no chart the line is split at a waypoint of
/// an intermediate chart (the paper's "one intermediate chart"), choosing the shortest.
#include <vector>

#include "manifold_uv/surface/surface_sample.h"

namespace manifold_uv {

/// Length of the image of the parameter segment a → b in chart c (both inside it; charts are
/// convex, so the whole segment is). Cost: `nodes` surface jets (Gauss–Legendre, 2 ≤ nodes ≤ 5)
/// per piece, in pieces of at most 0.1 in parameter length.
double segment_length(const Embedding& surface, int c, const Eigen::Vector2d& a,
                      const Eigen::Vector2d& b, int nodes = 3);

class SurfaceDistance {
 public:
  /// Keeps a reference to `surface`. waypoints_per_side: the grid of candidate waypoints laid
  /// over each chart for pairs that share no chart. Cost: charts · waypoints_per_side² samples.
  explicit SurfaceDistance(const Embedding& surface, int waypoints_per_side = 5);

  /// The distance of the file comment. In a shared chart, the one where the parameter segment
  /// is shortest (one segment_length); otherwise the shortest path a → w → b over waypoints w
  /// that share a chart with both (two per waypoint). Infinity when no waypoint links them.
  double operator()(const SurfaceSample& a, const SurfaceSample& b) const;

  const Embedding& surface() const { return surface_; }

 private:
  /// Straight-segment length in the shared chart with the shortest parameter segment, or
  /// nothing when the samples share no chart.
  bool shared_chart_length(const SurfaceSample& a, const SurfaceSample& b, double& length) const;

  const Embedding& surface_;
  std::vector<SurfaceSample> waypoints_;
};

}  // namespace manifold_uv
