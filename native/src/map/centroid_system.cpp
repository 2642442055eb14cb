#include "manifold_uv/map/centroid_system.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <stdexcept>

namespace manifold_uv {

void solve_centroid_system(const HalfedgeMesh& m, const std::vector<double>& weights,
                           const std::vector<char>& free, const std::vector<Eigen::Vector2d>* offsets,
                           bool symmetric, Eigen::MatrixX2d& x) {
  const int nv = m.vertex_count();
  std::vector<int> unknown(nv, -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (free[v] && m.vertex_halfedge(v) >= 0) unknown[v] = n++;
  if (n == 0) return;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(m.halfedge_count() + n);
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
  for (int v = 0; v < nv; ++v) {
    if (unknown[v] < 0) continue;
    double total = 0;
    const int h0 = m.vertex_halfedge(v);
    int h = h0;
    do {
      const double w = weights[h];
      const int j = m.head(h);
      total += w;
      if (offsets) rhs.row(unknown[v]) += w * (*offsets)[h].transpose();
      if (unknown[j] >= 0)
        triplets.emplace_back(unknown[v], unknown[j], -w);
      else
        rhs.row(unknown[v]) += w * x.row(j);
      h = m.rotate(h);
    } while (h != h0);
    triplets.emplace_back(unknown[v], unknown[v], total);
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::MatrixX2d y;
  if (symmetric) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() != Eigen::Success) throw std::runtime_error("centroid system: Cholesky factorisation failed");
    y = solver.solve(rhs);
  } else {
    Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
    solver.compute(A);
    if (solver.info() != Eigen::Success) throw std::runtime_error("centroid system: LU factorisation failed");
    y = solver.solve(rhs);
  }
  for (int v = 0; v < nv; ++v)
    if (unknown[v] >= 0) x.row(v) = y.row(unknown[v]);
}

}  // namespace manifold_uv
