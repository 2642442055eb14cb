#include "square_chart.h"

#include <cmath>
#include <sstream>

#include "manifold_uv/atlas/spline_bump.h"
#include "manifold_uv/error.h"

namespace manifold_uv::detail {

bool in_unit_square(const Eigen::Vector2d& st) {
  return st.x() >= 0.0 && st.x() <= 1.0 && st.y() >= 0.0 && st.y() <= 1.0;
}

std::string describe(const Eigen::Vector2d& st) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << st.x() << ", " << st.y() << ")";
  return out.str();
}

std::string describe(const Eigen::Vector3d& P) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << P.x() << ", " << P.y() << ", " << P.z() << ")";
  return out.str();
}

void require_in_chart(const Atlas& atlas, int c, const Eigen::Vector2d& st) {
  atlas.require_chart(c);
  if (!atlas.in_chart(c, st)) {
    throw InputError("the point " + describe(st) + " lies outside chart " + std::to_string(c) +
                     " of the " + to_string(atlas.kind()) + " atlas (expected the unit square)");
  }
}

ChartJet<1> tensor_bump(const Eigen::Vector2d& st) {
  const BumpJet bs = spline_bump(st.x()), bt = spline_bump(st.y());
  ChartJet<1> out;
  out.value(0) = bs.value * bt.value;
  out.d(0, 0) = bs.d * bt.value;
  out.d(0, 1) = bs.value * bt.d;
  out.dd[0](0) = bs.dd * bt.value;
  out.dd[1](0) = bs.d * bt.d;
  out.dd[2](0) = bs.value * bt.dd;
  return out;
}

ChartJet<1> bump_in_s(const Eigen::Vector2d& st) {
  const BumpJet bs = spline_bump(st.x());
  ChartJet<1> out;
  out.value(0) = bs.value;
  out.d << bs.d, 0.0;
  out.dd[0](0) = bs.dd;
  out.dd[1](0) = 0.0;
  out.dd[2](0) = 0.0;
  return out;
}

Eigen::Vector2d planar_triangle_point(const std::array<Eigen::Vector2d, 3>& corners,
                                      const Eigen::Vector3d& bary) {
  return bary(0) * corners[0] + bary(1) * corners[1] + bary(2) * corners[2];
}

Eigen::Vector3d planar_barycentric(const std::array<Eigen::Vector2d, 3>& corners,
                                   const Eigen::Vector2d& st) {
  const Eigen::Vector2d e1 = corners[1] - corners[0], e2 = corners[2] - corners[0];
  const double det = e1.x() * e2.y() - e1.y() * e2.x();
  // Relative to the edge lengths, so that tiny but well-shaped triangles still invert.
  if (!(std::abs(det) > 1e-14 * e1.norm() * e2.norm())) {
    throw InputError("the triangle " + describe(corners[0]) + ", " + describe(corners[1]) + ", " +
                     describe(corners[2]) + " is degenerate: its corners are collinear");
  }
  const Eigen::Vector2d r = st - corners[0];
  const double b1 = (r.x() * e2.y() - r.y() * e2.x()) / det;
  const double b2 = (e1.x() * r.y() - e1.y() * r.x()) / det;
  return Eigen::Vector3d(1.0 - b1 - b2, b1, b2);
}

}  // namespace manifold_uv::detail
