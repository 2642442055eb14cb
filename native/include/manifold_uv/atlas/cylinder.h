#pragma once
/// \file The cylinder atlas (§4.4, with the reading notes' corrections): the open tube of
/// radius 1 around the y axis, −½ ≤ y ≤ ½, points (cos θ, y, sin θ), covered by three charts
/// that each wrap 2/3 of the way around.
#include "manifold_uv/atlas/atlas.h"

namespace manifold_uv {

/// Chart c covers θ/2π ∈ [c/3, c/3 + 2/3] (mod 1) with s = 3/2 · ((θ/2π − c/3) mod 1) and
/// t = y + ½. Neighbouring charts differ by a translation of ±½ in s. Partition: ¼ ≤ s < ¾,
/// t free. Proto-blend b(s), independent of t, so it stays positive on the rims t = 0, 1 (the
/// manifold's own boundary). ∂s × ∂t points into the tube in every chart. Triangles are planar
/// in the chart.
/// Every method is O(1) and throws InputError for a chart index outside 0..2.
class CylinderAtlas final : public Atlas {
 public:
  ManifoldKind kind() const override { return ManifoldKind::cylinder; }
  int genus() const override { return 0; }
  int chart_count() const override { return 3; }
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
