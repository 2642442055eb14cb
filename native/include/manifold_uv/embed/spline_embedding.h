#pragma once
/// \file The approximating chart embedding (§6, default): a tensor-product uniform cubic
/// B-spline over the samples' bounding square, fitted by least squares with a thin-plate
/// smoothness term, solved from sparse normal equations (CHOLMOD).
#include <memory>

#include "manifold_uv/embed/chart_embedding.h"

namespace manifold_uv {

struct SplineOptions {
  /// Knot intervals per side; 0 picks round(sqrt(#n / samples_per_cell)) in [4, 160].
  int intervals = 0;
  double samples_per_cell = 3;
  /// Weight of the thin-plate energy ∫ E_ss² + 2 E_st² + E_tt², relative to the data term
  /// (both normalised by their mean diagonal entry). It only has to hold up cells without
  /// samples (capped holes, the corners of disk charts); larger values flatten the surface.
  double smoothness = 1e-5;
  /// Parameter corrections: the map's vertex coordinates jitter at the scale of an edge, so a
  /// coarse fit (coarse_samples_per_cell) comes first, the samples move to their foot points on
  /// it, and the fine fit is repeated `corrections` times. 0 fits the map's coordinates as
  /// they are (then E(α(v)) = v as closely as the resolution allows). The corrected fit is kept
  /// only when it bends less (thin-plate energy) than the plain one.
  int corrections = 1;
  double coarse_samples_per_cell = 80;
};

class SplineEmbedding : public ChartEmbedding {
 public:
  /// lo, hi  the square's corners; intervals  knot intervals per side (n ≥ 1);
  /// control  (n+3)² control points, row t-major (index j·(n+3) + i for B_i(s) B_j(t)).
  SplineEmbedding(Eigen::Vector2d lo, double side, int intervals,
                  std::vector<Eigen::Vector3d> control);
  /// Cost: 16 control points per call. Outside the square the border cells extrapolate.
  ChartJet<3> evaluate(const Eigen::Vector2d& st) const override;
  int intervals() const { return n_; }
  double side() const { return h_ * n_; }
  const Eigen::Vector2d& origin() const { return lo_; }

 private:
  Eigen::Vector2d lo_;
  double h_;
  int n_;
  std::vector<Eigen::Vector3d> control_;
};

/// Least-squares fit of samples (#n ≥ 1) with the thin-plate term. Cost: O(#n + N^1.5) with
/// N = (intervals + 3)² unknowns (sparse LDLᵀ). Throws InputError for no samples or
/// non-finite ones.
std::unique_ptr<SplineEmbedding> fit_spline(const ChartSamples& samples,
                                            const SplineOptions& options = {});

}  // namespace manifold_uv
