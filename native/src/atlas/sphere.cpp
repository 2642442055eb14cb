#include "manifold_uv/atlas/sphere.h"

#include <Eigen/Geometry>
#include <cmath>

#include "manifold_uv/error.h"
#include "second_order.h"
#include "square_chart.h"

namespace manifold_uv {

using detail::Jet2;

namespace {

// Chart c's frame: P = cos θ cos φ e1 + sin θ cos φ e2 + sin φ e3 (eqs. 2–7). Odd charts are
// the even ones turned by π about e3; e2 is the centre: +y, −y, +x, −x, +z, −z.
struct Frame {
  Eigen::Vector3d e1, e2, e3;
};

const Frame& frame(int c) {
  static const Frame frames[6] = {
      {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()},
      {-Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()},
      {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()},
      {-Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()},
      {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()},
      {-Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()},
  };
  return frames[c];
}

constexpr double kLatitudeSpan = 3.0 * M_PI / 4.0;  // φ ∈ [−3π/8, 3π/8]

template <int N>
Jet2<N> dot(const Eigen::Vector3d& e, const std::array<Jet2<N>, 3>& x) {
  return e.x() * x[0] + e.y() * x[1] + e.z() * x[2];
}

// α_c of eqs. 8–9, extended to the whole sphere but the chart's anti-centre and poles. θ is
// measured from the centre (θ − π/2 = atan2(−a, b)), so its branch cut is behind the chart;
// φ = atan2(h, |(a, b)|) is homogeneous of degree 0, a smooth extension off the sphere.
template <int N>
std::array<Jet2<N>, 2> chart_coordinates(int c, const std::array<Jet2<N>, 3>& x) {
  const Frame& f = frame(c);
  const Jet2<N> a = dot(f.e1, x), b = dot(f.e2, x), h = dot(f.e3, x);
  const Jet2<N> theta = atan2((-1.0) * a, b);
  const Jet2<N> phi = atan2(h, sqrt(a * a + b * b));
  return {(1.0 / M_PI) * theta + 0.5, (1.0 / kLatitudeSpan) * phi + 0.5};
}

Eigen::Vector2d chart_value(int c, const Eigen::Vector3d& P) {
  const std::array<Jet2<0>, 3> x = {Jet2<0>::constant(P.x()), Jet2<0>::constant(P.y()),
                                    Jet2<0>::constant(P.z())};
  const auto st = chart_coordinates<0>(c, x);
  return Eigen::Vector2d(st[0].v, st[1].v);
}

Eigen::Vector3d canonical_value(int c, const Eigen::Vector2d& st) {
  const double theta = M_PI * st.x(), phi = kLatitudeSpan * (st.y() - 0.5);
  const Frame& f = frame(c);
  return std::cos(theta) * std::cos(phi) * f.e1 + std::sin(theta) * std::cos(phi) * f.e2 +
         std::sin(phi) * f.e3;
}

std::array<Eigen::Vector3d, 3> corner_points(const Atlas& atlas, int c,
                                             const std::array<Eigen::Vector2d, 3>& corners) {
  for (const auto& corner : corners) detail::require_in_chart(atlas, c, corner);
  return {canonical_value(c, corners[0]), canonical_value(c, corners[1]),
          canonical_value(c, corners[2])};
}

}  // namespace

ChartShape SphereAtlas::chart_shape(int c) const {
  require_chart(c);
  return ChartShape::square;
}

bool SphereAtlas::in_chart(int c, const Eigen::Vector2d& st) const {
  require_chart(c);
  return detail::in_unit_square(st);
}

ChartJet<3> SphereAtlas::chart_to_canonical(int c, const Eigen::Vector2d& st) const {
  detail::require_in_chart(*this, c, st);
  const Jet2<2> theta = M_PI * Jet2<2>::variable(0, st.x());
  const Jet2<2> phi = kLatitudeSpan * Jet2<2>::variable(1, st.y()) + (-kLatitudeSpan / 2.0);
  const Jet2<2> a = cos(theta) * cos(phi), b = sin(theta) * cos(phi), h = sin(phi);
  const Frame& f = frame(c);
  std::array<Jet2<2>, 3> p;
  for (int k = 0; k < 3; ++k) p[k] = f.e1(k) * a + f.e2(k) * b + f.e3(k) * h;
  return detail::to_chart_jet(p[0], p[1], p[2]);
}

std::optional<CanonicalJet> SphereAtlas::canonical_to_chart(int c, const Eigen::Vector3d& P) const {
  require_chart(c);
  if (!P.allFinite()) return std::nullopt;
  // Cheap rejection first: the chart holds only the closed hemisphere around its centre.
  if (frame(c).e2.dot(P) < 0.0) return std::nullopt;
  const auto st = chart_coordinates<3>(c, detail::ambient_variables(P));
  const CanonicalJet out = detail::to_canonical_jet(st[0], st[1]);
  if (!detail::in_unit_square(out.value)) return std::nullopt;
  return out;
}

int SphereAtlas::partition_chart(const Eigen::Vector3d& P) const {
  if (!P.allFinite() || P.isZero(0.0)) {
    throw InputError("the point " + detail::describe(P) +
                     " has no direction on the sphere (expected finite and non-zero)");
  }
  // The cube face of the largest coordinate; axes in chart order (y, x, z) and a strict
  // comparison, so ties go to the lower chart.
  constexpr int axes[3] = {1, 0, 2};
  int best = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::abs(P(axes[k])) > std::abs(P(axes[best]))) best = k;
  }
  return 2 * best + (P(axes[best]) < 0.0 ? 1 : 0);
}

