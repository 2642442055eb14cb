#pragma once
/// \file Area-distortion relaxation of the torus and cylinder maps. A periodic harmonic map
/// (periodic_harmonic_map.h) or periodic strip map (periodic_strip_map.h) is a bijection for
/// ANY positive symmetric edge weights (Gortler, Gotsman & Thurston 2006; Tutte in the strip),
/// so the weights may be changed freely without losing the guarantee. The relaxation re-weights
/// in the manner of Yoshizawa, Belyaev & Seidel (2004) and Sander et al. (2001): in a spring
/// network a region whose springs are softened expands, so each edge's weight is multiplied by
/// a power of the area ratio r (image share of the area over mesh share) round its two ends:
///   w_ij ← w_ij · exp(γ (log r_i + log r_j) / 2),
/// squeezed regions (r < 1) softening and swollen ones stiffening. Each round re-solves with
/// the same sparsity (the symbolic factorisation kept) and is kept only if every cover
/// triangle is still positive and both the area RMS and the L2 stretch went down.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "manifold_uv/map/distortion.h"
#include "manifold_uv/map/periodic_harmonic_map.h"

namespace manifold_uv {

struct PeriodicRelaxOptions {
  /// Re-weighting rounds tried at most (each one factorisation and solve).
  int rounds = 10;
  /// γ above; 0.5 is the 1-D spring's exact step (length ratio = sqrt of area ratio).
  double exponent = 0.5;
  /// Bound on |log| of one round's factor per edge, so that a nearly flat image triangle
  /// cannot push the weights over many orders of magnitude in one step.
  double max_log_step = 4;
  /// Relax only maps with squeezed regions: area_max above this. Below it the harmonic map is
  /// left as it is, since re-weighting trades its smoothness (which the spline embedding
  /// needs: on the analytic R = 3, r = 1 torus of test_embed it raised the embedding's K
  /// error from 0.08% to 5%) for area.
  double min_area_max = 20;
};

/// The torus and cylinder builders give components above this many triangles one round at
/// most: each round costs a factorisation (about 0.4 s CPU on the 200k-triangle torus of
/// bench/bench_addon.py, where ten rounds took its area_rms from 1.09 to 0.06 but its CPU
/// time from 4.0 s to 6.9 s, measured under load).
constexpr int kPeriodicRelaxMaxTriangles = 100000;

struct PeriodicRelaxStats {
  /// Distortion (periodic_distortion) before and after.
  Distortion before, after;
  int rounds_tried = 0, rounds_kept = 0;
};

/// Where a point of the cover lands on the canonical surface (the torus of revolution, the
/// round cylinder), for measuring distortion as the report does; empty: the flat (x, y, 0).
using CoverToCanonical = std::function<Eigen::Vector3d(const Eigen::Vector2d&)>;

/// Distortion of a periodic map: each face's image triangle (its cover corners through
/// canonical) against its mesh triangle (positions  #V by 3). Zero-area faces are those below
/// zero_area. Cost O(#F).
Distortion periodic_distortion(const HalfedgeMesh& mesh,
                               const std::vector<Eigen::Vector3d>& positions,
                               const PeriodicMap& map, double zero_area,
                               const CoverToCanonical& canonical = {});

/// The same over the faces flagged in measured (#F), for instance the input faces without
/// the virtual caps. Throws InputError when measured has not #F entries. Cost O(#F).
Distortion periodic_distortion(const HalfedgeMesh& mesh,
                               const std::vector<Eigen::Vector3d>& positions,
                               const PeriodicMap& map, double zero_area,
                               const std::vector<char>& measured,
                               const CoverToCanonical& canonical = {});

/// Every cover triangle positive (strictly) and the total cover area 1 to 1e-9: the torus's
/// and the cylinder's bijectivity check. Cost O(#F).
bool periodic_map_valid(const HalfedgeMesh& mesh, const PeriodicMap& map);

/// Relaxes map in place. weights: #H positive symmetric, those map was solved with; they are
/// rewritten with the weights of the kept map. solve(w) returns the periodic map for weights
/// w (reusing a CentroidSystem). Area ratios and the acceptance test use the distortion
/// measured through canonical (see periodic_distortion). Throws InputError for sizes that do
/// not match or bad options. Cost per round O(#H) plus one solve; a rejected round halves γ
/// once (a second rejection ends the relax) and counts as a round.
PeriodicRelaxStats relax_periodic_map(
    const HalfedgeMesh& mesh, const std::vector<Eigen::Vector3d>& positions, double zero_area,
    const std::function<PeriodicMap(const std::vector<double>&)>& solve,
    const PeriodicRelaxOptions& options, std::vector<double>& weights, PeriodicMap& map,
    const CoverToCanonical& canonical = {});

/// Torus maps still this crowded after relax_periodic_map (its area_max, caps included) get
/// relax_crowded_periodic_map too. b9_mesh's component 0 (a torus whose handle is one edge
/// between two stretches of the same capped loop) ends the plain relax at 3.8e8 and then
/// has 2 faces in no chart; every other torus component of CGAL's meshes reports at most
/// 2.7e4 and keeps its map bit for bit (`map --json` compared).
constexpr double kCrowdedAreaMax = 1e5;

struct CrowdedRelaxOptions {
  /// Re-weighting rounds tried at most (each one factorisation and solve).
  int rounds = 300;
  /// γ of relax_periodic_map's update, and the largest it grows back to.
  double exponent = 0.35;
  /// Bound on |log| of one round's factor per edge.
  double max_log_step = 4;
  /// γ grows by 1.5 after a kept round (up to exponent) and halves after a rejected one; the
  /// relax ends when it falls below this.
  double min_exponent = 0.01;
};

/// The patient variant of relax_periodic_map for crowded maps: the same update (area ratios
/// over every face, virtual caps included, measured through canonical), but a round is kept
/// when the map stays valid and the area RMS over the measured faces (#F flags: the input
/// faces, not the caps, whose shape nobody sees) drops, whatever the stretch does, and a
/// rejection shrinks the step instead of ending the relax. The worst face may get worse (on
/// elk, every face measured: area_rms 4.6 -> 0.89 but area_max 2.4e5 -> 1.6e9), so callers
/// compare before keeping the result. stats.before/after are the distortion over the
/// measured faces. Throws InputError for sizes that do not match or bad
/// options. Cost per round O(#H) plus one solve.
PeriodicRelaxStats relax_crowded_periodic_map(
    const HalfedgeMesh& mesh, const std::vector<Eigen::Vector3d>& positions, double zero_area,
    const std::function<PeriodicMap(const std::vector<double>&)>& solve,
    const CrowdedRelaxOptions& options, const std::vector<char>& measured,
    std::vector<double>& weights, PeriodicMap& map, const CoverToCanonical& canonical = {});

}  // namespace manifold_uv
