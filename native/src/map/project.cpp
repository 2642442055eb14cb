#include "manifold_uv/map/project.h"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "manifold_uv/error.h"
#include "manifold_uv/map/multigrid.h"

namespace manifold_uv {
namespace {

void check_sizes(const DiskMesh& disk, const FloaterWeights& weights, const Eigen::MatrixX2d& uv) {
  const int nv = disk.vertex_count();
  if (static_cast<int>(weights.start.size()) != nv + 1)
    throw InputError("the weights are for " + std::to_string(weights.start.size() - 1) +
                     " vertices, the disk has " + std::to_string(nv));
  if (uv.rows() != nv)
    throw InputError("uv has " + std::to_string(uv.rows()) + " rows, expected one per vertex (" +
                     std::to_string(nv) + ")");
}

using SparseMatrix = Eigen::SparseMatrix<double>;

std::string scientific(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", x);
  return text;
}

template <typename Solver>
Eigen::MatrixX2d factor_and_solve(Solver& solver, const SparseMatrix& a,
                                  const Eigen::MatrixX2d& rhs) {
  solver.compute(a);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error(
        "the Floater matrix could not be factored (it is singular: a set of "
        "free vertices puts no weight on a fixed one)");
  Eigen::MatrixX2d x = solver.solve(rhs);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("the Floater system could not be solved");
  return x;
}

// The preconditioner of cholmod_bicgstab (see solve_floater_system): M⁻¹ r = S⁻¹ (d ∘ r), S
// the symmetric M-matrix built from a with the row scaling d. Eigen's iterative solvers build it
// from the matrix through compute().
class SymmetricLaplacianPreconditioner {
 public:
  // AMD only: on a 221k-unknown disk METIS's 30% smaller factor did not pay for its
  // ordering time.
  SymmetricLaplacianPreconditioner() {
    factor_.cholmod().nmethods = 1;
    factor_.cholmod().method[0].ordering = CHOLMOD_AMD;
  }
  template <typename M>
  SymmetricLaplacianPreconditioner& analyzePattern(const M&) {
    return *this;
  }
  template <typename M>
  SymmetricLaplacianPreconditioner& factorize(const M& a) {
    return compute(a);
  }
  template <typename M>
  SymmetricLaplacianPreconditioner& compute(const M& a_in) {
    const SparseMatrix& a = a_in;
    const int n = static_cast<int>(a.rows());
    // d_j: the weight the other rows put on j, floored so that no row vanishes.
    scale_ = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd row_sum = Eigen::VectorXd::Zero(n);
    for (int col = 0; col < a.outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(a, col); it; ++it) {
        row_sum[it.row()] += it.value();
        if (it.row() != col) scale_[col] -= it.value();
      }
    scale_ = scale_.cwiseMax(1e-3);
    const SparseMatrix scaled = scale_.asDiagonal() * a;
    SparseMatrix s = 0.5 * (scaled + SparseMatrix(scaled.transpose()));
    Eigen::VectorXd diagonal = scale_.cwiseProduct(row_sum.cwiseMax(0.0));
    for (int col = 0; col < s.outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(s, col); it; ++it)
        if (it.row() != col) diagonal[it.row()] += std::abs(it.value());
    for (int col = 0; col < s.outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(s, col); it; ++it)
        if (it.row() == col) it.valueRef() = diagonal[col];
    factor_.compute(s);
    return *this;
  }
  template <typename R>
  Eigen::MatrixXd solve(const R& b) const {
    return factor_.solve(Eigen::MatrixXd(scale_.asDiagonal() * b));
  }
  Eigen::ComputationInfo info() const { return factor_.info(); }

