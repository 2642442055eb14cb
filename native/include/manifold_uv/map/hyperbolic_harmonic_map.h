#pragma once
/// \file The equivariant harmonic map of a closed surface of genus n >= 2 into the hyperbolic
/// plane (Colin de Verdière 1991; Aigerman & Lipman 2016 for the hyperbolic Tutte embedding):
/// the vertices' points p in the Poincaré disk minimise
///   E(p) = Σ_e w_e (cosh d(p_a, g_e(p_b)) − 1),
/// where edge e joins vertex a to the copy g_e(p_b) of its other end under the deck
/// transformation g_e fixed by a cut. E is strictly geodesically convex (the deck group is not
/// elementary), so it has one minimiser; there every vertex is a positive combination of the
/// directions to its neighbours (Σ w sinh d · direction = 0), the hyperbolic counterpart of
/// Tutte's convex combinations, so for positive weights the geodesic triangulation is an
/// embedding. Minimised by Newton steps on the hyperboloid, each vertex moved in its own
/// tangent frame (the Riemannian Hessian there is positive definite).
#include <functional>
#include <vector>

#include "manifold_uv/atlas/hyperbolic.h"

namespace manifold_uv {

/// One edge: the copy of vertex b next to vertex a is lift(p[b]); weight > 0. Give each edge
/// once (either direction).
struct LiftedEdge {
  int a = -1, b = -1;
  Lft lift;
  double weight = 0;
};

struct HyperbolicHarmonicOptions {
  /// Newton steps at most.
  int max_iterations = 60;
  /// Stop when half the Newton decrement g·H⁻¹g is below this times E.
  double tolerance = 1e-13;
  /// Optional: the deck transformation taking a point into a fundamental domain of the lifts'
  /// group (FundamentalPolygon::reduction). Given, every vertex that left the domain after a
  /// Newton step is moved back by it, the lifts of its edges are conjugated to match and
  /// snapped to the group element they approximate (snap_lift), so points and lifts stay short
  /// however far the cut's copies lie: a cut whose disk reaches many tiles away gives lifts
  /// with entries of 1e6 (turbine) or beyond the doubles (couplingdown), and applying a lift
  /// with entries a near the rim loses |a|² of the digits. Without it, points and lifts stay.
  std::function<Lft(Complex)> reduce;
};

struct HyperbolicHarmonicReport {
  int iterations = 0;
  double energy_start = 0, energy = 0;
  /// Half the last Newton decrement relative to E (the predicted gap to the minimum).
  double decrement = 0;
  bool converged = false;
  /// With `reduce`: the edges with their final lifts (the input edges' lifts conjugated by the
  /// moves), and per vertex the deck transformation it was moved by (p = moved(p without
  /// moves)) and how many vertex moves were made. Without: the input edges, identities, 0.
  std::vector<LiftedEdge> edges;
  std::vector<Lft> moved;
  int moves = 0;
};

/// The group element g approximates, as reduce(g(0))⁻¹ (g(0) is the centre of the tile g
/// takes the domain to, far from the tile's border), when that element takes 0 within 0.1 of
/// g(0); else g itself (too far out for g(0) to name its tile). O(reduce).
Lft snap_lift(const Lft& g, const std::function<Lft(Complex)>& reduce);

/// E for points p (#P Poincaré points) and the edges. O(#edges).
double hyperbolic_harmonic_energy(const std::vector<LiftedEdge>& edges,
                                  const std::vector<Complex>& p);

/// Moves p (#P Poincaré points, a start, e.g. a Tutte map) to the minimiser of E. InputError
/// for an edge naming a vertex out of range, a loop edge, a non-positive weight or a lift
/// that is not finite, and for a start point outside the open disk (or not finite). Cost per
/// step: one sparse Cholesky factorisation of 2·#P unknowns (the pattern analysed once), and
/// a backtracking line search in O(#edges); quadratic convergence near the minimum.
HyperbolicHarmonicReport hyperbolic_harmonic_map(const std::vector<LiftedEdge>& edges,
                                                 std::vector<Complex>& p,
                                                 const HyperbolicHarmonicOptions& options = {});

}  // namespace manifold_uv
