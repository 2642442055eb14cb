#pragma once
// Private: the periodic chart coordinate shared by the cylinder and the torus. A chart spans
// 2/3 of a period starting at `offset` (in periods); s ∈ [0, 1] across it.
#include <cmath>
#include <functional>

#include "manifold_uv/atlas/atlas.h"
#include "second_order.h"

namespace manifold_uv::detail {

/// The angle 2π(offset + 2s/3) of chart coordinate s.
template <typename T>
T periodic_angle(double offset, const T& s) {
  return (4.0 * M_PI / 3.0) * s + 2.0 * M_PI * offset;
}

/// The chart coordinate of the angle of (X, Y). The angle is measured from the chart's centre,
/// so the branch cut sits opposite it, in the third of the period the chart leaves out, and
/// s is smooth across the whole chart (no "mod 1" on the way).
template <int N>
Jet2<N> periodic_coordinate(double offset, const Jet2<N>& X, const Jet2<N>& Y) {
  const double centre = 2.0 * M_PI * (offset + 1.0 / 3.0);
  const double c = std::cos(centre), s = std::sin(centre);
  const Jet2<N> delta = atan2(c * Y - s * X, c * X + s * Y);
  return (3.0 / (4.0 * M_PI)) * delta + 0.5;
}

/// The partition chart of P for atlases whose partition is tested in chart coordinates: the
/// first chart that holds P with α_c(P) in its partition. Rounding on a partition edge can
/// leave no such chart; then the chart holding P whose `excess` (how far α_c(P) lies outside
/// ν_c) is least. Throws InputError when no chart holds P.
int partition_by_charts(const Atlas& atlas, const Eigen::Vector3d& P,
                        const std::function<double(const Eigen::Vector2d&)>& excess);

}  // namespace manifold_uv::detail
