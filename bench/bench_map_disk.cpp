// The mesh -> plane map of a generated 400k-triangle disk (a subdivided grid with a perturbed,
// lifted interior, and an ear): prints seconds per stage, the three sparse solvers side by side,
// and the peak resident memory. Usage: bench_map_disk [cells per side, default 448].
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "manifold_uv/huge_pages.h"
#include "manifold_uv/map/condition_split.h"
#include "manifold_uv/map/distortion.h"
#include "manifold_uv/map/floater_weights.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/project.h"
#include "manifold_uv/map/stretch_relax.h"
#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include "manifold_uv/map/validity.h"

using namespace manifold_uv;

// BiCGSTAB's preconditioner: a CHOLMOD factor of the symmetric part (A + Aᵀ)/2 of Floater's
// matrix (the speed experiment of issue 4, item 7).
class SymmetricPartPreconditioner {
 public:
  SymmetricPartPreconditioner() = default;
  template <typename M>
  SymmetricPartPreconditioner& analyzePattern(const M&) { return *this; }
  template <typename M>
  SymmetricPartPreconditioner& factorize(const M& a) { return compute(a); }
  template <typename M>
  SymmetricPartPreconditioner& compute(const M& a) {
    // The symmetric part itself is indefinite (CHOLMOD says so on the 400k disk); take its
    // off-diagonal entries and a diagonal that makes every row weakly dominant, plus the
    // row's weight on fixed vertices: a symmetric M-matrix, positive definite.
    const Eigen::SparseMatrix<double> full(a);
    Eigen::SparseMatrix<double> off = 0.5 * (full + Eigen::SparseMatrix<double>(full.transpose()));
    off.prune([](int r, int c, double) { return r != c; });
    Eigen::VectorXd fixed_part = Eigen::VectorXd::Zero(full.rows());
    for (int k = 0; k < full.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(full, k); it; ++it)
        fixed_part[it.row()] += it.value();  // row sum of A: the weight on fixed vertices
    Eigen::VectorXd diag = fixed_part;
    for (int k = 0; k < off.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(off, k); it; ++it) diag[it.row()] -= it.value();
    Eigen::SparseMatrix<double> s = off;
    for (int i = 0; i < s.rows(); ++i) s.coeffRef(i, i) = diag[i] + (i == 0 ? 0.0 : 0.0);
    llt_.compute(s);
    return *this;
  }
  template <typename R>
  Eigen::VectorXd solve(const R& b) const { return llt_.solve(b); }
  Eigen::ComputationInfo info() const { return llt_.info(); }

 private:
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> llt_;
};

static double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Wall and CPU seconds since construction; the machine is shared, so CPU time is the
// steadier figure.
struct Stopwatch {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = cpu_seconds();
  double wall_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  }
  double cpu_seconds_() const { return cpu_seconds() - cpu; }
};

static double peak_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

