#include "manifold_uv/atlas/cylinder.h"

#include <algorithm>
#include <cmath>

#include "manifold_uv/error.h"
#include "periodic_chart.h"
#include "second_order.h"
#include "square_chart.h"

namespace manifold_uv {

using detail::Jet2;

namespace {

double offset(int c) { return c / 3.0; }

}  // namespace

ChartShape CylinderAtlas::chart_shape(int c) const {
  require_chart(c);
  return ChartShape::square;
}

bool CylinderAtlas::in_chart(int c, const Eigen::Vector2d& st) const {
  require_chart(c);
  return detail::in_unit_square(st);
}

ChartJet<3> CylinderAtlas::chart_to_canonical(int c, const Eigen::Vector2d& st) const {
  detail::require_in_chart(*this, c, st);
  const Jet2<2> s = Jet2<2>::variable(0, st.x()), t = Jet2<2>::variable(1, st.y());
  const Jet2<2> theta = detail::periodic_angle(offset(c), s);
  return detail::to_chart_jet(cos(theta), t + (-0.5), sin(theta));
}

std::optional<CanonicalJet> CylinderAtlas::canonical_to_chart(int c,
                                                              const Eigen::Vector3d& P) const {
  require_chart(c);
  if (!P.allFinite() || (P.x() == 0.0 && P.z() == 0.0)) return std::nullopt;
  const auto x = detail::ambient_variables(P);
  const CanonicalJet out =
      detail::to_canonical_jet(detail::periodic_coordinate(offset(c), x[0], x[2]), x[1] + 0.5);
  if (!detail::in_unit_square(out.value)) return std::nullopt;
  return out;
}

int CylinderAtlas::partition_chart(const Eigen::Vector3d& P) const {
  return detail::partition_by_charts(
      *this, P, [](const Eigen::Vector2d& st) { return std::max(0.25 - st.x(), st.x() - 0.75); });
}

bool CylinderAtlas::in_partition(int c, const Eigen::Vector2d& st) const {
  return in_chart(c, st) && st.x() >= 0.25 && st.x() < 0.75;
}

bool CylinderAtlas::adjacent(int i, int j) const {
  require_chart(i);
  require_chart(j);
  return i != j;
}

ChartJet<1> CylinderAtlas::proto_blend(int c, const Eigen::Vector2d& st) const {
  require_chart(c);
  return detail::bump_in_s(st);
}

Eigen::Vector2d CylinderAtlas::triangle_point(int c, const std::array<Eigen::Vector2d, 3>& corners,
                                              const Eigen::Vector3d& bary) const {
  require_chart(c);
  return detail::planar_triangle_point(corners, bary);
}

Eigen::Vector3d CylinderAtlas::triangle_barycentric(int c,
                                                    const std::array<Eigen::Vector2d, 3>& corners,
                                                    const Eigen::Vector2d& st) const {
  require_chart(c);
  return detail::planar_barycentric(corners, st);
}

}  // namespace manifold_uv
