#pragma once
/// \file The distortion-reducing step after the projection (§5.4: "each vertex is moved
/// slightly in a direction that minimizes some measure of distortion ... towards the weighted
/// centroid of its neighbors"). The weighted centroid uses Yoshizawa, Belyaev & Seidel's
/// (2004) stretch weights: Floater's weight of neighbour j divided by the local L2 stretch
/// (Sander et al. 2001) at j, so a vertex leans away from the squeezed neighbours. Rows stay
/// positive convex combinations, so a re-projection with the square's boundary fixed is still
/// a bijection by Floater's theorem, and the kernel-bounded relax (project.h) keeps validity
/// by construction.
#include <Eigen/Core>
#include <vector>

#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/map/floater_weights.h"
#include "manifold_uv/map/project.h"

namespace manifold_uv {

/// #V L2 stretch of the image → mesh map round each vertex (uv  #V by 2): the square root of
/// the area-weighted mean over its triangles of (1/σ1² + 1/σ2²)/2, up to one global scale
/// (which the weights below do not see). Zero-area mesh triangles are left out; a vertex
/// with none left gets 1, a flat image triangle counts as 1e12. Cost O(#T).
std::vector<double> vertex_stretch(const DiskMesh& disk, const Eigen::MatrixX2d& uv);

/// weights with each entry w_vj replaced by w_vj / stretch[j], rows renormalised to 1
/// (every entry stays > 0). Throws InputError for sizes that do not match or a stretch that
/// is not positive and finite. Cost O(#corners).
FloaterWeights stretch_weights(const FloaterWeights& weights, const std::vector<double>& stretch);

struct StretchRelaxOptions {
  /// Reweighting rounds; each re-projects the whole disk (boundary fixed) with the stretch
  /// weights of the current map and keeps the result only where it lowers the L2 stretch.
  int resolves = 2;
  /// Kernel-bounded Gauss–Seidel sweeps toward the stretch-weighted centroid after them.
  int sweeps = 5;
};

struct StretchRelaxStats {
  /// Sander's L2 stretch (area-normalised) before and after, and how many rounds were kept.
  double stretch_before = 0, stretch_after = 0;
  int resolves_kept = 0;
  RelaxStats relax;
};

/// Improves a valid map of the disk (uv  #V by 2, boundary vertices fixed) in place. The map
/// stays valid: a kept re-projection is a Floater map with positive weights on a convex
/// boundary, and every relax step stays in its star's kernel. weights: the disk's Floater
/// weights. Cost: per round one sparse solve, per sweep O(#corners).
StretchRelaxStats stretch_relax(const DiskMesh& disk, const FloaterWeights& weights,
                                const StretchRelaxOptions& options, Eigen::MatrixX2d& uv,
                                LinearSolver solver = LinearSolver::umfpack);

}  // namespace manifold_uv
