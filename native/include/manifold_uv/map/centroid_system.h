#pragma once
/// \file The weighted-centroid equations behind Tutte's and Floater's maps, on a halfedge mesh
/// and in a cover whose edges may carry translations: for every free vertex i,
///   Σ_h w_h (x_head(h) + offset_h − x_i) = 0   over the halfedges h leaving i.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "manifold_uv/mesh/halfedge_mesh.h"

namespace manifold_uv {

/// The centroid equations of one mesh and one set of free vertices, for repeated solves with
/// new weights (the relaxation's rounds): the sparsity pattern and, for symmetric weights,
/// CHOLMOD's symbolic factorisation are computed once and reused; each solve is then one
/// numeric factorisation and two triangular solves. Deterministic (serial BLAS, fixed
/// orderings).
class CentroidSystem {
 public:
  /// free  #V, 1 for the vertices to solve for (isolated vertices are never solved).
  /// Cost O(#H log d) for the pattern, d the largest degree.
  CentroidSystem(const HalfedgeMesh& mesh, const std::vector<char>& free);
  ~CentroidSystem();
  CentroidSystem(const CentroidSystem&) = delete;
  CentroidSystem& operator=(const CentroidSystem&) = delete;

  /// Solves for the free vertices; the others keep their rows of x (#V by 2). weights #H > 0;
  /// offsets #H translations (nullptr for none). symmetric: weights[h] == weights[twin(h)],
  /// so the system is symmetric positive definite and CHOLMOD's supernodal Cholesky serves
  /// (else Eigen's sparse LU). Throws std::runtime_error if the factorisation fails (a
  /// free component with no fixed vertex).
  void solve(const std::vector<double>& weights, const std::vector<Eigen::Vector2d>* offsets,
             bool symmetric, Eigen::MatrixX2d& x);

  /// Number of unknowns (free vertices with an edge).
  int unknowns() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot solve: a CentroidSystem built and solved once (see there for the arguments).
/// Cost: one sparse factorisation of the #free by #free system, two solves.
void solve_centroid_system(const HalfedgeMesh& mesh, const std::vector<double>& weights,
                           const std::vector<char>& free,
                           const std::vector<Eigen::Vector2d>* offsets, bool symmetric,
                           Eigen::MatrixX2d& x);

}  // namespace manifold_uv
