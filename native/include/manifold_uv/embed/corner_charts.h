#pragma once
/// \file Corner charts of the plane's square (issue #6). The plane map puts four boundary
/// vertices on the square's corners; where the disk's boundary is smooth there (surface angle
/// α = π), the map is conformal-like and E(w) − E(corner) ~ (w − corner)², whose derivative
/// vanishes: no square chart of a smooth boundary is regular at its corners, and a fitting
/// error ε in the second derivatives becomes a curvature error of order ε / |w − corner|².
///
/// Each such corner gets a chart of its own, z = ζ^p with ζ = R_k (w − corner_k) (R_k turns the
/// square's quarter-plane into the first quadrant) and p = 2α/π (2 on a smooth boundary): the
/// power unfolds the corner's right angle to the surface angle α, is conformal away from the
/// corner and makes E a regular function of z. A spline is fitted to the samples near the
/// corner in the coordinates (Re z, 2 Im z) (the corner's half-disk in z then fills the
/// spline's square; a linear map, so still regular), and blended with the square chart's fit by a
/// partition of unity in w that gives the corner chart all the weight within inner_radius of the
/// corner. The charts live in the embedding only: the plane atlas, its UV layer and its transitions
/// are unchanged, and the composite is one chart embedding in the square's (s, t).
#include <array>
#include <memory>
#include <optional>

#include "manifold_uv/embed/chart_embedding.h"
#include "manifold_uv/embed/spline_embedding.h"
#include "manifold_uv/map/parameterization.h"

namespace manifold_uv {

/// The square's corner k: (0,0), (1,0), (1,1), (0,1), counter-clockwise.
Eigen::Vector2d square_corner(int k);

/// Radii (in square chart units, |w − corner|) of a corner chart (defaults measured on
/// the mapped paraboloid, plane_corner_test.cpp).
struct CornerChartOptions {
  /// The corner chart alone within this radius ...
  double inner_radius = 0.18;
  /// ... fading out (C² quintic in |w − corner|²) to no weight at this one ...
  double outer_radius = 0.36;
  /// ... and fitted to the samples within this one (beyond the blend, so that the fit's own
  /// border stays out of it).
  double fit_radius = 0.42;
  /// Only powers of at least 1 + this get a corner chart: at 1 (surface angle π/2, a flat
  /// square's corner) the square is regular; sharp corners (p < 1, often at the clamp) are
  /// left to the square too, whose fit did better there on CGAL's disks (poly2x²+y²: area
  /// 4.0 → 5.8 times the mesh's with corner charts at its p = 1/2 corners).
  double min_power_gap = 0.1;
  /// Fewer samples than this within fit_radius: no corner chart.
  int min_samples = 16;
  /// No corner chart where the corner's fit and the square's are farther apart than this (of
  /// the samples' bounding diagonal) at some sample of the blend ring: there the blend would
  /// mix two different parameterizations (measured: the mapped paraboloid 3–7e-3, uneven
  /// real maps up to 0.28).
  double max_ring_gap = 3e-2;
};

/// z(w) = (R_k (w − corner_k))^p with its first and second derivatives in w = (s, t), as a
/// real 2-vector jet (z is holomorphic in ζ). p > 0. At the corner itself the derivatives are
/// those of the limit (0 for p > 1, except ∂² = 2 for p = 2). Cost O(1).
ChartJet<2> corner_coordinate(int corner, double power, const Eigen::Vector2d& st);

/// Per corner k, p = 2α/π where α is the sum of the triangle angles (from `positions`) at the
/// vertex the map puts on corner k of chart 0, clamped to [1/2, 4] (as square_boundary.h clamps
/// its exponents, the reciprocals), 1 where no vertex sits there (within 1e-9).
/// map: a plane component's map. Cost O(#T).
std::array<double, 4> corner_powers(const ComponentMap& map,
                                    const std::vector<Eigen::Vector3d>& positions);

/// The square chart's embedding blended with the corner charts' embeddings.
class CorneredEmbedding final : public ChartEmbedding {
 public:
  /// square  the fit in (s, t) (not null); corner[k]  corner k's fit in (Re z, 2 Im z), or
  /// null for none; power[k]  its p. Throws InputError for a null square, radii out of order
  /// or above 1/2 (corner charts would overlap), or a corner chart with power ≤ 0.
  CorneredEmbedding(std::unique_ptr<ChartEmbedding> square,
                    std::array<std::unique_ptr<ChartEmbedding>, 4> corner,
                    std::array<double, 4> power, CornerChartOptions options);

  /// E and its derivatives in the square's (s, t): Σ b_k E_k(z_k(w)) + (1 − Σ b_k) E_square(w)
  /// by the chain rule. Singular (E_s = E_t = 0) exactly at a corner with p > 1. Cost: two
  /// spline evaluations in a blend ring, one elsewhere.
  ChartJet<3> evaluate(const Eigen::Vector2d& st) const override;
  /// Within inner_radius of a corner with a chart: E in that corner's fit coordinates
  /// (Re z, 2 Im z) and the determinant of their derivative in (s, t).
  std::optional<RegularJet> regular_jet(const Eigen::Vector2d& st) const override;

  const ChartEmbedding& square() const { return *square_; }
  /// Corner k's fit in its coordinates (Re z, 2 Im z), null when it has none.
  const ChartEmbedding* corner(int k) const { return corner_[k].get(); }
  double power(int k) const { return power_[k]; }
  const CornerChartOptions& options() const { return options_; }

 private:
  std::unique_ptr<ChartEmbedding> square_;
  std::array<std::unique_ptr<ChartEmbedding>, 4> corner_;
  std::array<double, 4> power_;
  CornerChartOptions options_;
};

/// Fits corner charts (splines in (Re z, 2 Im z), `spline`'s options) for the corners whose power
/// is at least 1 + min_power_gap, which have min_samples samples within fit_radius and whose
/// fit stays within max_ring_gap of the square's on the blend ring, and
/// returns `square` wrapped with them; `square` itself when no corner qualifies. samples: the
/// square chart's samples. Cost: one spline fit per corner on its samples.
std::unique_ptr<ChartEmbedding> fit_corner_charts(std::unique_ptr<ChartEmbedding> square,
                                                  const ChartSamples& samples,
                                                  const std::array<double, 4>& power,
                                                  const SplineOptions& spline = {},
                                                  const CornerChartOptions& options = {});

}  // namespace manifold_uv
