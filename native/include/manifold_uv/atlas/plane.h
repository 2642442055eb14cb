#pragma once
/// \file The plane atlas (§4.1): one chart, the unit square, whose canonical point is
/// (u, v, 0). Its partition is the whole chart; its proto-blend is 1 everywhere, so the blend
/// stays 1 up to the square's sides, which are the manifold's own boundary.
#include "manifold_uv/atlas/atlas.h"

namespace manifold_uv {

/// Chart 0: (s, t) ↦ (s, t, 0) on [0,1]². Triangles are planar in the chart.
/// Every method is O(1) and throws InputError for a chart index outside 0..0.
class PlaneAtlas final : public Atlas {
 public:
  ManifoldKind kind() const override { return ManifoldKind::plane; }
  int genus() const override { return 0; }
  int chart_count() const override { return 1; }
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
