#include "manifold_uv/map/multigrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

std::string scientific(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", x);
  return text;
}

// y = a x for both columns, one pass through a.
void multiply(const RowSparseMatrix& a, const BlockVector& x, BlockVector& y) {
  const int n = static_cast<int>(a.rows());
  const int* start = a.outerIndexPtr();
  const int* column = a.innerIndexPtr();
  const double* value = a.valuePtr();
  y.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    double s0 = 0, s1 = 0;
    for (int k = start[i]; k < start[i + 1]; ++k) {
      s0 += value[k] * x(column[k], 0);
      s1 += value[k] * x(column[k], 1);
    }
    y(i, 0) = s0;
    y(i, 1) = s1;
  }
}

// One Gauss–Seidel sweep on a x = b, rows in increasing (forward) or decreasing order.
void gauss_seidel(const RowSparseMatrix& a, const Eigen::VectorXd& inverse_diagonal,
                  const BlockVector& b, BlockVector& x, bool forward) {
  const int n = static_cast<int>(a.rows());
  const int* start = a.outerIndexPtr();
  const int* column = a.innerIndexPtr();
  const double* value = a.valuePtr();
  for (int step = 0; step < n; ++step) {
    const int i = forward ? step : n - 1 - step;
    double s0 = b(i, 0), s1 = b(i, 1);
    for (int k = start[i]; k < start[i + 1]; ++k) {
      s0 -= value[k] * x(column[k], 0);
      s1 -= value[k] * x(column[k], 1);
    }
    x(i, 0) += s0 * inverse_diagonal[i];
    x(i, 1) += s1 * inverse_diagonal[i];
  }
}

// Vaněk's three passes, in index order: an aggregate around every unknown whose strong
// neighbours are all free, the rest joined to their strongest aggregated neighbour's
// aggregate, and what is still left grouped with its free strong neighbours. Returns the
// aggregate of each unknown and sets count.
std::vector<int> aggregate(const RowSparseMatrix& a, double strength, int& count) {
  const int n = static_cast<int>(a.rows());
  // Strong neighbours (diagonal excluded) and their strength |a_ij|: those within a factor
  // θ of the row's largest off-diagonal magnitude. Relative to the row, not to the diagonal
  // as in Vaněk's criterion, because Floater's rows (unit diagonal, weights 1/degree) and
  // their Galerkin products are scaled alike.
  std::vector<int> start(n + 1, 0), neighbour;
  std::vector<double> weight;
  neighbour.reserve(a.nonZeros());
  weight.reserve(a.nonZeros());
  for (int i = 0; i < n; ++i) {
    double largest = 0;
    for (RowSparseMatrix::InnerIterator it(a, i); it; ++it)
      if (it.col() != i) largest = std::max(largest, std::abs(it.value()));
    for (RowSparseMatrix::InnerIterator it(a, i); it; ++it) {
      const double s = std::abs(it.value());
      if (it.col() != i && s > 0 && s >= strength * largest) {
        neighbour.push_back(static_cast<int>(it.col()));
        weight.push_back(s);
      }
    }
    start[i + 1] = static_cast<int>(neighbour.size());
  }
  std::vector<int> agg(n, -1);
  count = 0;
  for (int i = 0; i < n; ++i) {
    if (agg[i] >= 0) continue;
    bool all_free = true;
    for (int k = start[i]; k < start[i + 1] && all_free; ++k) all_free = agg[neighbour[k]] < 0;
    if (!all_free) continue;
    agg[i] = count;
    for (int k = start[i]; k < start[i + 1]; ++k) agg[neighbour[k]] = count;
    ++count;
  }
  const std::vector<int> first = agg;
  for (int i = 0; i < n; ++i) {
    if (agg[i] >= 0) continue;
    double best = -1;
    for (int k = start[i]; k < start[i + 1]; ++k)
      if (first[neighbour[k]] >= 0 && weight[k] > best) {
        best = weight[k];
        agg[i] = first[neighbour[k]];
      }
  }
  for (int i = 0; i < n; ++i) {
    if (agg[i] >= 0) continue;
    agg[i] = count;
    for (int k = start[i]; k < start[i + 1]; ++k)
      if (agg[neighbour[k]] < 0) agg[neighbour[k]] = count;
    ++count;
  }
  return agg;
}

