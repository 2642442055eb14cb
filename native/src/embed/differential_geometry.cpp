#include "manifold_uv/embed/differential_geometry.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace manifold_uv {

SurfacePoint surface_point(const ChartJet<3>& E, int orientation) {
  SurfacePoint p;
  p.position = E.value;
  const Eigen::Vector3d Es = E.d.col(0), Et = E.d.col(1);
  const Eigen::Vector3d cross = Es.cross(Et);
  p.area_element = cross.norm();
  if (!(p.area_element > 0.0)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    p.normal = p.d1 = p.d2 = Eigen::Vector3d::Constant(nan);
    p.gaussian = p.mean = p.k1 = p.k2 = nan;
    return p;
  }
  p.normal = (orientation >= 0 ? 1.0 : -1.0) * cross / p.area_element;
  // First form (e, f, g) and the second with the sign that makes a sphere with outward
  // normals positive (l, m, n).
  const double e = Es.dot(Es), f = Es.dot(Et), g = Et.dot(Et);
  const double l = -p.normal.dot(E.dd[0]), m = -p.normal.dot(E.dd[1]), n = -p.normal.dot(E.dd[2]);
  const double det = e * g - f * f;
  p.gaussian = (l * n - m * m) / det;
  p.mean = (e * n + g * l - 2 * f * m) / (2 * det);
  const double root = std::sqrt(std::max(p.mean * p.mean - p.gaussian, 0.0));
  p.k1 = p.mean + root;
  p.k2 = p.mean - root;
  // (II − k1 I) v = 0: v is orthogonal to the longer row of the singular matrix.
  const double a = l - p.k1 * e, b = m - p.k1 * f, c = n - p.k1 * g;
  Eigen::Vector2d v =
      (a * a + b * b >= b * b + c * c) ? Eigen::Vector2d(-b, a) : Eigen::Vector2d(-c, b);
  const double scale = std::abs(l) + std::abs(m) + std::abs(n) + std::abs(p.k1) * (e + g);
  if (!(v.norm() > 1e-12 * scale)) v = {1.0, 0.0};  // umbilic: every direction is principal
  p.d1 = (v(0) * Es + v(1) * Et).normalized();
  p.d2 = p.normal.cross(p.d1);
  return p;
}

}  // namespace manifold_uv
