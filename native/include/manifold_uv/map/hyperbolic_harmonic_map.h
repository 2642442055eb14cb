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
};

struct HyperbolicHarmonicReport {
  int iterations = 0;
  double energy_start = 0, energy = 0;
  /// Half the last Newton decrement relative to E (the predicted gap to the minimum).
  double decrement = 0;
  bool converged = false;
};

/// E for points p (#P Poincaré points) and the edges. O(#edges).
double hyperbolic_harmonic_energy(const std::vector<LiftedEdge>& edges,
                                  const std::vector<Complex>& p);

/// Moves p (#P Poincaré points, a start, e.g. a Tutte map) to the minimiser of E. InputError
/// for an edge naming a vertex out of range, a loop edge or a non-positive weight. Cost per
/// step: one sparse Cholesky factorisation of 2·#P unknowns (the pattern analysed once), and
/// a backtracking line search in O(#edges); quadratic convergence near the minimum.
HyperbolicHarmonicReport hyperbolic_harmonic_map(const std::vector<LiftedEdge>& edges,
                                                 std::vector<Complex>& p,
                                                 const HyperbolicHarmonicOptions& options = {});

}  // namespace manifold_uv