 private:
  Eigen::CholmodSupernodalLLT<SparseMatrix> factor_;
  Eigen::VectorXd scale_;
};

Eigen::MatrixX2d cholmod_bicgstab(const SparseMatrix& a, const Eigen::MatrixX2d& rhs,
                                  int max_iterations) {
  Eigen::BiCGSTAB<SparseMatrix, SymmetricLaplacianPreconditioner> it;
  it.setTolerance(kIterativeTolerance);
  it.setMaxIterations(max_iterations);
  it.compute(a);
  if (it.preconditioner().info() != Eigen::Success)
    throw std::runtime_error(
        "the symmetric preconditioner of the Floater matrix is not positive definite (a set of "
        "free vertices puts no weight on a fixed one, so the system is singular)");
  // The symmetric system's solution is within a few percent: start there.
  const Eigen::MatrixXd guess = it.preconditioner().solve(rhs);
  Eigen::MatrixX2d x(a.rows(), 2);
  for (int c = 0; c < 2; ++c) {
    x.col(c) = it.solveWithGuess(rhs.col(c), guess.col(c));
    const double b = rhs.col(c).norm();
    const double residual = b > 0 ? (a * x.col(c) - rhs.col(c)).norm() / b : 0.0;
    if (it.info() != Eigen::Success || !(residual <= 10 * kIterativeTolerance))
      throw std::runtime_error("BiCGSTAB did not converge on the Floater system: column " +
                               std::to_string(c) + " reached a relative residual of " +
                               scientific(residual) + " after " + std::to_string(it.iterations()) +
                               " iterations (limit " + std::to_string(max_iterations) +
                               ", wanted " + scientific(kIterativeTolerance) + ")");
  }
  return x;
}

}  // namespace

Eigen::MatrixX2d solve_floater_system(const SparseMatrix& a, const Eigen::MatrixX2d& rhs,
                                      LinearSolver solver, int max_iterations,
                                      const Eigen::MatrixX2d& guess) {
  if (a.rows() != a.cols() || rhs.rows() != a.rows())
    throw InputError(
        "the Floater system needs a square matrix and one right-hand side row per "
        "unknown, got " +
        std::to_string(a.rows()) + " by " + std::to_string(a.cols()) + " and " +
        std::to_string(rhs.rows()) + " rows");
  if (max_iterations < 1)
    throw InputError("the iteration limit must be positive, got " + std::to_string(max_iterations));
  if (guess.size() > 0 && guess.rows() != a.rows())
    throw InputError("the guess has " + std::to_string(guess.rows()) + " rows, expected " +
                     std::to_string(a.rows()));
  if (a.rows() == 0) return Eigen::MatrixX2d(0, 2);
  if (solver == LinearSolver::multigrid) {
    RowSparseMatrix row_major = a;
    row_major.makeCompressed();
    return solve_multigrid_bicgstab(row_major, rhs, kIterativeTolerance, max_iterations, guess);
  }
  if (solver == LinearSolver::umfpack) {
    Eigen::UmfPackLU<SparseMatrix> lu;
    lu.umfpackControl()(UMFPACK_STRATEGY) = UMFPACK_STRATEGY_SYMMETRIC;
    return factor_and_solve(lu, a, rhs);
  }
  if (solver == LinearSolver::sparse_lu) {
    Eigen::SparseLU<SparseMatrix> lu;
    return factor_and_solve(lu, a, rhs);
  }
  if (solver == LinearSolver::cholmod_bicgstab) return cholmod_bicgstab(a, rhs, max_iterations);
  Eigen::BiCGSTAB<SparseMatrix, Eigen::IncompleteLUT<double>> it;
  it.setTolerance(1e-14);
  it.setMaxIterations(20000);
  return factor_and_solve(it, a, rhs);
}

void solve_free(const DiskMesh& disk, const FloaterWeights& weights, const std::vector<char>& free,
                Eigen::MatrixX2d& uv, LinearSolver solver) {
  const int nv = disk.vertex_count();
  if (static_cast<int>(weights.start.size()) != nv + 1 || static_cast<int>(free.size()) != nv ||
      uv.rows() != nv)
    throw InputError("solve_free needs weights, free flags and uv for the disk's " +
                     std::to_string(nv) + " vertices");
  std::vector<int> row(nv, -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (free[v]) {
      if (weights.row_size(v) == 0)
        throw InputError("vertex " + std::to_string(v) +
                         " has no weights (a boundary vertex) and cannot be solved for");
      row[v] = n++;
    }
  if (n == 0) return;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
  if (solver == LinearSolver::multigrid) {
    // Row by row straight into compressed storage: no triplets, no sort of 1.5M entries.
    RowSparseMatrix a(n, n);
    std::vector<std::pair<int, double>> entries;
    Eigen::MatrixX2d guess(n, 2);
    int* start = a.outerIndexPtr();
    std::vector<int> column;
    std::vector<double> value;
    column.reserve(weights.neighbour.size() + n);
    value.reserve(weights.neighbour.size() + n);
    start[0] = 0;
    for (int v = 0; v < nv; ++v) {
      if (row[v] < 0) continue;
      guess.row(row[v]) = uv.row(v);
      entries.assign(1, {row[v], 1.0});
      for (int k = weights.start[v]; k < weights.start[v + 1]; ++k) {
        const int j = weights.neighbour[k];
        if (row[j] >= 0)
          entries.emplace_back(row[j], -weights.weight[k]);
        else
          rhs.row(row[v]) += weights.weight[k] * uv.row(j);
      }
      std::sort(entries.begin(), entries.end(),
                [](const auto& x, const auto& y) { return x.first < y.first; });
      for (std::size_t e = 0; e < entries.size(); ++e) {
        // A neighbour listed twice (a degenerate ring) adds up, as the triplets would.
        if (e > 0 && entries[e].first == entries[e - 1].first) {
          value.back() += entries[e].second;
          continue;
        }
        column.push_back(entries[e].first);
        value.push_back(entries[e].second);
      }
      start[row[v] + 1] = static_cast<int>(column.size());
    }
    a.resizeNonZeros(static_cast<Eigen::Index>(column.size()));
    std::copy(column.begin(), column.end(), a.innerIndexPtr());
    std::copy(value.begin(), value.end(), a.valuePtr());
    const Eigen::MatrixX2d x =
        solve_multigrid_bicgstab(a, rhs, kIterativeTolerance, kIterativeMaxIterations, guess);
    for (int v = 0; v < nv; ++v)
      if (row[v] >= 0) uv.row(v) = x.row(row[v]);
    return;
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(weights.neighbour.size() + n);
  for (int v = 0; v < nv; ++v) {
    if (row[v] < 0) continue;
    entries.emplace_back(row[v], row[v], 1.0);
    for (int k = weights.start[v]; k < weights.start[v + 1]; ++k) {
      const int j = weights.neighbour[k];
      if (row[j] >= 0)
        entries.emplace_back(row[v], row[j], -weights.weight[k]);
      else
        rhs.row(row[v]) += weights.weight[k] * uv.row(j);
    }
  }
  SparseMatrix a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  // Freed before the factorization, the triplets' pages (28 MB at 400k triangles) serve the
  // later stages instead of fresh ones, which the kernel must zero.
  std::vector<Eigen::Triplet<double>>().swap(entries);
  const Eigen::MatrixX2d x = solve_floater_system(a, rhs, solver);
  for (int v = 0; v < nv; ++v)
    if (row[v] >= 0) uv.row(v) = x.row(row[v]);
}

Eigen::MatrixX2d project(const DiskMesh& disk, const FloaterWeights& weights,
                         const Eigen::MatrixX2d& boundary_uv, LinearSolver solver) {
  const int nb = static_cast<int>(disk.boundary.size());
  if (boundary_uv.rows() != nb)
    throw InputError("boundary_uv has " + std::to_string(boundary_uv.rows()) +
                     " rows, expected one per boundary vertex (" + std::to_string(nb) + ")");
  if (!boundary_uv.allFinite()) throw InputError("boundary_uv has a NaN or infinite entry");
  Eigen::MatrixX2d uv = Eigen::MatrixX2d::Zero(disk.vertex_count(), 2);
  std::vector<char> free(disk.vertex_count(), 1);
  for (int i = 0; i < nb; ++i) {
    uv.row(disk.boundary[i]) = boundary_uv.row(i);
    free[disk.boundary[i]] = 0;
  }
  solve_free(disk, weights, free, uv, solver);
  return uv;
}

bool Ellipse::contains(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - centre;
  const double c = std::cos(angle), s = std::sin(angle);
  const double x = (c * d.x() + s * d.y()) / radii.x(), y = (-s * d.x() + c * d.y()) / radii.y();
  return x * x + y * y < 1;
}

int reproject(const DiskMesh& disk, const FloaterWeights& weights, const Ellipse& region,
              Eigen::MatrixX2d& uv, LinearSolver solver) {
  if (!(region.radii.x() > 0 && region.radii.y() > 0 && region.radii.allFinite() &&
        region.centre.allFinite() && std::isfinite(region.angle)))
    throw InputError(
        "the re-projection ellipse needs a finite centre and angle and positive, finite radii");
  check_sizes(disk, weights, uv);
  const int nv = disk.vertex_count();
  std::vector<char> inside(nv);
  for (int v = 0; v < nv; ++v) inside[v] = region.contains(uv.row(v).transpose());
  std::vector<char> free(nv, 0);
  int count = 0;
  for (int v = 0; v < nv; ++v) {
    if (!inside[v] || weights.row_size(v) == 0) continue;
    bool crossing = false;
    for (int k = weights.start[v]; k < weights.start[v + 1]; ++k)
      crossing |= !inside[weights.neighbour[k]];
    if (!crossing) {
      free[v] = 1;
      ++count;
    }
  }
  solve_free(disk, weights, free, uv, solver);
  return count;
}

RelaxStats relax(const DiskMesh& disk, const VertexStars& stars, const FloaterWeights& weights,
                 int steps, Eigen::MatrixX2d& uv) {
  if (steps < 0)
    throw InputError("relax needs a non-negative number of steps, got " + std::to_string(steps));
  check_sizes(disk, weights, uv);
  if (static_cast<int>(stars.start.size()) != disk.vertex_count() + 1)
    throw InputError("the stars are for " + std::to_string(stars.start.size() - 1) +
                     " vertices, the disk has " + std::to_string(disk.vertex_count()));
  double total = 0;
  for (const auto& t : disk.triangles)
    total += signed_area2(uv.row(t[0]), uv.row(t[1]), uv.row(t[2]));
  const double sign = total < 0 ? -1.0 : 1.0;
  RelaxStats stats;
  const int nv = disk.vertex_count();
  for (int step = 0; step < steps; ++step) {
    for (int v = 0; v < nv; ++v) {
      if (stars.on_boundary[v]) continue;
      Eigen::Vector2d target = Eigen::Vector2d::Zero();
      for (int k = weights.start[v]; k < weights.start[v + 1]; ++k)
        target += weights.weight[k] * uv.row(weights.neighbour[k]).transpose();
      const Eigen::Vector2d from = uv.row(v).transpose(), delta = target - from;
      if (delta.squaredNorm() == 0) continue;
      const int d = stars.degree(v);
      const int* ring = stars.begin(v);
      auto in_kernel = [&](const Eigen::Vector2d& p) {
        for (int j = 0; j < d; ++j)
          if (!(sign * signed_area2(p, uv.row(ring[j]), uv.row(ring[(j + 1) % d])) > 0))
            return false;
        return true;
      };
      double t = 1;
      int halvings = 0;
      while (halvings <= 30 && !in_kernel(from + t * delta)) {
        t /= 2;
        ++halvings;
      }
      if (halvings > 30) {
        ++stats.refused;
        continue;
      }
      uv.row(v) = (from + t * delta).transpose();
      ++stats.moves;
      stats.shortened += halvings > 0;
    }
  }
  return stats;
}

}  // namespace manifold_uv
