#include "manifold_uv/map/project.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>
#include <cmath>
#include <stdexcept>
#include <string>

#include "manifold_uv/error.h"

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

template <typename Solver>
Eigen::MatrixX2d factor_and_solve(Solver& solver, const Eigen::SparseMatrix<double>& a,
                                  const Eigen::MatrixX2d& rhs) {
  solver.compute(a);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("the Floater matrix could not be factored");
  Eigen::MatrixX2d x = solver.solve(rhs);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("the Floater system could not be solved");
  return x;
}

}  // namespace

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
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(weights.neighbour.size() + n);
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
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
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixX2d x;
  if (solver == LinearSolver::umfpack) {
    Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
    x = factor_and_solve(lu, a, rhs);
  } else if (solver == LinearSolver::sparse_lu) {
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    x = factor_and_solve(lu, a, rhs);
  } else {
    Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::IncompleteLUT<double>> it;
    it.setTolerance(1e-14);
    it.setMaxIterations(20000);
    x = factor_and_solve(it, a, rhs);
  }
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
