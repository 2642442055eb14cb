#pragma once
/// \file The canonical domain of the n-holed torus (§4.5): the regular hyperbolic 4n-gon in the
/// Poincaré disk whose 4n interior angles sum to 2π, and its side pairings. Edge i is the arc
/// of the circle orthogonal to the unit circle centred at h e^{iiω}, ω = 2π/4n, between corner
/// i-1 and corner i; corner i sits at Ω e^{i(i+½)ω}. Edges 4k <-> 4k+2 and 4k+1 <-> 4k+3 are
/// glued (handle k, word a_k b_k a_k⁻¹ b_k⁻¹), which makes the quotient an orientable surface of
/// genus n whose 4n corners are one point.
#include <vector>

#include "manifold_uv/atlas/hyperbolic.h"

namespace manifold_uv {

class FundamentalPolygon {
 public:
  /// genus >= 2, else InputError.
  explicit FundamentalPolygon(int genus);

  int genus() const { return genus_; }
  /// 4n.
  int edge_count() const { return 4 * genus_; }
  /// ω = 2π / 4n, the angle between consecutive edge midpoints.
  double omega() const { return omega_; }
  /// Distance h from the disk centre to an edge circle's centre (eq. 31).
  double edge_circle_distance() const { return h_; }
  /// Radius r = √(h² − 1) of an edge circle (eq. 32).
  double edge_circle_radius() const { return r_; }
  /// γ = h − r, the Euclidean distance from the centre to an edge midpoint (eq. 34).
  double inradius() const { return gamma_; }
  /// Ω = tanh(ρ/2), cosh ρ = cot²(π/4n): the Euclidean distance to a corner (eq. 33).
  double circumradius() const { return big_omega_; }

  /// The partner edge: 4k <-> 4k+2, 4k+1 <-> 4k+3.
  int partner(int edge) const { return edge ^ 2; }
  /// Centre of edge circle i, h e^{iiω}.
  Complex edge_circle_centre(int edge) const;
  /// Midpoint γ e^{iiω} of edge i.
  Complex edge_midpoint(int edge) const;
  /// Corner i, Ω e^{i(i+½)ω}, the end of edge i and the start of edge i+1 (counter-clockwise).
  Complex corner(int i) const;
  /// Interior angle at corner i, measured from the two edge circles (2π/4n for this polygon).
  double interior_angle(int i) const;

  /// The side pairing g_i: the orientation-preserving isometry that maps the polygon onto its
  /// neighbour across edge i and edge partner(i) onto edge i (start onto end). g_i⁻¹ =
  /// g_{partner(i)}: a point leaving through edge i re-enters through edge partner(i).
  const Lft& pairing(int edge) const { return pairings_[edge]; }

  /// The corners in the order they meet around the glued vertex: corner i is followed by the
  /// corner that the pairing of edge i+1 sends corner i to, derived from the pairings (for
  /// n = 2: 0, 3, 6, 5, 4, 7, 2, 1). Length 4n; O(n²).
  std::vector<int> corner_cycle() const;

  /// Whether z lies in the closed polygon, with a relative tolerance on the edge circles.
  bool contains(Complex z, double tolerance = 1e-12) const;

  /// The deck transformation g (a product of side pairings) with g(z) inside the polygon, so
  /// g(z) is z's representative; z is any point of the open disk (which the polygon's copies
  /// tile). Each step applies the pairing of the most violated edge, which strictly lowers the
  /// distance to the centre (the polygon is the Dirichlet domain of its centre), so the loop
  /// ends; O(steps · n), steps grow with the hyperbolic distance of z from the centre. Throws
  /// InputError when |z| >= 1 or z is not finite.
  Lft reduction(Complex z) const;

  /// The deck transformation (a product of side pairings) that g approximates: the one taking
  /// the centre to the copy of the polygon holding g(0). A long product of pairings whose
  /// partial products reach far copies (matrix entries |a| ≫ 1) carries round-off of
  /// eps·|a|² in its entries, although the element itself may be near; rebuilt by the
  /// reduction, a near element carries only eps·|g|. Exact whenever g(0) lies within about
  /// the inradius of a true copy's centre (|a| up to ~10⁶ in double). Throws InputError when
  /// g(0) is not inside the disk. O(reduction steps · n).
  Lft group_element(const Lft& g) const;

  /// Hyperbolic area 4π(n − 1) (Gauss–Bonnet: (4n − 2)π minus the angle sum 2π).
  double area() const;

 private:
  int genus_;
  double omega_, h_, r_, gamma_, big_omega_;
  std::vector<Lft> pairings_;
  std::vector<Complex> circle_centres_;
};

}  // namespace manifold_uv
