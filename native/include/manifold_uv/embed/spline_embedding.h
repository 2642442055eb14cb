#pragma once
/// \file The approximating chart embedding (§6, default): a tensor-product uniform cubic
/// B-spline over the samples' bounding square, fitted by least squares with a thin-plate
/// smoothness term, solved from sparse normal equations (CHOLMOD), plus hierarchical
/// refinement levels (Forsey–Bartels) where the map packs the samples densely: each level
/// halves the cell size and fits the residuals on the cells around the samples the levels
/// above miss, so the fit follows uneven parameter density down to the local sample spacing.
#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "manifold_uv/embed/chart_embedding.h"

namespace manifold_uv {

struct SplineOptions {
  /// Knot intervals per side; 0 picks round(sqrt(#n / samples_per_cell)) in [4, 160].
  int intervals = 0;
  double samples_per_cell = 3;
  /// Weight of the thin-plate energy ∫ E_ss² + 2 E_st² + E_tt², relative to the data term
  /// (both normalised by their mean diagonal entry). It only has to hold up cells without
  /// samples (capped holes, the corners of disk charts); larger values flatten the surface.
  /// The data term weighs each sample by its share of the chart area (ChartSamples::area), so
  /// that a region the map packs tightly does not outweigh the rest of the chart.
  double smoothness = 1e-5;
  /// Parameter corrections: the map's vertex coordinates jitter at the scale of an edge, so a
  /// coarse fit (coarse_samples_per_cell) comes first, the samples move to their foot points on
  /// it, and the fine fit is repeated `corrections` times. 0 fits the map's coordinates as
  /// they are (then E(α(v)) = v as closely as the resolution allows). The corrected fit is kept
  /// only when it bends less (thin-plate energy) than the plain one.
  int corrections = 1;
  double coarse_samples_per_cell = 80;
  /// Refinement: where a vertex, or the centroid of a flat triangle (ChartSamples::triangles),
  /// lies off the surface along its normal by more than tolerance × length, or anywhere more
  /// than slip_tolerance × length from E(st), levels of half the cell size are added over its
  /// neighbourhood, while the cells stay at least half the triangle's size (√(2·area)) and its
  /// longest side spans at most 64 of them (a vertex without triangles: half its spacing √area);
  /// at most `levels` levels. length is reference_length, or the samples' bounding diagonal
  /// when that is 0. tolerance 0 disables refinement. The slip bound is looser because the
  /// parameter corrections slide vertices along the surface on purpose; a chart whose
  /// corrected fit misses either bound is refined on top of the plain fit instead.
  double tolerance = 5e-3;
  double slip_tolerance = 5e-2;
  double reference_length = 0;
  int levels = 20;
  /// A flat triangle's centroid counts as missed only beyond both tolerances plus sagitta ×
  /// its longest edge (in R³): the gap between a facet and a smooth surface through its
  /// corners (≈ edge²·κ/8) is what a coarse smooth mesh wants, not a miss.
  double sagitta = 0.1;
  /// Points of the flat triangle join the base fit only for triangles wider than a cell and
  /// than flat_far × the chart's median sample spacing (√area): where the vertices leave
  /// cells without data, not on an evenly sampled chart. fit_spline places them linearly in
  /// the chart; fit_embedding places them through the atlas (ChartSamples::extra_*, where the
  /// evaluation puts those mesh points) and passes infinity here (no linear ones).
  double flat_far = 4;
  /// fit_embedding: uneven charts get the finer grid and the flat points at cell resolution
  /// (flat_points.h). Off, they keep the spline's own grid and only the flat points of
  /// triangles wider than flat_far × the median spacing (a coarse mesh's refined copy, whose
  /// fits coarse_embedding.h judges against the input's vertices).
  bool uneven_grid = true;
};

/// One refinement level: a cubic B-spline of `intervals` cells per side over the base square
/// whose control points are zero outside a sparse set. Stored per non-zero cell as its 4×4
/// control points, row t-major; beyond the square it vanishes within 3 cells.
struct SplineLevel {
  std::int64_t intervals = 0;
  std::unordered_map<std::int64_t, int> cell;  // (j+3)·(intervals+6) + i+3 → index into patch
  std::vector<std::array<Eigen::Vector3d, 16>> patch;
};

class SplineEmbedding : public ChartEmbedding {
 public:
  /// lo, hi  the square's corners; intervals  knot intervals per side (n ≥ 1);
  /// control  (n+3)² control points, row t-major (index j·(n+3) + i for B_i(s) B_j(t)).
  SplineEmbedding(Eigen::Vector2d lo, double side, int intervals,
                  std::vector<Eigen::Vector3d> control);
  /// Adds a refinement level of `intervals` cells per side (a multiple of intervals()) with
  /// sparse control points keyed j·(intervals+3) + i. Throws InputError for a level that does
  /// not refine the base grid or a key outside it.
  void add_level(std::int64_t intervals,
                 const std::vector<std::pair<std::int64_t, Eigen::Vector3d>>& control);
  /// Cost: 16 control points per call, plus one hash look-up per level (16 more control points
  /// on levels that cover st). Outside the square the border cells extrapolate.
  ChartJet<3> evaluate(const Eigen::Vector2d& st) const override;
  /// The 4 rows of 4 base control points evaluate(st) reads (levels not included).
  void prefetch(const Eigen::Vector2d& st) const override;
  int intervals() const { return n_; }
  double side() const { return h_ * n_; }
  const Eigen::Vector2d& origin() const { return lo_; }
  const std::vector<SplineLevel>& levels() const { return levels_; }

 private:
  Eigen::Vector2d lo_;
  double h_;
  int n_;
  std::vector<Eigen::Vector3d> control_;
  std::vector<SplineLevel> levels_;
};

/// The knot intervals per side the spline picks by itself for #n samples (SplineOptions::
/// intervals 0): round(√(n / samples_per_cell)) in [4, kMaxSplineIntervals].
constexpr int kMaxSplineIntervals = 160;
int spline_intervals(std::size_t samples, double samples_per_cell);

/// Least-squares fit of samples (#n ≥ 1) with the thin-plate term, then the refinement levels.
/// Cost: O(#n + N^1.5) with N = (intervals + 3)² unknowns (sparse LLᵀ), and per level
/// O(#n) plus a sparse solve over the control points around the samples it refines. Throws
/// InputError for no samples, non-finite ones, or arrays of mismatched sizes.
std::unique_ptr<SplineEmbedding> fit_spline(const ChartSamples& samples,
                                            const SplineOptions& options = {});

}  // namespace manifold_uv
