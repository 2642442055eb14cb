#pragma once
/// \file Poincaré-disk helpers for the n-holed torus (§4.5, §5.2): linear fractional
/// transforms (LFTs, eq. 28-29), hyperbolic distance and the Poincaré <-> Klein-Beltrami maps.
/// Points of the disk are complex numbers z = x + iy with |z| < 1.
#include <Eigen/Core>
#include <complex>

namespace manifold_uv {

using Complex = std::complex<double>;

/// The LFT z -> (a z + b) / (c z + d), the 2x2 complex matrix [a b; c d] of eq. 28. Composition
/// is the matrix product; an LFT is holomorphic, so a chart map built from LFTs has a conformal
/// Jacobian (the real form of f'(z)) and second derivatives from f''(z). O(1) everything.
struct Lft {
  Complex a{1.0}, b{0.0}, c{0.0}, d{1.0};

  /// Eq. 29's S(p): z -> p z (a rotation when |p| = 1, a scale when p is real).
  static Lft scale(Complex p);
  /// Eq. 29's T(p), p real in (-1, 1): z -> (z + p) / (p z + 1), the hyperbolic translation
  /// along the real axis taking 0 to p.
  static Lft translation(double p);
  /// S(e^{i angle}).
  static Lft rotation(double angle);

  Complex operator()(Complex z) const {
    // n / q as n·q̄ / |q|²: std::complex division guards against overflow at a large cost,
    // and |q| is bounded away from 0 and ∞ for the disk maps used here.
    const Complex n = a * z + b, q = c * z + d;
    return n * std::conj(q) / std::norm(q);
  }
  /// f'(z) = (ad - bc) / (cz + d)^2.
  Complex derivative(Complex z) const;
  /// f''(z) = -2c (ad - bc) / (cz + d)^3.
  Complex second_derivative(Complex z) const;
  /// The inverse map (the adjugate matrix).
  Lft inverse() const;
  /// Scales the matrix to determinant 1 (the map is unchanged), so long products stay tame.
  Lft normalized() const;
};

/// (f * g)(z) = f(g(z)).
Lft operator*(const Lft& f, const Lft& g);

/// Hyperbolic distance in the Poincaré disk (curvature -1): 2 artanh |(z - w) / (1 - conj(w) z)|.
double hyperbolic_distance(Complex z, Complex w);

/// The disk isometry taking a to 0 without rotation, z -> (z - a) / (1 - conj(a) z) (its
/// inverse is the boost taking 0 to a).
inline Lft to_origin(Complex a) { return {1.0, -a, -std::conj(a), 1.0}; }

/// The point at fraction t of the hyperbolic distance along the geodesic from a to b.
Complex geodesic_point(Complex a, Complex b, double t);

/// Poincaré -> Klein-Beltrami: K = 2P / (1 + |P|^2). Geodesics become straight chords.
Complex poincare_to_klein(Complex p);
/// Klein-Beltrami -> Poincaré: P = K / (1 + sqrt(1 - |K|^2)).
Complex klein_to_poincare(Complex k);

/// (x, y) <-> x + iy.
inline Eigen::Vector2d to_vector(Complex z) { return {z.real(), z.imag()}; }
inline Complex to_complex(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

}  // namespace manifold_uv
