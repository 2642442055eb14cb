#include "manifold_uv/map/multigrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/project.h"
#include "manifold_uv/map/validity.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

// Floater's system of a disk with its boundary held at the given chart positions (the
// plane builder's), as solve_free builds it.
struct FloaterSystem {
  RowSparseMatrix a;
  Eigen::MatrixX2d rhs;
};

FloaterSystem floater_system(const FloaterWeights& w, const Eigen::MatrixX2d& fixed_uv) {
  const int nv = static_cast<int>(w.start.size()) - 1;
  std::vector<int> row(nv, -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (w.row_size(v) > 0) row[v] = n++;
  std::vector<Eigen::Triplet<double>> entries;
  FloaterSystem s;
  s.rhs = Eigen::MatrixX2d::Zero(n, 2);
  for (int v = 0; v < nv; ++v) {
    if (row[v] < 0) continue;
    entries.emplace_back(row[v], row[v], 1.0);
    for (int k = w.start[v]; k < w.start[v + 1]; ++k) {
      const int j = w.neighbour[k];
      if (row[j] >= 0)
        entries.emplace_back(row[v], row[j], -w.weight[k]);
      else
        s.rhs.row(row[v]) += w.weight[k] * fixed_uv.row(j);
    }
  }
  s.a.resize(n, n);
  s.a.setFromTriplets(entries.begin(), entries.end());
  s.a.makeCompressed();
  return s;
}

FloaterSystem grid_system(int cells) {
  const DiskMesh disk = testing::grid_disk(cells, 0.2, 0.4, 7);
  Eigen::MatrixX2d uv(disk.vertex_count(), 2);
  for (int v = 0; v < disk.vertex_count(); ++v) uv.row(v) = disk.positions[v].head<2>();
  return floater_system(floater_weights(disk), uv);
}

bool bitwise_equal(const Eigen::MatrixX2d& x, const Eigen::MatrixX2d& y) {
  return x.rows() == y.rows() &&
         std::memcmp(x.data(), y.data(), sizeof(double) * x.size()) == 0;
}

// The multigrid map against UMFPACK's LU on CGAL's two largest disks, as the plane builder
// splits them: within 1e-9 (measured: 1e-12 and less), so the same validity.
TEST(Multigrid, AgreesWithTheDirectSolveOnRealDisks) {
  const std::string dir = testing::cgal_meshes_dir();
  ASSERT_FALSE(dir.empty()) << "tests/cgal_data.py could not extract CGAL's meshes";
  for (const char* name : {"mannequin-devil.off", "lion-head.off"}) {
    SCOPED_TRACE(name);
    const PlaneMap direct =
        build_plane_map(testing::disk_of(testing::read_off_for_tests(dir + "/" + name)),
                        LinearSolver::umfpack);
    const PlaneMap multigrid =
        build_plane_map(testing::disk_of(testing::read_off_for_tests(dir + "/" + name)),
                        LinearSolver::multigrid);
    ASSERT_EQ(direct.uv.rows(), multigrid.uv.rows());
    const double difference = (multigrid.uv - direct.uv).cwiseAbs().maxCoeff();
    const FloaterSystem s = floater_system(direct.weights, direct.uv);
    MultigridSolveStats stats;
    solve_multigrid_bicgstab(s.a, s.rhs, kIterativeTolerance, kIterativeMaxIterations, {},
                             &stats);
    std::printf("%s: %d unknowns, %d levels, %d + %d iterations, largest |uv difference| to "
                "UMFPACK's %.2e\n",
                name, static_cast<int>(s.a.rows()), stats.levels, stats.iterations[0],
                stats.iterations[1], difference);
    EXPECT_GE(stats.levels, 2);
    EXPECT_LT(difference, 1e-9);
    const PlanarValidity a = check_unit_square_map(direct.disk, direct.uv);
    const PlanarValidity b = check_unit_square_map(multigrid.disk, multigrid.uv);
    EXPECT_TRUE(a.bijective);
    EXPECT_EQ(b.bijective, a.bijective);
    EXPECT_EQ(b.flipped_faces, a.flipped_faces);
  }
}

// Floater's linear reproduction (a planar disk keeps its own positions) through the
// multigrid solve, with several levels.
TEST(Multigrid, ReproducesAPlanarDisk) {
  const DiskMesh disk = testing::grid_disk(90, 0.2);
  const FloaterWeights w = floater_weights(disk);
  Eigen::MatrixX2d boundary(disk.boundary.size(), 2);
  for (std::size_t i = 0; i < disk.boundary.size(); ++i)
    boundary.row(i) = disk.positions[disk.boundary[i]].head<2>();
  const Eigen::MatrixX2d uv = project(disk, w, boundary, LinearSolver::multigrid);
  double worst = 0;
  for (int v = 0; v < disk.vertex_count(); ++v)
    worst = std::max(worst, (uv.row(v) - disk.positions[v].head<2>().transpose()).norm());
  EXPECT_LT(worst, 1e-10);
}

// The hierarchy coarsens (each level at most a third of the one above), one V-cycle used
// as a stationary iteration x ← x + M (b − a x) contracts the residual, and the contraction
// and BiCGSTAB's iteration count barely change while the grid grows eightfold (multigrid's
// point; measured: factors 0.48 and 0.55 per cycle, 9 and 10 iterations on 3.5k and 28.6k
// unknowns).
TEST(Multigrid, ConvergesIndependentlyOfTheMeshSize) {
  int iterations[2] = {0, 0};
  for (int size = 0; size < 2; ++size) {
    const FloaterSystem s = grid_system(size == 0 ? 60 : 170);
    const AggregationMultigrid hierarchy(s.a);
    ASSERT_GE(hierarchy.levels(), 3);
    for (int l = 1; l < hierarchy.levels(); ++l)
      EXPECT_LE(3 * hierarchy.size(l), hierarchy.size(l - 1));
    EXPECT_LT(hierarchy.operator_complexity(), 2.0);
    BlockVector x = BlockVector::Zero(s.a.rows(), 2), correction;
    const BlockVector b = s.rhs;
    double last = b.norm(), factor = 0;
    for (int cycle = 0; cycle < 8; ++cycle) {
      const BlockVector r = b - s.a * x;
      hierarchy.vcycle(r, correction);
      x += correction;
      const double now = (b - s.a * x).norm();
      factor = std::max(factor, now / last);
      last = now;
    }
    MultigridSolveStats stats;
    solve_multigrid_bicgstab(s.a, s.rhs, 1e-12, 200, {}, &stats);
    iterations[size] = std::max(stats.iterations[0], stats.iterations[1]);
    std::printf("%d levels (%d", hierarchy.levels(), hierarchy.size(0));
    for (int l = 1; l < hierarchy.levels(); ++l) std::printf(", %d", hierarchy.size(l));
    std::printf(" unknowns), operator complexity %.2f, worst residual factor per cycle %.3f, "
                "BiCGSTAB %d + %d iterations\n",
                hierarchy.operator_complexity(), factor, stats.iterations[0],
                stats.iterations[1]);
    EXPECT_LT(factor, 0.75);
  }
  EXPECT_LE(iterations[1], iterations[0] + 6);
}

// The same system solved twice, and through two hierarchies, gives the same bits; a warm
// start at the solution needs no iteration, and one near it fewer than from zero.
TEST(Multigrid, IsDeterministicAndWarmStarts) {
  const FloaterSystem s = grid_system(120);
  MultigridSolveStats cold, again, warm, near;
  const Eigen::MatrixX2d x = solve_multigrid_bicgstab(s.a, s.rhs, 1e-12, 200, {}, &cold);
  const Eigen::MatrixX2d y = solve_multigrid_bicgstab(s.a, s.rhs, 1e-12, 200, {}, &again);
  EXPECT_TRUE(bitwise_equal(x, y));
  EXPECT_EQ(cold.iterations[0], again.iterations[0]);
  const Eigen::MatrixX2d z = solve_multigrid_bicgstab(s.a, s.rhs, 1e-12, 200, x, &warm);
  EXPECT_EQ(warm.iterations[0] + warm.iterations[1], 0);
  EXPECT_TRUE(bitwise_equal(x, z));
  const Eigen::MatrixX2d start = x + 1e-6 * Eigen::MatrixX2d::Ones(x.rows(), 2);
  solve_multigrid_bicgstab(s.a, s.rhs, 1e-12, 200, start, &near);
  std::printf("iterations from zero %d + %d, from 1e-6 off %d + %d\n", cold.iterations[0],
              cold.iterations[1], near.iterations[0], near.iterations[1]);
  EXPECT_LT(near.iterations[0] + near.iterations[1], cold.iterations[0] + cold.iterations[1]);
  // Through solve_free, as the map uses it: the same bits twice.
  const DiskMesh disk = testing::grid_disk(80, 0.2, 0.4, 3);
  const FloaterWeights w = floater_weights(disk);
  Eigen::MatrixX2d boundary(disk.boundary.size(), 2);
  for (std::size_t i = 0; i < disk.boundary.size(); ++i)
    boundary.row(i) = disk.positions[disk.boundary[i]].head<2>();
  EXPECT_TRUE(bitwise_equal(project(disk, w, boundary, LinearSolver::multigrid),
                            project(disk, w, boundary, LinearSolver::multigrid)));
}

// Free vertices that put no weight on a fixed one (every row sums to zero: the constants
// are a null vector): small (one level, the dense LU) or large (the coarsest of several
// levels), the solve says the system is singular instead of returning a map.
TEST(Multigrid, ReportsASingularSystem) {
  for (int cells : {4, 100}) {
    SCOPED_TRACE(cells);
    FloaterSystem s = grid_system(cells);
    // Each row's weight on the fixed vertices goes to its diagonal's complement.
    for (int i = 0; i < s.a.outerSize(); ++i) {
      double off = 0;
      for (RowSparseMatrix::InnerIterator it(s.a, i); it; ++it)
        if (it.col() != i) off += it.value();
      for (RowSparseMatrix::InnerIterator it(s.a, i); it; ++it)
        if (it.col() == i) it.valueRef() = -off;
    }
    try {
      solve_multigrid_bicgstab(s.a, s.rhs, 1e-12, 200);
      ADD_FAILURE() << "solved a singular system";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      std::printf("%d cells: %s\n", cells, e.what());
      EXPECT_NE(what.find("singular"), std::string::npos) << what;
    }
  }
  // The 3-unknown system of project_test's singular case, through solve_floater_system.
  Eigen::SparseMatrix<double> a(3, 3);
  std::vector<Eigen::Triplet<double>> entries = {
      {0, 0, 1}, {0, 1, -1}, {1, 0, -1}, {1, 1, 1}, {2, 2, 1}};
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixX2d rhs(3, 2);
  rhs << 0.5, 0, 0, 0, 0.5, 0.25;
  try {
    solve_floater_system(a, rhs, LinearSolver::multigrid);
    ADD_FAILURE() << "solved a singular system";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
  }
}

// Too few iterations: the error names the column, the residual reached and the limit.
TEST(Multigrid, ReportsWhenItDoesNotConverge) {
  const FloaterSystem s = grid_system(60);
  try {
    solve_multigrid_bicgstab(s.a, s.rhs, 1e-12, 1);
    ADD_FAILURE() << "one iteration reached a relative residual of 1e-12";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    std::printf("%s\n", e.what());
    EXPECT_NE(what.find("did not converge"), std::string::npos) << what;
    EXPECT_NE(what.find("after 1 iterations (limit 1"), std::string::npos) << what;
  }
}

TEST(Multigrid, RejectsBadInput) {
  const FloaterSystem s = grid_system(10);
  const int n = static_cast<int>(s.a.rows());
  EXPECT_THROW(solve_multigrid_bicgstab(s.a, s.rhs, 0, 10), InputError);
  EXPECT_THROW(solve_multigrid_bicgstab(s.a, s.rhs, 1, 10), InputError);
  EXPECT_THROW(solve_multigrid_bicgstab(s.a, s.rhs, 1e-12, 0), InputError);
  EXPECT_THROW(solve_multigrid_bicgstab(s.a, Eigen::MatrixX2d::Zero(n + 1, 2), 1e-12, 10),
               InputError);
  EXPECT_THROW(solve_multigrid_bicgstab(s.a, s.rhs, 1e-12, 10, Eigen::MatrixX2d::Zero(n - 1, 2)),
               InputError);
  EXPECT_THROW(solve_floater_system(Eigen::SparseMatrix<double>(s.a), s.rhs,
                                    LinearSolver::multigrid, 10, Eigen::MatrixX2d::Zero(2, 2)),
               InputError);
  RowSparseMatrix wide(3, 4);
  EXPECT_THROW(AggregationMultigrid{wide}, InputError);
  // A zero on the diagonal: the message names the row.
  RowSparseMatrix zero_diagonal = s.a;
  zero_diagonal.coeffRef(5, 5) = 0;
  try {
    AggregationMultigrid hierarchy(zero_diagonal);
    ADD_FAILURE() << "accepted a zero diagonal entry";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("row 5"), std::string::npos) << e.what();
  }
  RowSparseMatrix uncompressed = s.a;
  uncompressed.coeffRef(0, n - 1) = -1e-3;  // a new entry leaves the matrix uncompressed
  ASSERT_FALSE(uncompressed.isCompressed());
  EXPECT_THROW(AggregationMultigrid{uncompressed}, InputError);
  BlockVector x;
  EXPECT_THROW(AggregationMultigrid(s.a).vcycle(BlockVector::Zero(n + 2, 2), x), InputError);
}

}  // namespace
}  // namespace manifold_uv
