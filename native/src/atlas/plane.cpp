#include "manifold_uv/atlas/plane.h"

#include "manifold_uv/error.h"
#include "square_chart.h"

namespace manifold_uv {

using detail::in_unit_square;

ChartShape PlaneAtlas::chart_shape(int c) const {
  require_chart(c);
  return ChartShape::square;
}

bool PlaneAtlas::in_chart(int c, const Eigen::Vector2d& st) const {
  require_chart(c);
  return in_unit_square(st);
}

ChartJet<3> PlaneAtlas::chart_to_canonical(int c, const Eigen::Vector2d& st) const {
  detail::require_in_chart(*this, c, st);
  ChartJet<3> out;
  out.value << st.x(), st.y(), 0.0;
  out.d << 1.0, 0.0, 0.0, 1.0, 0.0, 0.0;
  for (auto& dd : out.dd) dd.setZero();
  return out;
}

std::optional<CanonicalJet> PlaneAtlas::canonical_to_chart(int c, const Eigen::Vector3d& P) const {
  require_chart(c);
  const Eigen::Vector2d st(P.x(), P.y());
  if (!in_unit_square(st)) return std::nullopt;
  CanonicalJet out;
  out.value = st;
  out.d << 1.0, 0.0, 0.0, 0.0, 1.0, 0.0;
  for (auto& dd : out.dd) dd.setZero();
  return out;
}

int PlaneAtlas::partition_chart(const Eigen::Vector3d& P) const {
  if (!in_unit_square(Eigen::Vector2d(P.x(), P.y()))) {
    throw InputError("the point " + detail::describe(P) +
                     " is not on the plane manifold (expected 0 <= x, y <= 1)");
  }
  return 0;
}

bool PlaneAtlas::in_partition(int c, const Eigen::Vector2d& st) const { return in_chart(c, st); }

bool PlaneAtlas::adjacent(int i, int j) const {
  require_chart(i);
  require_chart(j);
  return false;
}

ChartJet<1> PlaneAtlas::proto_blend(int c, const Eigen::Vector2d&) const {
  require_chart(c);
  // The square's sides are the manifold's boundary: nothing to fade out towards.
  ChartJet<1> out;
  out.value(0) = 1.0;
  out.d.setZero();
  for (auto& dd : out.dd) dd.setZero();
  return out;
}

Eigen::Vector2d PlaneAtlas::triangle_point(int c, const std::array<Eigen::Vector2d, 3>& corners,
                                           const Eigen::Vector3d& bary) const {
  require_chart(c);
  return detail::planar_triangle_point(corners, bary);
}

Eigen::Vector3d PlaneAtlas::triangle_barycentric(int c,
                                                 const std::array<Eigen::Vector2d, 3>& corners,
                                                 const Eigen::Vector2d& st) const {
  require_chart(c);
  return detail::planar_barycentric(corners, st);
}

}  // namespace manifold_uv
