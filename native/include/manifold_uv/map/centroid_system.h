#pragma once
/// \file The weighted-centroid equations behind Tutte's and Floater's maps, on a halfedge mesh
/// and in a cover whose edges may carry translations: for every free vertex i,
///   Σ_h w_h (x_head(h) + offset_h − x_i) = 0   over the halfedges h leaving i.
#include <Eigen/Core>
#include <vector>

#include "manifold_uv/mesh/halfedge_mesh.h"

namespace manifold_uv {

/// Solves for the free vertices; the others keep their rows of x (#V by 2). weights #H > 0;
/// offsets #H translations (nullptr for none). symmetric: the weights are symmetric, so the
/// system is symmetric positive definite and a Cholesky factorisation serves (else LU).
/// Throws std::runtime_error if the factorisation fails (a free component with no fixed
/// vertex). Cost: one sparse factorisation of the #free by #free system, two solves.
void solve_centroid_system(const HalfedgeMesh& mesh, const std::vector<double>& weights,
                           const std::vector<char>& free, const std::vector<Eigen::Vector2d>* offsets,
                           bool symmetric, Eigen::MatrixX2d& x);

}  // namespace manifold_uv
