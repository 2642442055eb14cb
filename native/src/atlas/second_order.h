#pragma once
// Private: second-order forward differentiation for the chart maps. A chart map is a short
// formula (sin, cos, atan2, sqrt); carrying value, gradient and Hessian through it gives
// exact first and second derivatives without deriving each chart by hand.
#include <Eigen/Core>
#include <cmath>

#include "manifold_uv/atlas/atlas.h"

namespace manifold_uv::detail {

/// A scalar with its gradient and Hessian with respect to N inputs.
template <int N>
struct Jet2 {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  double v = 0.0;
  Vec g = Vec::Zero();
  Mat h = Mat::Zero();

  static Jet2 constant(double value) {
    Jet2 r;
    r.v = value;
    return r;
  }
  /// The k-th input variable with value `value`.
  static Jet2 variable(int k, double value) {
    Jet2 r;
    r.v = value;
    r.g(k) = 1.0;
    return r;
  }
};

// A smooth function of one jet, from its value and first two derivatives at x.v.
template <int N>
Jet2<N> apply(const Jet2<N>& x, double f, double df, double ddf) {
  Jet2<N> r;
  r.v = f;
  r.g = df * x.g;
  r.h = df * x.h + ddf * x.g * x.g.transpose();
  return r;
}

template <int N>
Jet2<N> operator+(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> r;
  r.v = a.v + b.v;
  r.g = a.g + b.g;
  r.h = a.h + b.h;
  return r;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> r;
  r.v = a.v - b.v;
  r.g = a.g - b.g;
  r.h = a.h - b.h;
  return r;
}
template <int N>
Jet2<N> operator*(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> r;
  r.v = a.v * b.v;
  r.g = a.g * b.v + b.g * a.v;
  r.h = a.h * b.v + b.h * a.v + a.g * b.g.transpose() + b.g * a.g.transpose();
  return r;
}
template <int N>
Jet2<N> operator+(const Jet2<N>& a, double b) {
  Jet2<N> r = a;
  r.v += b;
  return r;
}
template <int N>
Jet2<N> operator*(double a, const Jet2<N>& b) {
  Jet2<N> r;
  r.v = a * b.v;
  r.g = a * b.g;
  r.h = a * b.h;
  return r;
}

template <int N>
Jet2<N> inverse(const Jet2<N>& x) {
  const double r = 1.0 / x.v;
  return apply(x, r, -r * r, 2.0 * r * r * r);
}
template <int N>
Jet2<N> operator/(const Jet2<N>& a, const Jet2<N>& b) {
  return a * inverse(b);
}

template <int N>
Jet2<N> sin(const Jet2<N>& x) {
  const double s = std::sin(x.v), c = std::cos(x.v);
  return apply(x, s, c, -s);
}
template <int N>
Jet2<N> cos(const Jet2<N>& x) {
  const double s = std::sin(x.v), c = std::cos(x.v);
  return apply(x, c, -s, -c);
}
template <int N>
Jet2<N> sqrt(const Jet2<N>& x) {
  const double r = std::sqrt(x.v);
  return apply(x, r, 0.5 / r, -0.25 / (r * x.v));
}

/// atan2(y, x) with the derivatives of the angle of (x, y); undefined at the origin only.
template <int N>
Jet2<N> atan2(const Jet2<N>& y, const Jet2<N>& x) {
  const double q = x.v * x.v + y.v * y.v;
  const double fy = x.v / q, fx = -y.v / q;
  const double fyy = -2.0 * x.v * y.v / (q * q), fxx = -fyy;
  const double fxy = (y.v * y.v - x.v * x.v) / (q * q);
  Jet2<N> r;
  r.v = std::atan2(y.v, x.v);
  r.g = fy * y.g + fx * x.g;
  r.h = fy * y.h + fx * x.h + fyy * y.g * y.g.transpose() + fxx * x.g * x.g.transpose() +
        fxy * (y.g * x.g.transpose() + x.g * y.g.transpose());
  return r;
}

/// A map (s, t) -> R^3 given as three jets in two variables, as a ChartJet<3>.
inline ChartJet<3> to_chart_jet(const Jet2<2>& x, const Jet2<2>& y, const Jet2<2>& z) {
  ChartJet<3> out;
  const Jet2<2>* parts[3] = {&x, &y, &z};
  for (int k = 0; k < 3; ++k) {
    out.value(k) = parts[k]->v;
    out.d.row(k) = parts[k]->g.transpose();
    out.dd[0](k) = parts[k]->h(0, 0);
    out.dd[1](k) = parts[k]->h(0, 1);
    out.dd[2](k) = parts[k]->h(1, 1);
  }
  return out;
}

/// A map R^3 -> (s, t) given as two jets in three variables, as a CanonicalJet.
inline CanonicalJet to_canonical_jet(const Jet2<3>& s, const Jet2<3>& t) {
  CanonicalJet out;
  out.value = Eigen::Vector2d(s.v, t.v);
  out.d.row(0) = s.g.transpose();
  out.d.row(1) = t.g.transpose();
  out.dd[0] = s.h;
  out.dd[1] = t.h;
  return out;
}

/// The three ambient coordinates of P as jets.
inline std::array<Jet2<3>, 3> ambient_variables(const Eigen::Vector3d& P) {
  return {Jet2<3>::variable(0, P.x()), Jet2<3>::variable(1, P.y()), Jet2<3>::variable(2, P.z())};
}

}  // namespace manifold_uv::detail
