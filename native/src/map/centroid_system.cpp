#include "manifold_uv/map/centroid_system.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <stdexcept>

namespace manifold_uv {

struct CentroidSystem::Impl {
  const HalfedgeMesh* mesh = nullptr;
  std::vector<int> unknown;  // #V, -1 for fixed vertices
  int n = 0;
  Eigen::SparseMatrix<double> A;
  // Where each halfedge's weight goes in A's values: its off-diagonal entry (-1 when the head
  // is fixed) and its tail's diagonal entry (-1 when the tail is fixed).
  std::vector<int> off_slot, diagonal_slot;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholesky;
  bool analyzed = false;
};

CentroidSystem::CentroidSystem(const HalfedgeMesh& m, const std::vector<char>& free)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.mesh = &m;
  const int nv = m.vertex_count(), nh = m.halfedge_count();
  s.unknown.assign(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (free[v] && m.vertex_halfedge(v) >= 0) s.unknown[v] = s.n++;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(nh + s.n);
  for (int h = 0; h < nh; ++h) {
    const int i = s.unknown[m.tail(h)], j = s.unknown[m.head(h)];
    if (i >= 0 && j >= 0) triplets.emplace_back(i, j, 1.0);
  }
  for (int i = 0; i < s.n; ++i) triplets.emplace_back(i, i, 1.0);
  s.A.resize(s.n, s.n);
  s.A.setFromTriplets(triplets.begin(), triplets.end());
  s.A.makeCompressed();
  auto slot = [&](int row, int col) {
    const int* begin = s.A.innerIndexPtr() + s.A.outerIndexPtr()[col];
    const int* end = s.A.innerIndexPtr() + s.A.outerIndexPtr()[col + 1];
    return static_cast<int>(std::lower_bound(begin, end, row) - s.A.innerIndexPtr());
  };
  s.off_slot.assign(nh, -1);
  s.diagonal_slot.assign(nh, -1);
  for (int h = 0; h < nh; ++h) {
    const int i = s.unknown[m.tail(h)], j = s.unknown[m.head(h)];
    if (i < 0) continue;
    s.diagonal_slot[h] = slot(i, i);
    if (j >= 0) s.off_slot[h] = slot(i, j);
  }
  s.cholesky.cholmod().print = 0;  // its warnings would go to stdout, into --json
}

CentroidSystem::~CentroidSystem() = default;

int CentroidSystem::unknowns() const { return impl_->n; }

void CentroidSystem::solve(const std::vector<double>& weights,
                           const std::vector<Eigen::Vector2d>* offsets, bool symmetric,
                           Eigen::MatrixX2d& x) {
  Impl& s = *impl_;
  const HalfedgeMesh& m = *s.mesh;
  if (s.n == 0) return;
  const int nh = m.halfedge_count();
  double* value = s.A.valuePtr();
  std::fill(value, value + s.A.nonZeros(), 0.0);
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(s.n, 2);
  for (int h = 0; h < nh; ++h) {
    const int i = s.unknown[m.tail(h)];
    if (i < 0) continue;
    const double w = weights[h];
    value[s.diagonal_slot[h]] += w;
    if (offsets) rhs.row(i) += w * (*offsets)[h].transpose();
    if (s.off_slot[h] >= 0)
      value[s.off_slot[h]] -= w;
    else
      rhs.row(i) += w * x.row(m.head(h));
  }
  Eigen::MatrixX2d y;
  if (symmetric) {
    if (!s.analyzed) s.cholesky.analyzePattern(s.A), s.analyzed = true;
    s.cholesky.factorize(s.A);
    // A factor lost to rounding (weights spanning many orders of magnitude) falls back to LU.
    if (s.cholesky.info() == Eigen::Success) y = s.cholesky.solve(rhs);
    symmetric = s.cholesky.info() == Eigen::Success && y.allFinite();
  }
  if (!symmetric) {
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(s.A);
    if (lu.info() != Eigen::Success)
      throw std::runtime_error("centroid system: LU factorisation failed");
    y = lu.solve(rhs);
  }
  for (int v = 0; v < m.vertex_count(); ++v)
    if (s.unknown[v] >= 0) x.row(v) = y.row(s.unknown[v]);
}

void solve_centroid_system(const HalfedgeMesh& m, const std::vector<double>& weights,
                           const std::vector<char>& free,
                           const std::vector<Eigen::Vector2d>* offsets, bool symmetric,
                           Eigen::MatrixX2d& x) {
  CentroidSystem system(m, free);
  system.solve(weights, offsets, symmetric, x);
}

}  // namespace manifold_uv