// P = (I − ω D⁻¹ A) P₀, P₀ the aggregates' indicator (the constants, Floater's near null
// space), ω = damping / ρ with ρ the Gershgorin bound of D⁻¹ A.
RowSparseMatrix smoothed_prolongator(const RowSparseMatrix& a,
                                     const Eigen::VectorXd& inverse_diagonal,
                                     const std::vector<int>& agg, int coarse, double damping) {
  const int n = static_cast<int>(a.rows());
  double radius = 0;
  for (int i = 0; i < n; ++i) {
    double row = 0;
    for (RowSparseMatrix::InnerIterator it(a, i); it; ++it) row += std::abs(it.value());
    radius = std::max(radius, row * inverse_diagonal[i]);
  }
  const double omega = damping / radius;
  std::vector<int> start(n + 1, 0), column;
  std::vector<double> value;
  column.reserve(a.nonZeros());
  value.reserve(a.nonZeros());
  std::vector<int> slot(coarse, -1);
  for (int i = 0; i < n; ++i) {
    const int row_start = static_cast<int>(column.size());
    auto add = [&](int c, double v) {
      if (slot[c] < row_start) {
        slot[c] = static_cast<int>(column.size());
        column.push_back(c);
        value.push_back(v);
      } else {
        value[slot[c]] += v;
      }
    };
    add(agg[i], 1.0);
    for (RowSparseMatrix::InnerIterator it(a, i); it; ++it)
      add(agg[it.col()], -omega * inverse_diagonal[i] * it.value());
    start[i + 1] = static_cast<int>(column.size());
    // Sorted columns within a row for Eigen's compressed storage; the slots are stale after.
    std::vector<std::pair<int, double>> row;
    for (int k = row_start; k < start[i + 1]; ++k) row.emplace_back(column[k], value[k]);
    std::sort(row.begin(), row.end());
    for (int k = row_start; k < start[i + 1]; ++k) {
      column[k] = row[k - row_start].first;
      value[k] = row[k - row_start].second;
    }
    for (int k = row_start; k < start[i + 1]; ++k) slot[column[k]] = k;
  }
  RowSparseMatrix p(n, coarse);
  p.reserve(static_cast<Eigen::Index>(value.size()));
  p.resizeNonZeros(static_cast<Eigen::Index>(value.size()));
  std::copy(start.begin(), start.end(), p.outerIndexPtr());
  std::copy(column.begin(), column.end(), p.innerIndexPtr());
  std::copy(value.begin(), value.end(), p.valuePtr());
  return p;
}

Eigen::VectorXd inverse_diagonal_of(const RowSparseMatrix& a, int level) {
  Eigen::VectorXd inverse = Eigen::VectorXd::Zero(a.rows());
  for (int i = 0; i < a.outerSize(); ++i)
    for (RowSparseMatrix::InnerIterator it(a, i); it; ++it)
      if (it.col() == i) inverse[i] = 1 / it.value();
  for (int i = 0; i < a.rows(); ++i)
    if (!(inverse[i] > 0 && std::isfinite(inverse[i]))) {
      if (level == 0)
        throw InputError("multigrid needs a positive, finite diagonal: row " + std::to_string(i) +
                         " has " + scientific(inverse[i] == 0 ? 0.0 : 1 / inverse[i]));
      throw std::runtime_error("multigrid: the coarse matrix of level " + std::to_string(level) +
                               " has a diagonal entry that is not positive (row " +
                               std::to_string(i) + ")");
    }
  return inverse;
}

}  // namespace

