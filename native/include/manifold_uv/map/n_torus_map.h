#pragma once
/// \file The map of a closed genus-n surface (n >= 2) onto the regular hyperbolic 4n-gon
/// (§4.5, §5.4.5) with a guarantee: the surface is cut along a canonical loop system
/// (canonical_schema.h), the disk's boundary goes onto the polygon in the Klein–Beltrami model,
/// where the polygon is convex (the base's copies on the corners, the sides by arc length,
/// each twin side the image of its partner under the side pairing), dividing edges are split,
/// and the interior is Floater's convex combination (Tutte's theorem: no fold). The result
/// goes to the Poincaré disk. Input triangles the loops cut through may still fold as
/// straight triangles, so the input vertices are then moved to the equivariant harmonic map of
/// the hyperbolic metric (the deck transformations fixed by the cut), an embedding at its
/// minimum; it replaces the Tutte map unless it folds more. Checks in the
/// universal cover: every triangle positive there, the hyperbolic areas summing to 4π(n − 1), twin
/// seam points agreeing under the pairings.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "manifold_uv/atlas/hyperbolic.h"
#include "manifold_uv/map/chart_fit_relax.h"
#include "manifold_uv/topology/canonical_schema.h"

namespace manifold_uv {

/// The area re-weighting after the harmonic map runs where some input triangle's hyperbolic
/// area is off its share (mesh area over the mesh's, times 4π(n − 1)) by more than this
/// factor (crowded maps: femur 5e21, elephant 5e6; at 20 it also re-weighted the generated
/// genus-2 slab, whose re-weighted map then put a corner on the other copy of a seam in
/// NTorusParameterize.Genus2EndToEnd, not understood yet), ...
constexpr double kNTorusAreaRelaxMinAreaMax = 1e4;
/// ... for this many rounds at most (one Newton solve each, from the last map), ...
constexpr int kNTorusAreaRelaxRounds = 20;
/// ... bounding |log| of one round's weight factor per edge, ...
constexpr double kNTorusAreaRelaxMaxLogStep = 4;
/// ... on surfaces of at most this many input triangles (a round costs a Newton solve).
constexpr int kNTorusAreaRelaxMaxTriangles = 50000;

/// The cut's lifts are taken as far (the relaxation is then solved on the refined surface
/// first, every vertex kept in the central polygon) when the two halves of some input edge
/// disagree by more than this, or a lift is not finite.
constexpr double kNTorusFarLiftError = 1e-9;

struct NTorusMap {
  /// The refined surface, its loops and the cut disk (after the dividing-edge splits).
  CanonicalSchema schema;
  CutDisk disk;
  /// #D Poincaré-disk position of every disk vertex (in the closed central polygon).
  std::vector<Complex> disk_position;
  /// #D the deck transformation taking a disk vertex's position to its vertex's canonical
  /// point (the position of the vertex's own copy): identity inside, a product of side
  /// pairings on the seams.
  std::vector<Lft> deck;
  /// #V' canonical point of every refined vertex, inside the central polygon.
  std::vector<Complex> vertex;
  /// #T per input triangle one connected copy of its corners in the Poincaré disk, corner 0
  /// at its canonical point.
  std::vector<std::array<Complex, 3>> corners;
  /// #T per input triangle the deck transformations carrying the canonical points of corners 1
  /// and 2 to their places in that copy: corners[t][k] = corner_lift[t][k − 1](vertex[v_k]).
  std::vector<std::array<Lft, 2>> corner_lift;
  /// Refined disk triangles not positive in the Klein model (0 is Tutte's guarantee) ...
  int refined_flipped = 0;
  /// ... input triangles not positive (Klein signed area of their connected copy, and its
  /// hyperbolic area, which is 0 in round-off for a triangle crowded to a point) after the
  /// Tutte map, where the loops cut through input triangles ...
  int tutte_flipped = 0;
  /// ... after the relaxation (the equivariant harmonic map, hyperbolic_harmonic_map.h) ...
  int relaxed_flipped = 0;
  /// ... and in the final map: the relaxed one when it folds nothing (or less than the Tutte
  /// map; `relaxed`), else the Tutte map.
  int flipped = 0;
  bool relaxed = false;
  /// With far lifts (kNTorusFarLiftError): the equivariant harmonic map of the refined surface
  /// first, its Newton steps, whether it converged, and the input triangles not positive on its
  /// points and the lifts derived from it.
  int refined_relax_iterations = 0;
  bool refined_relax_converged = false;
  int refined_relax_flipped = -1;
  /// Newton steps of the relaxation, and whether it reached its tolerance.
  int relax_iterations = 0;
  bool relax_converged = false;
  /// Area fit of the input triangles, r = hyperbolic area over its share: the share-weighted
  /// RMS of log r and max |log r|, before and after the area re-weighting ...
  double area_rms_before = 0, area_log_max_before = 0, area_rms = 0, area_log_max = 0;
  /// ... and its rounds (each kept round folds no more triangles and lowers the RMS).
  int area_rounds_tried = 0, area_rounds_kept = 0;
  /// The chart fit after the relaxation (chart_fit_relax.h): faces held by no chart window
  /// before and after it, its rounds and moves.
  ChartFitReport chart_fit;
  /// Sum of the input triangles' hyperbolic areas (4π(n − 1) for a bijection).
  double area = 0;
  /// Largest |deck(position) − canonical point| over the seam copies (0 up to rounding).
  double seam_error = 0;
  /// Largest |g_ab(g_ba(p_a)) − p_a| over the input edges, the lifts of its two halves (0 up to
  /// rounding).
  double lift_error = 0;
  /// Interior edges joining two vertices of one polygon side, split before the solve.
  int dividing_edges = 0;
};

/// Maps a closed, consistently oriented triangle surface of genus >= 2 (positions #V by 3,
/// triangles #T). Throws InputError for a non-finite position, genus below 2 (and as
/// canonical_schema()); std::runtime_error if a stage yields a non-finite point. Cost: the
/// canonical schema, one sparse LU of the disk's interior, the relaxation's Newton steps (one
/// Cholesky of 2·#V unknowns each), O(#T' log #T') besides.
NTorusMap n_torus_map(const std::vector<Eigen::Vector3d>& positions,
                      const std::vector<std::array<int, 3>>& triangles);

/// Throws std::runtime_error naming the first vertex (canonical point) or triangle corner of
/// the map that is not finite; n_torus_map() ends with it, so no NaN leaves the map silently.
/// O(#V' + #T).
void check_finite_map(const NTorusMap& map);

/// Hyperbolic area π − (α + β + γ) of the geodesic triangle through three Poincaré points,
/// evaluated as 2 atan2(p × q, 1 − p · q) with the first point moved to the origin (p, q the
/// others), which keeps full relative precision for a triangle of sides 1e-10 (the angle sum
/// does not); negative for a clockwise triangle. O(1).
double hyperbolic_triangle_area(Complex a, Complex b, Complex c);

/// Twice the signed Euclidean area of the triangle's Klein-model image (its geodesic
/// triangle is straight there), positive counter-clockwise. O(1).
double klein_signed_area2(Complex a, Complex b, Complex c);

}  // namespace manifold_uv
