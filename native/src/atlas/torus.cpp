#include "manifold_uv/atlas/torus.h"

#include <algorithm>
#include <cmath>

#include "manifold_uv/error.h"
#include "periodic_chart.h"
#include "second_order.h"
#include "square_chart.h"

namespace manifold_uv {

using detail::Jet2;

namespace {

constexpr double kMajor = 1.5;

// Chart c's offsets, in periods, along θ (the tube) and φ (around z).
double theta_offset(int c) { return (c % 3) / 3.0; }
double phi_offset(int c) { return (c / 3) / 3.0; }

}  // namespace

ChartShape TorusAtlas::chart_shape(int c) const {
  require_chart(c);
  return ChartShape::square;
}

bool TorusAtlas::in_chart(int c, const Eigen::Vector2d& st) const {
  require_chart(c);
  return detail::in_unit_square(st);
}

ChartJet<3> TorusAtlas::chart_to_canonical(int c, const Eigen::Vector2d& st) const {
  detail::require_in_chart(*this, c, st);
  const Jet2<2> s = Jet2<2>::variable(0, st.x()), t = Jet2<2>::variable(1, st.y());
  const Jet2<2> theta = detail::periodic_angle(theta_offset(c), s);
  const Jet2<2> phi = detail::periodic_angle(phi_offset(c), t);
  const Jet2<2> ring = cos(theta) + kMajor;
  return detail::to_chart_jet(ring * cos(phi), ring * sin(phi), sin(theta));
}

std::optional<CanonicalJet> TorusAtlas::canonical_to_chart(int c, const Eigen::Vector3d& P) const {
  require_chart(c);
  if (!P.allFinite() || (P.x() == 0.0 && P.y() == 0.0)) return std::nullopt;
  const auto x = detail::ambient_variables(P);
  // The tube's own angle θ is that of (ρ − 3/2, z), ρ the distance from the z axis.
  const Jet2<3> r = sqrt(x[0] * x[0] + x[1] * x[1]) + (-kMajor);
  const CanonicalJet out =
      detail::to_canonical_jet(detail::periodic_coordinate(theta_offset(c), r, x[2]),
                               detail::periodic_coordinate(phi_offset(c), x[0], x[1]));
  if (!detail::in_unit_square(out.value)) return std::nullopt;
  return out;
}

int TorusAtlas::partition_chart(const Eigen::Vector3d& P) const {
  return detail::partition_by_charts(*this, P, [](const Eigen::Vector2d& st) {
    return std::max({0.25 - st.x(), st.x() - 0.75, 0.25 - st.y(), st.y() - 0.75});
  });
}

bool TorusAtlas::in_partition(int c, const Eigen::Vector2d& st) const {
  return in_chart(c, st) && st.x() >= 0.25 && st.x() < 0.75 && st.y() >= 0.25 && st.y() < 0.75;
}

bool TorusAtlas::adjacent(int i, int j) const {
  require_chart(i);
  require_chart(j);
  return i != j;
}

ChartJet<1> TorusAtlas::proto_blend(int c, const Eigen::Vector2d& st) const {
  require_chart(c);
  return detail::tensor_bump(st);
}

Eigen::Vector2d TorusAtlas::triangle_point(int c, const std::array<Eigen::Vector2d, 3>& corners,
                                           const Eigen::Vector3d& bary) const {
  require_chart(c);
  return detail::planar_triangle_point(corners, bary);
}

Eigen::Vector3d TorusAtlas::triangle_barycentric(int c,
                                                 const std::array<Eigen::Vector2d, 3>& corners,
                                                 const Eigen::Vector2d& st) const {
  require_chart(c);
  return detail::planar_barycentric(corners, st);
}

}  // namespace manifold_uv