AggregationMultigrid::AggregationMultigrid(const RowSparseMatrix& a,
                                           const MultigridOptions& options) {
  if (a.rows() != a.cols())
    throw InputError("multigrid needs a square matrix, got " + std::to_string(a.rows()) + " by " +
                     std::to_string(a.cols()));
  if (!a.isCompressed())
    throw InputError("multigrid needs a compressed matrix (call makeCompressed())");
  levels_.emplace_back();
  levels_[0].a = &a;
  levels_[0].inverse_diagonal = inverse_diagonal_of(a, 0);
  while (levels_.back().a->rows() > options.coarsest_size &&
         static_cast<int>(levels_.size()) < options.max_levels) {
    Level& fine = levels_.back();
    int coarse = 0;
    const std::vector<int> agg = aggregate(*fine.a, options.strength, coarse);
    // Coarsening that stalls would make the next level as costly as this one.
    if (coarse > 0.8 * fine.a->rows()) break;
    fine.prolongator = smoothed_prolongator(*fine.a, fine.inverse_diagonal, agg, coarse,
                                            options.prolongator_damping);
    fine.restriction = RowSparseMatrix(fine.prolongator.transpose());
    const RowSparseMatrix ap = *fine.a * fine.prolongator;
    auto next = std::make_unique<RowSparseMatrix>(fine.restriction * ap);
    next->makeCompressed();
    Level level;
    level.a = next.get();
    level.inverse_diagonal = inverse_diagonal_of(*next, static_cast<int>(levels_.size()));
    coarse_matrices_.push_back(std::move(next));
    levels_.push_back(std::move(level));
  }
  const RowSparseMatrix& last = *levels_.back().a;
  if (last.rows() > 4 * std::max(options.coarsest_size, 500))
    throw std::runtime_error("multigrid: the coarsening stalled at " +
                             std::to_string(last.rows()) + " unknowns on level " +
                             std::to_string(levels_.size() - 1));
  const Eigen::MatrixXd dense = Eigen::MatrixXd(last);
  coarsest_.compute(dense);
  const double rcond = last.rows() > 0 ? coarsest_.rcond() : 1.0;
  if (!(rcond > 1e-13))
    throw std::runtime_error(
        "multigrid: the coarsest matrix (" + std::to_string(last.rows()) +
        " unknowns) is singular, reciprocal condition " + scientific(rcond) +
        " (a set of unknowns with no tie to a fixed value)");
  for (Level& level : levels_) {
    const Eigen::Index n = level.a->rows();
    level.x.resize(n, 2);
    level.b.resize(n, 2);
    level.r.resize(n, 2);
  }
}

double AggregationMultigrid::operator_complexity() const {
  double total = 0;
  for (const Level& level : levels_) total += static_cast<double>(level.a->nonZeros());
  return total / static_cast<double>(levels_[0].a->nonZeros());
}

void AggregationMultigrid::cycle(int l, const BlockVector& b, BlockVector& x) const {
  const Level& level = levels_[l];
  if (l + 1 == static_cast<int>(levels_.size())) {
    x = coarsest_.solve(Eigen::MatrixXd(b));
    return;
  }
  x.setZero(b.rows(), 2);
  gauss_seidel(*level.a, level.inverse_diagonal, b, x, true);
  multiply(*level.a, x, level.r);
  level.r = b - level.r;
  const Level& next = levels_[l + 1];
  multiply(level.restriction, level.r, next.b);
  cycle(l + 1, next.b, next.x);
  multiply(level.prolongator, next.x, level.r);
  x += level.r;
  gauss_seidel(*level.a, level.inverse_diagonal, b, x, false);
}

void AggregationMultigrid::vcycle(const BlockVector& b, BlockVector& x) const {
  if (b.rows() != levels_[0].a->rows())
    throw InputError("the V-cycle needs one right-hand side row per unknown (" +
                     std::to_string(levels_[0].a->rows()) + "), got " +
                     std::to_string(b.rows()));
  cycle(0, b, x);
}

