// The mesh -> plane map of a generated 400k-triangle disk (a subdivided grid with a perturbed,
// lifted interior, and an ear) or of a triangle OFF disk (bench/disk_meshes.py's): prints
// seconds per stage, the sparse solvers side by side on the same system, and the peak
// resident memory. Usage: bench_map_disk [cells per side, default 448 | DISK.off] [repeats of
// each solve, default 1].
#include <sys/resource.h>

#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "manifold_uv/huge_pages.h"
#include "manifold_uv/map/condition_split.h"
#include "manifold_uv/map/distortion.h"
#include "manifold_uv/map/floater_weights.h"
#include "manifold_uv/map/multigrid.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/project.h"
#include "manifold_uv/map/stretch_relax.h"
#include "manifold_uv/map/validity.h"

using namespace manifold_uv;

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
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 1;
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> triangles;
  if (argc > 1 && std::strstr(argv[1], ".off")) {
    std::ifstream in(argv[1]);
    std::string magic;
    int nv = 0, nf = 0, ne = 0;
    in >> magic >> nv >> nf >> ne;
    positions.resize(nv);
    for (auto& p : positions) in >> p.x() >> p.y() >> p.z();
    triangles.resize(nf);
    for (auto& t : triangles) {
      int corners = 0;
      in >> corners >> t[0] >> t[1] >> t[2];
      if (!in || corners != 3) {
        std::fprintf(stderr, "%s: not a triangle OFF file\n", argv[1]);
        return 2;
      }
    }
  } else {
    const int n = argc > 1 ? std::atoi(argv[1]) : 448;
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        double x = double(i) / n, y = double(j) / n;
        if (i > 0 && i < n && j > 0 && j < n) x += jitter(rng) / n, y += jitter(rng) / n;
        positions.push_back({x, y, 0.5 * std::sin(3 * M_PI * x) * std::sin(2 * M_PI * y)});
      }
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
  }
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
  {
    Stopwatch t;
    const PlaneMap mg = build_plane_map(disk, LinearSolver::multigrid);
    std::printf("plane builder, multigrid      %.3f s (CPU %.3f s), largest |uv difference| %.2e\n",
                t.wall_seconds(), t.cpu_seconds_(), (mg.uv - map.uv).cwiseAbs().maxCoeff());
  }

  Eigen::MatrixX2d boundary_uv(map.disk.boundary.size(), 2);
  for (std::size_t i = 0; i < map.disk.boundary.size(); ++i)
    boundary_uv.row(i) = map.uv.row(map.disk.boundary[i]);
  // The system the plane builder solved, built once, and every solver on it.
  std::vector<int> row(map.disk.vertex_count(), -1);
  int unknowns = 0;
  for (int v = 0; v < map.disk.vertex_count(); ++v)
    if (map.weights.row_size(v) > 0) row[v] = unknowns++;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(unknowns, 2), reference(unknowns, 2);
  for (int v = 0; v < map.disk.vertex_count(); ++v) {
    if (row[v] < 0) continue;
    reference.row(row[v]) = map.uv.row(v);
    entries.emplace_back(row[v], row[v], 1.0);
    for (int k = map.weights.start[v]; k < map.weights.start[v + 1]; ++k) {
      const int j = map.weights.neighbour[k];
      if (row[j] >= 0)
        entries.emplace_back(row[v], row[j], -map.weights.weight[k]);
      else
        rhs.row(row[v]) += map.weights.weight[k] * map.uv.row(j);
    }
  }
  Eigen::SparseMatrix<double> a(unknowns, unknowns);
  a.setFromTriplets(entries.begin(), entries.end());
  std::printf("Floater system: %d unknowns, %ld entries\n", unknowns, (long)a.nonZeros());
  // Each solver `repeats` times; the least wall and CPU time count (others share the machine).
  auto timed = [&](const char* name, auto&& solve) {
    double wall = 1e300, cpu = 1e300, difference = 0;
    for (int r = 0; r < repeats; ++r) {
      Stopwatch t;
      const Eigen::MatrixX2d x = solve();
      wall = std::min(wall, t.wall_seconds());
      cpu = std::min(cpu, t.cpu_seconds_());
      difference = (x - reference).cwiseAbs().maxCoeff();
    }
    std::printf("solve, %-28s %.3f s (CPU %.3f s), largest difference to the map's %.2e\n", name,
                wall, cpu, difference);
  };
  timed("UMFPACK LU, auto strategy", [&] {
    Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(a);
    return Eigen::MatrixX2d(lu.solve(rhs));
  });
  const char* names[] = {"UMFPACK LU, symmetric", "Eigen SparseLU", "BiCGSTAB + ILUT",
                         "BiCGSTAB + CHOLMOD(sym.)", "BiCGSTAB + multigrid"};
  {
    const RowSparseMatrix row_major = a;
    MultigridSolveStats stats;
    Stopwatch t;
    const AggregationMultigrid hierarchy(row_major);
    const double setup = t.cpu_seconds_();
    solve_multigrid_bicgstab(row_major, rhs, kIterativeTolerance, kIterativeMaxIterations, {},
                             &stats);
    std::printf("multigrid: %d levels (", hierarchy.levels());
    for (int l = 0; l < hierarchy.levels(); ++l)
      std::printf("%s%d", l ? ", " : "", hierarchy.size(l));
    std::printf(" unknowns), operator complexity %.2f, setup CPU %.3f s, %d + %d iterations, "
                "relative residuals %.1e %.1e\n",
                hierarchy.operator_complexity(), setup, stats.iterations[0], stats.iterations[1],
                stats.residual[0], stats.residual[1]);
  }
  for (LinearSolver solver : {LinearSolver::multigrid, LinearSolver::umfpack,
                              LinearSolver::cholmod_bicgstab, LinearSolver::sparse_lu,
                              LinearSolver::bicgstab})
    timed(names[static_cast<int>(solver)], [&] { return solve_floater_system(a, rhs, solver); });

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

  std::printf("peak resident memory          %.0f MiB\n", peak_mib());
  return validity.bijective ? 0 : 1;
}
