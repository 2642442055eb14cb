#pragma once
/// \file The torus atlas (§4.3, eqs. 14–22 with the reading notes' corrections): the torus
/// T(θ, φ) = ((3/2 + cos θ) cos φ, (3/2 + cos θ) sin φ, sin θ) covered by a 3 × 3 grid of
/// charts, each spanning 2/3 of both periods.
#include "manifold_uv/atlas/atlas.h"

namespace manifold_uv {

/// Chart c maps (s, t) to T(2π((c mod 3)/3 + 2s/3), 2π(⌊c/3⌋/3 + 2t/3)). Every chart
/// overlaps every other; transitions are translations by 0 or ±½ in each coordinate. Partition:
/// [¼, ¾)². Proto-blend b(s) b(t). ∂s × ∂t points into the tube in every chart. Triangles are
/// planar in the chart.
/// Every method is O(1) and throws InputError for a chart index outside 0..8.
class TorusAtlas final : public Atlas {
 public:
  ManifoldKind kind() const override { return ManifoldKind::torus; }
  int genus() const override { return 1; }
  int chart_count() const override { return 9; }
  ChartShape chart_shape(int c) const override;
  bool in_chart(int c, const Eigen::Vector2d& st) const override;
  ChartJet<3> chart_to_canonical(int c, const Eigen::Vector2d& st) const override;
  std::optional<CanonicalJet> canonical_to_chart(int c, const Eigen::Vector3d& P) const override;
  int partition_chart(const Eigen::Vector3d& P) const override;
  bool in_partition(int c, const Eigen::Vector2d& st) const override;
  bool adjacent(int i, int j) const override;
  ChartJet<1> proto_blend(int c, const Eigen::Vector2d& st) const override;
  Eigen::Vector2d triangle_point(int c, const std::array<Eigen::Vector2d, 3>& corners,
                                 const Eigen::Vector3d& bary) const override;
  Eigen::Vector3d triangle_barycentric(int c, const std::array<Eigen::Vector2d, 3>& corners,
                                       const Eigen::Vector2d& st) const override;
};

}  // namespace manifold_uv
