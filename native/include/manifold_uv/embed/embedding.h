#pragma once
/// \file The embedded manifold of §6, eq. 52: E(p) = Σ_c B_c(α_c(p)) E_c(α_c(p)), evaluated in
/// any one chart with its first and second derivatives (chain rule through the transitions and
/// the blend jets).
#include <memory>
#include <optional>
#include <vector>

#include "manifold_uv/embed/chart_embedding.h"
#include "manifold_uv/embed/differential_geometry.h"

namespace manifold_uv {

class Embedding {
 public:
  /// charts: one embedding per chart of the atlas (null for a chart without samples, which
  /// then takes no part in the blend). orientation as in surface_point().
  Embedding(std::shared_ptr<const Atlas> atlas, std::vector<std::unique_ptr<ChartEmbedding>> charts,
            int orientation);

  const Atlas& atlas() const { return *atlas_; }
  int orientation() const { return orientation_; }
  const ChartEmbedding* chart_embedding(int c) const { return charts_[c].get(); }

  /// E ∘ α_c⁻¹ and its derivatives in chart c's (s, t). Throws InputError unless chart c holds
  /// st, or when no fitted chart covers the point. Cost: one proto-blend and chart embedding
  /// per chart holding st; on the plane, cylinder and torus a few comparisons per chart that
  /// may hold st's quarter of chart c, elsewhere one transition per overlapping chart.
  ChartJet<3> jet(int c, const Eigen::Vector2d& st) const;
  /// surface_point(jet(c, st), orientation()); where chart c overlaps no other and its
  /// embedding offers a regular chart (ChartEmbedding::regular_jet), from that chart's jet,
  /// with area_element still in chart c's (s, t).
  SurfacePoint point(int c, const Eigen::Vector2d& st) const;

 private:
  std::shared_ptr<const Atlas> atlas_;
  std::vector<std::unique_ptr<ChartEmbedding>> charts_;
  std::vector<std::vector<int>> neighbours_;  // per chart: itself and the charts overlapping it
  // Plane, cylinder and torus: every transition is a translation by the period lattice (checked
  // by probing at construction), so that eq. 52 needs no trip through the canonical surface.
  // shifts_[4 c + q]: the translations that can take a point of quarter q of chart c's square
  // (q = [s ≥ 1/2] + 2 [t ≥ 1/2]) into another chart's square, in ascending chart order and,
  // per chart, in the order the probe met them (the first that holds the point is its
  // transition). Empty for the sphere and the n-holed torus.
  struct Shift {
    int chart;
    Eigen::Vector2d offset;
  };
  std::vector<std::vector<Shift>> shifts_;
  bool translations_ = false;
  int orientation_;

  ChartJet<3> translated_jet(int c, const Eigen::Vector2d& st) const;
  ChartJet<3> composed_jet(int c, const Eigen::Vector2d& st) const;
  std::optional<ChartJet<2>> chart_transition(int c, int k, const Eigen::Vector2d& st,
                                              const std::optional<ChartJet<3>>& canonical) const;
};

}  // namespace manifold_uv