bool SphereAtlas::in_partition(int c, const Eigen::Vector2d& st) const {
  return in_chart(c, st) && partition_chart(canonical_value(c, st)) == c;
}

bool SphereAtlas::adjacent(int i, int j) const {
  require_chart(i);
  require_chart(j);
  return i / 2 != j / 2;
}

ChartJet<1> SphereAtlas::proto_blend(int c, const Eigen::Vector2d& st) const {
  require_chart(c);
  return detail::tensor_bump(st);
}

Eigen::Vector2d SphereAtlas::triangle_point(int c, const std::array<Eigen::Vector2d, 3>& corners,
                                            const Eigen::Vector3d& bary) const {
  const auto p = corner_points(*this, c, corners);
  const Eigen::Vector3d flat = bary(0) * p[0] + bary(1) * p[1] + bary(2) * p[2];
  if (!(flat.norm() > 0.0)) {
    throw InputError(
        "the barycentric point of the Gnomonic triangle is the sphere's centre: "
        "it has no projection");
  }
  // The point may leave the chart (its latitude band is not geodesically convex); the
  // extended chart coordinates still name it.
  return chart_value(c, flat.normalized());
}

Eigen::Vector3d SphereAtlas::triangle_barycentric(int c,
                                                  const std::array<Eigen::Vector2d, 3>& corners,
                                                  const Eigen::Vector2d& st) const {
  const auto p = corner_points(*this, c, corners);
  // Edge vectors rather than a 3 × 3 solve with the corners as columns: for a small triangle
  // those columns are nearly equal, and the error would grow with 1 / size² instead of 1 / size.
  const Eigen::Vector3d e1 = p[1] - p[0], e2 = p[2] - p[0], n = e1.cross(e2);
  const double height = n.dot(p[0]);  // |n| times the plane's distance from the centre
  if (!(std::abs(height) > 1e-14 * e1.norm() * e2.norm())) {
    throw InputError("the Gnomonic triangle " + detail::describe(corners[0]) + ", " +
                     detail::describe(corners[1]) + ", " + detail::describe(corners[2]) +
                     " in chart " + std::to_string(c) +
                     " is degenerate: its plane passes through the sphere's centre");
  }
  const Eigen::Vector3d P = canonical_value(c, st);
  const double along = n.dot(P);
  // The ray through P meets the triangle's plane only on the side the plane faces.
  if (!(along / height > 0.0)) return Eigen::Vector3d::Constant(std::nan(""));
  const Eigen::Vector3d r = P * (height / along) - p[0];
  const double b1 = r.cross(e2).dot(n) / n.squaredNorm();
  const double b2 = e1.cross(r).dot(n) / n.squaredNorm();
  return Eigen::Vector3d(1.0 - b1 - b2, b1, b2);
}

}  // namespace manifold_uv