Eigen::MatrixX2d solve_multigrid_bicgstab(const RowSparseMatrix& a, const Eigen::MatrixX2d& b,
                                          double tolerance, int max_iterations,
                                          const Eigen::MatrixX2d& guess,
                                          MultigridSolveStats* stats,
                                          const MultigridOptions& options) {
  if (a.rows() != a.cols() || b.rows() != a.rows() ||
      (guess.size() > 0 && guess.rows() != a.rows()))
    throw InputError("the multigrid solve needs a square matrix and one right-hand side (and "
                     "guess) row per unknown, got " +
                     std::to_string(a.rows()) + " by " + std::to_string(a.cols()) + ", " +
                     std::to_string(b.rows()) + " and " + std::to_string(guess.rows()) +
                     " rows");
  if (!(tolerance > 0 && tolerance < 1))
    throw InputError("the multigrid solve's tolerance must be in (0, 1), got " +
                     scientific(tolerance));
  if (max_iterations < 1)
    throw InputError("the iteration limit must be positive, got " +
                     std::to_string(max_iterations));
  const int n = static_cast<int>(a.rows());
  MultigridSolveStats local;
  MultigridSolveStats& out = stats ? *stats : local;
  out = MultigridSolveStats();
  if (n == 0) return Eigen::MatrixX2d(0, 2);
  const AggregationMultigrid hierarchy(a, options);
  out.levels = hierarchy.levels();

  const BlockVector rhs = b;
  BlockVector x = guess.size() > 0 ? BlockVector(guess) : BlockVector(BlockVector::Zero(n, 2));
  BlockVector r(n, 2), r0(n, 2), p = BlockVector::Zero(n, 2), v = BlockVector::Zero(n, 2);
  BlockVector p_hat(n, 2), s(n, 2), s_hat(n, 2), t(n, 2);
  multiply(a, x, r);
  r = rhs - r;
  r0 = r;
  const Eigen::Array2d norm_b = rhs.colwise().norm().transpose().array();
  const Eigen::Array2d goal = tolerance * norm_b;
  auto column_norms = [](const BlockVector& y) -> Eigen::Array2d {
    return y.colwise().norm().transpose().array();
  };
  auto dots = [](const BlockVector& y, const BlockVector& z) -> Eigen::Array2d {
    return y.cwiseProduct(z).colwise().sum().transpose().array();
  };
  bool done[2];
  Eigen::Array2d residual = column_norms(r);
  for (int c = 0; c < 2; ++c) done[c] = residual[c] <= goal[c];
  Eigen::Array2d rho = Eigen::Array2d::Ones(), alpha = Eigen::Array2d::Ones(),
                 omega = Eigen::Array2d::Ones();
  int iteration = 0;
  while (!(done[0] && done[1]) && iteration < max_iterations) {
    ++iteration;
    const Eigen::Array2d rho_next = dots(r0, r);
    Eigen::Array2d beta = Eigen::Array2d::Zero();
    for (int c = 0; c < 2; ++c) {
      if (done[c]) continue;
      // A breakdown (r orthogonal to the shadow residual) restarts the column from here.
      if (rho_next[c] == 0 || omega[c] == 0 || !std::isfinite(rho_next[c])) {
        r0.col(c) = r.col(c);
        p.col(c).setZero();
        v.col(c).setZero();
        rho[c] = r.col(c).squaredNorm();
        alpha[c] = omega[c] = 1;
        continue;
      }
      beta[c] = (rho_next[c] / rho[c]) * (alpha[c] / omega[c]);
      rho[c] = rho_next[c];
    }
    for (int c = 0; c < 2; ++c)
      if (!done[c]) p.col(c) = r.col(c) + beta[c] * (p.col(c) - omega[c] * v.col(c));
    hierarchy.vcycle(p, p_hat);
    multiply(a, p_hat, v);
    const Eigen::Array2d r0v = dots(r0, v);
    for (int c = 0; c < 2; ++c) {
      alpha[c] = done[c] || r0v[c] == 0 ? 0.0 : rho[c] / r0v[c];
      s.col(c) = r.col(c) - alpha[c] * v.col(c);
    }
    hierarchy.vcycle(s, s_hat);
    multiply(a, s_hat, t);
    const Eigen::Array2d ts = dots(t, s), tt = dots(t, t);
    for (int c = 0; c < 2; ++c) {
      if (done[c]) continue;
      omega[c] = tt[c] > 0 ? ts[c] / tt[c] : 0.0;
      x.col(c) += alpha[c] * p_hat.col(c) + omega[c] * s_hat.col(c);
      r.col(c) = s.col(c) - omega[c] * t.col(c);
      residual[c] = r.col(c).norm();
      out.iterations[c] = iteration;
      done[c] = residual[c] <= goal[c];
    }
  }
  // The recurrence's residual drifts from the true one: check the true one.
  multiply(a, x, r);
  r = rhs - r;
  residual = column_norms(r);
  for (int c = 0; c < 2; ++c) {
    out.residual[c] = norm_b[c] > 0 ? residual[c] / norm_b[c] : residual[c];
    if (!(out.residual[c] <= 10 * tolerance) && !(norm_b[c] == 0 && residual[c] == 0))
      throw std::runtime_error(
          "multigrid BiCGSTAB did not converge: column " + std::to_string(c) +
          " reached a relative residual of " + scientific(out.residual[c]) + " after " +
          std::to_string(out.iterations[c]) + " iterations (limit " +
          std::to_string(max_iterations) + ", wanted " + scientific(tolerance) + ")");
  }
  return Eigen::MatrixX2d(x);
}

}  // namespace manifold_uv
