#pragma once
/// \file The sphere atlas (§4.2, eqs. 1–9 with the reading notes' corrections): six
/// latitude–longitude charts of the unit sphere centred on +y, −y, +x, −x, +z, −z.
#include "manifold_uv/atlas/atlas.h"

namespace manifold_uv {

/// Chart c maps (s, t) to cos θ cos φ e1 + sin θ cos φ e2 + sin φ e3 with θ = πs,
/// φ = 3π/4 · t − 3π/8 and a frame (e1, e2, e3) of signed axes; e2 is the chart's centre.
/// Each chart holds the closed hemisphere around its centre minus the two polar caps
/// |φ| > 3π/8. Opposite charts (0–1, 2–3, 4–5) do not overlap. Partition: the cube face of
/// the centre (largest coordinate in the centre's direction), ties going to the lower chart.
/// Proto-blend b(s) b(t). ∂s × ∂t points outward in every chart. Triangles are Gnomonic: the
/// flat triangle through the corners' canonical points, projected from the centre.
/// Every method is O(1) and throws InputError for a chart index outside 0..5.
class SphereAtlas final : public Atlas {
 public:
  ManifoldKind kind() const override { return ManifoldKind::sphere; }
  int genus() const override { return 0; }
  int chart_count() const override { return 6; }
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
