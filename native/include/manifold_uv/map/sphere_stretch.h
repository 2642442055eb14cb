#pragma once
/// \file Global stretch minimisation of a sphere map that keeps the convex construction's
/// guarantee (convex_sphere_map.h): Yoshizawa, Belyaev & Seidel's (2004) iterated stretch
/// reweighting, done on the symmetric weights of the Tutte embedding. Each round divides
/// ω_ij by (σ_i σ_j)^η, σ the L2 stretch (Sander et al. 2001) of the current sphere map round
/// a vertex. In row i of the Tutte system the factor σ_i^-η is common, so the embedding sees
/// YBS's w_ij / σ_j^η; and the weights stay positive and symmetric, an equilibrium stress, so
/// the Maxwell–Cremona lift and the central projection still give a bijection. Unlike the
/// kernel-bounded sweeps (sphere_relax.h) each round re-solves the whole embedding, so mass
/// moves globally: crushed protrusions (legs, ears, heads) open up.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "manifold_uv/mesh/halfedge_mesh.h"

namespace manifold_uv {

struct SphereStretchOptions {
  /// Reweighting rounds at most; each costs one convex construction (a sparse Cholesky
  /// factorisation and two solves) and one distortion pass.
  int rounds = 12;
  /// Exponent η of the first round. A round that does not lower the stretch (or whose map
  /// does not verify: at weight spreads like camel's the doubles of the lift give out) is
  /// dropped and the next one tried from the best weights with η halved, at most `retries`
  /// times in all. η = 1 overshoots: the stretch oscillates (cow: 1.1e4, 2.4e3, 3.7e4).
  double exponent = 0.5;
  int retries = 3;
  /// Passes of 1-ring averaging of log σ before it weighs: the raw vertex stretch is noisy
  /// from face to face and made the rounds oscillate.
  int smoothing = 16;
  /// Stop once a kept round lowers the L2 stretch by less than this fraction.
  double min_gain = 0.01;
  /// The per-round factor (σ_i σ_j)^η is clamped into [1/clamp, clamp].
  double clamp = 1e3;
};

struct SphereStretchStats {
  /// Sander's L2 stretch (image area normalised to the mesh's) of the input map and of the
  /// result; rounds tried and kept.
  double stretch_before = 0, stretch_after = 0;
  int rounds = 0, kept = 0;
  /// #H the weights of the result (the input weights when no round was kept): what a
  /// relax of the result should lean on (sphere_relax.h), since the input weights pull the
  /// protrusions back in.
  std::vector<double> weights;
};

/// Vertex L2 stretch of a sphere map: #V, the square root of the mesh-area-weighted mean of
/// (1/σ1² + 1/σ2²)/2 over the vertex's faces (σ of the mesh → flat image triangle map), up
/// to one global scale. Zero-area mesh faces are left out; a vertex with none gets 1, a flat
/// image triangle counts as 1e12. triangles  #T; positions, sphere  #V. Cost O(#T).
std::vector<double> sphere_vertex_stretch(const std::vector<std::array<int, 3>>& triangles,
                                          const std::vector<Eigen::Vector3d>& positions,
                                          const std::vector<Eigen::Vector3d>& sphere);

/// Sander's L2 stretch of the whole sphere map (image scaled to the mesh's area; 1 ideal).
/// Cost O(#T).
double sphere_stretch_l2(const std::vector<std::array<int, 3>>& triangles,
                         const std::vector<Eigen::Vector3d>& positions,
                         const std::vector<Eigen::Vector3d>& sphere);

/// True when every face is positive (difference form, see convex_sphere_map.h) and the solid
/// angles add up to 4π (to 1e-9): the map is a bijection. Cost O(#T).
bool sphere_map_valid(const std::vector<std::array<int, 3>>& triangles,
                      const std::vector<Eigen::Vector3d>& sphere);

/// Lowers the stretch of a convex-construction sphere map. mesh: closed genus-0 triangle
/// mesh; positions  #V in space; weights  #H > 0 and symmetric, those `sphere` was built
/// with; outer_face: the construction's lid; sphere  #V, a valid map, replaced by the best
/// valid round (left alone when no round helps). Every kept map is valid by construction and
/// is checked (sphere_map_valid) all the same. Throws InputError for sizes that do not
/// match, weights that are not positive and symmetric, a face out of range or bad options.
/// Cost O(rounds) convex constructions.
SphereStretchStats minimise_sphere_stretch(const HalfedgeMesh& mesh,
                                           const std::vector<Eigen::Vector3d>& positions,
                                           const std::vector<double>& weights, int outer_face,
                                           const SphereStretchOptions& options,
                                           std::vector<Eigen::Vector3d>& sphere);

}  // namespace manifold_uv
