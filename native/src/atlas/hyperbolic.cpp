#include "manifold_uv/atlas/hyperbolic.h"

#include <algorithm>
#include <cmath>

namespace manifold_uv {

Lft Lft::scale(Complex p) { return {p, 0.0, 0.0, 1.0}; }

Lft Lft::translation(double p) { return {1.0, p, p, 1.0}; }

Lft Lft::rotation(double angle) { return scale(std::polar(1.0, angle)); }

Complex Lft::derivative(Complex z) const {
  const Complex q = c * z + d;
  return (a * d - b * c) / (q * q);
}

Complex Lft::second_derivative(Complex z) const {
  const Complex q = c * z + d;
  return -2.0 * c * (a * d - b * c) / (q * q * q);
}

Lft Lft::inverse() const { return {d, -b, -c, a}; }

Lft Lft::normalized() const {
  const Complex k = std::sqrt(a * d - b * c);
  return {a / k, b / k, c / k, d / k};
}

Lft operator*(const Lft& f, const Lft& g) {
  return Lft{f.a * g.a + f.b * g.c, f.a * g.b + f.b * g.d, f.c * g.a + f.d * g.c,
             f.c * g.b + f.d * g.d}
      .normalized();
}

double hyperbolic_distance(Complex z, Complex w) {
  return 2.0 * std::atanh(std::abs((z - w) / (1.0 - std::conj(w) * z)));
}

Complex geodesic_point(Complex a, Complex b, double t) {
  const Lft m = to_origin(a);
  const Complex e = m(b);
  const double r = std::abs(e);
  if (r == 0) return a;
  return m.inverse()(std::tanh(t * std::atanh(r)) * e / r);
}

Complex poincare_to_klein(Complex p) { return 2.0 * p / (1.0 + std::norm(p)); }

Complex klein_to_poincare(Complex k) {
  return k / (1.0 + std::sqrt(std::max(0.0, 1.0 - std::norm(k))));
}

}  // namespace manifold_uv