int main(int argc, char** argv) {
  use_huge_pages(argv);
  const int n = argc > 1 ? std::atoi(argv[1]) : 448;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::vector<Eigen::Vector3d> positions;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = double(i) / n, y = double(j) / n;
      if (i > 0 && i < n && j > 0 && j < n) x += jitter(rng) / n, y += jitter(rng) / n;
      positions.push_back({x, y, 0.5 * std::sin(3 * M_PI * x) * std::sin(2 * M_PI * y)});
    }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(2ull * n * n);
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2) {
        triangles.push_back({a, b, c});
        triangles.push_back({a, c, d});
      } else {
        triangles.push_back({a, b, d});
        triangles.push_back({b, c, d});
      }
    }
  // An ear below the middle of the bottom side, for the condition split to cure.
  positions.push_back({(n / 2 + 0.5) / n, -0.5 / n, 0});
  triangles.push_back({id(n / 2, 0), static_cast<int>(positions.size()) - 1, id(n / 2 + 1, 0)});
  std::printf("disk: %zu vertices, %zu triangles\n", positions.size(), triangles.size());

  Stopwatch t0;
  const DiskMesh disk = make_disk(positions, triangles);
  std::printf("disk mesh (validation, loop)   %.3f s (CPU %.3f s), %zu boundary vertices\n",
              t0.wall_seconds(), t0.cpu_seconds_(), disk.boundary.size());

  t0 = Stopwatch();
  const VertexStars stars = vertex_stars(disk);
  const double t_stars = t0.cpu_seconds_();
  t0 = Stopwatch();
  const FloaterWeights weights = floater_weights(disk, stars);
  std::printf(
      "stars CPU %.3f s, Floater weights %.3f s (CPU %.3f s) (fallbacks: %d mean-value, %d "
      "uniform)\n",
      t_stars, t0.wall_seconds(), t0.cpu_seconds_(), weights.mean_value_fallbacks,
      weights.uniform_fallbacks);

  const int nb = static_cast<int>(disk.boundary.size());
  t0 = Stopwatch();
  const ConditionSplit split = condition_split(disk, {0, nb / 4, nb / 2, 3 * nb / 4});
  std::printf("condition split               %.3f s (CPU %.3f s) (%d dividing edges, %d ears)\n",
              t0.wall_seconds(), t0.cpu_seconds_(), split.dividing_edges, split.ears);

  t0 = Stopwatch();
  PlaneMap map = build_plane_map(disk);
  std::printf("plane builder, all stages     %.3f s (CPU %.3f s) (%d dividing edges split)\n",
              t0.wall_seconds(), t0.cpu_seconds_(), map.dividing_edges);
  std::printf("peak resident memory so far    %.0f MiB\n", peak_mib());

  Eigen::MatrixX2d boundary_uv(map.disk.boundary.size(), 2);
  for (std::size_t i = 0; i < map.disk.boundary.size(); ++i)
    boundary_uv.row(i) = map.uv.row(map.disk.boundary[i]);
  const char* names[] = {"UMFPACK LU", "Eigen SparseLU", "BiCGSTAB + ILUT"};
  for (LinearSolver solver :
       {LinearSolver::umfpack, LinearSolver::sparse_lu, LinearSolver::bicgstab}) {
    t0 = Stopwatch();
    const Eigen::MatrixX2d uv = project(map.disk, map.weights, boundary_uv, solver);
    std::printf("solve, %-16s      %.3f s (CPU %.3f s), largest difference to UMFPACK's %.2e\n",
                names[static_cast<int>(solver)], t0.wall_seconds(), t0.cpu_seconds_(),
                (uv - map.uv).cwiseAbs().maxCoeff());
  }

  t0 = Stopwatch();
  const PlanarValidity validity = check_unit_square_map(map.disk, map.uv);
  std::printf(
      "validity                      %.3f s (CPU %.3f s): bijective %d, flipped %d, area error "
      "%.2e, "
      "smallest area %.2e\n",
      t0.wall_seconds(), t0.cpu_seconds_(), validity.bijective, validity.flipped_faces,
      validity.area_error, validity.smallest_area);
  t0 = Stopwatch();
  const Distortion d = plane_distortion(map.disk, map.uv);
  std::printf(
      "distortion                    %.3f s (CPU %.3f s): area_rms %.4f, area_max %.3f, conformal "
      "mean %.4f max %.3f, stretch L2 %.4f Linf %.3f\n",
      t0.wall_seconds(), t0.cpu_seconds_(), d.area_rms, d.area_max, d.conformal_mean,
      d.conformal_max, d.stretch_l2, d.stretch_linf);

  t0 = Stopwatch();
  Ellipse region;
  region.radii = {0.3, 0.2};
  const int solved = reproject(map.disk, map.weights, region, map.uv);
  std::printf("re-projection                 %.3f s (CPU %.3f s) (%d vertices)\n",
              t0.wall_seconds(), t0.cpu_seconds_(), solved);
  t0 = Stopwatch();
  const RelaxStats relaxed = relax(map.disk, vertex_stars(map.disk), map.weights, 5, map.uv);
  std::printf(
      "relax, 5 sweeps               %.3f s (CPU %.3f s) (%d moves, %d shortened, %d refused)\n",
      t0.wall_seconds(), t0.cpu_seconds_(), relaxed.moves, relaxed.shortened, relaxed.refused);

  // The relax parameterize() runs after the plane map (MapOptions defaults: one re-projection
  // with Yoshizawa's stretch weights, five kernel-bounded sweeps).
  t0 = Stopwatch();
  Eigen::MatrixX2d relaxed_uv = project(map.disk, map.weights, boundary_uv);
  const StretchRelaxStats sr = stretch_relax(map.disk, map.weights, {1, 5}, relaxed_uv);
  const Distortion dr = plane_distortion(map.disk, relaxed_uv);
  std::printf(
      "stretch relax (1 re-projection, 5 sweeps) %.3f s (CPU %.3f s): stretch L2 %.4f -> %.4f, "
      "area_rms %.4f -> %.4f, conformal mean %.4f -> %.4f, bijective %d\n",
      t0.wall_seconds(), t0.cpu_seconds_(), sr.stretch_before, sr.stretch_after, d.area_rms,
      dr.area_rms, d.conformal_mean, dr.conformal_mean,
      check_unit_square_map(map.disk, relaxed_uv).bijective);

  // Speed experiment: BiCGSTAB preconditioned by a CHOLMOD factor of the symmetric part,
  // from a zero and from a near guess (the map before a re-projection round).
  {
    std::vector<int> row(map.disk.vertex_count(), -1);
    int n = 0;
    for (int v = 0; v < map.disk.vertex_count(); ++v)
      if (map.weights.row_size(v) > 0) row[v] = n++;
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
    for (int v = 0; v < map.disk.vertex_count(); ++v) {
      if (row[v] < 0) continue;
      entries.emplace_back(row[v], row[v], 1.0);
      for (int k = map.weights.start[v]; k < map.weights.start[v + 1]; ++k) {
        const int j = map.weights.neighbour[k];
        if (row[j] >= 0) entries.emplace_back(row[v], row[j], -map.weights.weight[k]);
        else rhs.row(row[v]) += map.weights.weight[k] * boundary_uv.row(std::find(map.disk.boundary.begin(), map.disk.boundary.end(), j) - map.disk.boundary.begin());
      }
    }
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::MatrixX2d reference(n, 2);
    for (int v = 0; v < map.disk.vertex_count(); ++v)
      if (row[v] >= 0) reference.row(row[v]) = map.uv.row(v);
    t0 = Stopwatch();
    Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, SymmetricPartPreconditioner> it;
    it.setTolerance(1e-12);
    it.setMaxIterations(300);
    it.compute(a);
    const double t_factor = t0.cpu_seconds_();
    Eigen::MatrixX2d x(n, 2);
    int iterations = 0;
    for (int c = 0; c < 2; ++c) {
      x.col(c) = it.solve(rhs.col(c));
      iterations += static_cast<int>(it.iterations());
    }
    std::printf(
        "BiCGSTAB + CHOLMOD(sym. M-matrix) %.3f s (CPU %.3f s, factor %.3f s), %d iterations "
        "for both columns (at most 300 each), largest difference to UMFPACK's %.2e\n",
        t0.wall_seconds(), t0.cpu_seconds_(), t_factor, iterations,
        (x - reference).cwiseAbs().maxCoeff());
  }
  std::printf("peak resident memory          %.0f MiB\n", peak_mib());
  return validity.bijective ? 0 : 1;
}
