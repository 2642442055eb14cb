#pragma once
/// \file The interpolating chart embedding of §6.1: thin-plate radial basis functions with a
/// linear polynomial, eq. 54: E(s,t) = a0 + a1 s + a2 t + Σ_i w_i d_i² log d_i,
/// d_i = |c_i − (s,t)| / 2.
#include <memory>

#include "manifold_uv/embed/chart_embedding.h"

namespace manifold_uv {

/// The largest chart `rbf-exact` solves: (n+3)² doubles and O(n³) work, 3000 centres are
/// about 72 MB and a few seconds.
constexpr int kRbfExactMaxCentres = 3000;
/// The centres `rbf` keeps per chart (farthest-point sampling).
constexpr int kRbfReducedCentres = 800;

class RbfEmbedding : public ChartEmbedding {
 public:
  /// centres #m, weights #m (Σ w = 0, Σ w c = 0), polynomial a0, a1, a2.
  RbfEmbedding(std::vector<Eigen::Vector2d> centres, std::vector<Eigen::Vector3d> weights,
               std::array<Eigen::Vector3d, 3> polynomial);
  /// Cost: O(#m).
  ChartJet<3> evaluate(const Eigen::Vector2d& st) const override;
  int centre_count() const { return static_cast<int>(centres_.size()); }

 private:
  std::vector<Eigen::Vector2d> centres_;
  std::vector<Eigen::Vector3d> weights_;
  std::array<Eigen::Vector3d, 3> polynomial_;
};

/// Interpolation of every sample (eq. 54), a dense (n+3)² solve. Throws InputError above
/// kRbfExactMaxCentres samples, for fewer than 3 samples, or for coincident/collinear ones.
std::unique_ptr<RbfEmbedding> fit_rbf_exact(const ChartSamples& samples);

/// The scalable variant: at most `centres` centres chosen by farthest-point sampling in the
/// chart, the weights fitted by least squares over all samples (with Σ w = 0, Σ w c = 0).
/// With #n ≤ centres it is the exact interpolant. Cost: O(#n · m²) for m centres.
std::unique_ptr<RbfEmbedding> fit_rbf_reduced(const ChartSamples& samples,
                                              int centres = kRbfReducedCentres);

}  // namespace manifold_uv
