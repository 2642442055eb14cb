#include "manifold_uv/map/project.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "manifold_uv/error.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/validity.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

Eigen::MatrixX2d own_boundary(const DiskMesh& disk) {
  Eigen::MatrixX2d b(disk.boundary.size(), 2);
  for (std::size_t i = 0; i < disk.boundary.size(); ++i)
    b.row(i) = disk.positions[disk.boundary[i]].head<2>().transpose();
  return b;
}

// Tutte's uniform weights, a valid map different from Floater's.
FloaterWeights uniform_weights(const DiskMesh& disk) {
  const VertexStars stars = vertex_stars(disk);
  FloaterWeights w;
  w.start.assign(disk.vertex_count() + 1, 0);
  for (int v = 0; v < disk.vertex_count(); ++v) {
    if (!stars.on_boundary[v])
      for (const int* it = stars.begin(v); it != stars.end(v); ++it) {
        w.neighbour.push_back(*it);
        w.weight.push_back(1.0 / stars.degree(v));
      }
    w.start[v + 1] = static_cast<int>(w.neighbour.size());
  }
  return w;
}

// Largest |x_v - sum_j w_vj x_j| over the vertices with free[v].
double residual(const FloaterWeights& w, const Eigen::MatrixX2d& uv,
                const std::vector<char>& free) {
  double worst = 0;
  for (int v = 0; v + 1 < static_cast<int>(w.start.size()); ++v) {
    if (!free[v] || !w.row_size(v)) continue;
    Eigen::RowVector2d c = Eigen::RowVector2d::Zero();
    for (int k = w.start[v]; k < w.start[v + 1]; ++k) c += w.weight[k] * uv.row(w.neighbour[k]);
    worst = std::max(worst, (c - uv.row(v)).norm());
  }
  return worst;
}

TEST(Project, PlanarDiskWithConvexBoundaryIsReproduced) {
  // Floater's linear reproduction: a planar disk fixed at its own convex boundary maps to
  // itself, whatever the solver.
  const DiskMesh disk = testing::grid_disk(40, 0.2, 0, 11);
  const FloaterWeights w = floater_weights(disk);
  for (LinearSolver solver : {LinearSolver::umfpack, LinearSolver::sparse_lu,
                              LinearSolver::bicgstab, LinearSolver::cholmod_bicgstab}) {
    const Eigen::MatrixX2d uv = project(disk, w, own_boundary(disk), solver);
    double worst = 0;
    for (int v = 0; v < disk.vertex_count(); ++v)
      worst = std::max(worst, (uv.row(v).transpose() - disk.positions[v].head<2>()).norm());
    EXPECT_LT(worst, 1e-9) << "solver " << static_cast<int>(solver);
    std::printf("solver %d: largest reproduction error %.3g\n", static_cast<int>(solver), worst);
  }
}

TEST(Project, RejectsABadBoundary) {
  const DiskMesh disk = testing::grid_disk(4, 0.2);
  const FloaterWeights w = floater_weights(disk);
  EXPECT_THROW(project(disk, w, Eigen::MatrixX2d::Zero(3, 2)), InputError);
  Eigen::MatrixX2d b = own_boundary(disk);
  b(2, 1) = NAN;
  EXPECT_THROW(project(disk, w, b), InputError);
  // solve_free: a boundary vertex cannot be free, and sizes must match the disk.
  Eigen::MatrixX2d uv = Eigen::MatrixX2d::Zero(disk.vertex_count(), 2);
  std::vector<char> free(disk.vertex_count(), 0);
  free[disk.boundary[0]] = 1;
  EXPECT_THROW(solve_free(disk, w, free, uv), InputError);
  EXPECT_THROW(solve_free(disk, w, std::vector<char>(3, 0), uv), InputError);
  EXPECT_THROW(project(disk, floater_weights(testing::grid_disk(3, 0)), own_boundary(disk)),
               InputError);
}

TEST(Reproject, ResolvesInsideTheEllipseAndKeepsTheMapValid) {
  const DiskMesh disk = testing::grid_disk(24, 0.2, 0.6, 5);
  Eigen::MatrixX2d uv = project(disk, uniform_weights(disk), own_boundary(disk));
  ASSERT_TRUE(check_unit_square_map(disk, uv).bijective);
  const Eigen::MatrixX2d before = uv;
  const FloaterWeights w = floater_weights(disk);
  Ellipse region;
  region.centre = {0.45, 0.55};
  region.radii = {0.35, 0.2};
  region.angle = 0.5;
  const int solved = reproject(disk, w, region, uv);
  EXPECT_GT(solved, 50);
  std::vector<char> free(disk.vertex_count());
  int moved = 0, kept = 0;
  for (int v = 0; v < disk.vertex_count(); ++v) {
    const bool changed = (uv.row(v) - before.row(v)).norm() > 0;
    moved += changed;
    // A moved vertex is inside, and so are its neighbours.
    if (changed) {
      EXPECT_TRUE(region.contains(before.row(v).transpose())) << "vertex " << v;
      free[v] = 1;
    } else {
      ++kept;
    }
  }
  EXPECT_EQ(moved, solved);
  EXPECT_GT(kept, 0);
  EXPECT_LT(residual(w, uv, free), 1e-12);
  EXPECT_GT(residual(w, before, free), 1e-4);
  const PlanarValidity after = check_unit_square_map(disk, uv);
  EXPECT_TRUE(after.bijective);
  EXPECT_EQ(after.flipped_faces, 0);

  region.radii = {0.0, 1};
  EXPECT_THROW(reproject(disk, w, region, uv), InputError);
  region.radii = {0.2, NAN};
  EXPECT_THROW(reproject(disk, w, region, uv), InputError);
  Eigen::MatrixX2d short_uv = uv.topRows(3);
  region.radii = {0.2, 0.2};
  EXPECT_THROW(reproject(disk, w, region, short_uv), InputError);
}

TEST(Relax, MovesTowardFloatersMapAndKeepsItValid) {
  const DiskMesh disk = testing::grid_disk(24, 0.2, 0.6, 9);
  const VertexStars stars = vertex_stars(disk);
  const FloaterWeights w = floater_weights(disk, stars);
  Eigen::MatrixX2d uv = project(disk, uniform_weights(disk), own_boundary(disk));
  std::vector<char> interior(disk.vertex_count());
  for (int v = 0; v < disk.vertex_count(); ++v) interior[v] = !stars.on_boundary[v];
  const double start = residual(w, uv, interior);
  const RelaxStats stats = relax(disk, stars, w, 20, uv);
  EXPECT_GT(stats.moves, 0);
  EXPECT_LT(residual(w, uv, interior), 0.5 * start);
  const PlanarValidity after = check_unit_square_map(disk, uv);
  EXPECT_TRUE(after.bijective);
  EXPECT_EQ(after.flipped_faces, 0);
  EXPECT_THROW(relax(disk, stars, w, -1, uv), InputError);
  Eigen::MatrixX2d short_uv = uv.topRows(3);
  EXPECT_THROW(relax(disk, stars, w, 1, short_uv), InputError);
  const DiskMesh other = testing::grid_disk(3, 0);
  EXPECT_THROW(relax(disk, stars, floater_weights(other), 1, uv), InputError);
  EXPECT_THROW(relax(disk, vertex_stars(other), w, 1, uv), InputError);
  EXPECT_THROW(reproject(disk, floater_weights(other), Ellipse(), uv), InputError);
}

TEST(Relax, StopsAtTheKernelOfANonConvexStar) {
  // A fan round vertex 0 whose rim is an arrow head with its notch at (-0.2, 0): the kernel
  // on the axis is -0.2 < x < 2, the weighted centroid (-0.962, 0) lies in the rim's hull
  // but not in the kernel, so the full step would fold two triangles and relax must
  // shorten it (to 1/8: x = -0.12).
  std::vector<Eigen::Vector3d> p{{0, 0, 0}, {-1, -1, 0}, {2, 0, 0}, {-1, 1, 0}, {-0.2, 0, 0}};
  // Vertex 4 sits in the arrow's notch; the fan goes 1 -> 2 -> 3 -> 4 -> 1 round vertex 0.
  const DiskMesh disk = make_disk(p, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}});
  const VertexStars stars = vertex_stars(disk);
  FloaterWeights w;
  w.start = {0, 4, 4, 4, 4, 4};
  w.neighbour = {1, 2, 3, 4};
  w.weight = {0.49, 0.01, 0.49, 0.01};
  Eigen::MatrixX2d uv(5, 2);
  for (int v = 0; v < 5; ++v) uv.row(v) = p[v].head<2>().transpose();
  const RelaxStats stats = relax(disk, stars, w, 1, uv);
  EXPECT_EQ(stats.moves, 1);
  EXPECT_EQ(stats.shortened, 1);
  EXPECT_NEAR(uv(0, 0), -0.962 / 8, 1e-12);
  EXPECT_NEAR(uv(0, 1), 0, 1e-12);
  for (const auto& t : disk.triangles)
    EXPECT_GT(signed_area2(uv.row(t[0]), uv.row(t[1]), uv.row(t[2])), 0);
}

// The iterative solve against UMFPACK's LU on CGAL's two largest disks, split as the plane
// builder splits them: the same map to round-off, so the same validity.
TEST(Project, PreconditionedBicgstabAgreesWithTheDirectSolveOnRealDisks) {
  const std::string dir = testing::cgal_meshes_dir();
  ASSERT_FALSE(dir.empty()) << "tests/cgal_data.py could not extract CGAL's meshes";
  for (const char* name : {"mannequin-devil.off", "lion-head.off"}) {
    SCOPED_TRACE(name);
    const PlaneMap map =
        build_plane_map(testing::disk_of(testing::read_off_for_tests(dir + "/" + name)));
    Eigen::MatrixX2d boundary(map.disk.boundary.size(), 2);
    for (std::size_t i = 0; i < map.disk.boundary.size(); ++i)
      boundary.row(i) = map.uv.row(map.disk.boundary[i]);
    const Eigen::MatrixX2d uv =
        project(map.disk, map.weights, boundary, LinearSolver::cholmod_bicgstab);
    const double difference = (uv - map.uv).cwiseAbs().maxCoeff();
    std::printf("%s: %d vertices, largest |uv difference| to UMFPACK's %.2e\n", name,
                map.disk.vertex_count(), difference);
    EXPECT_LT(difference, 1e-9);
    std::vector<char> free(map.disk.vertex_count(), 1);
    for (int v : map.disk.boundary) free[v] = 0;
    EXPECT_LT(residual(map.weights, uv, free), 1e-10);
    const PlanarValidity direct = check_unit_square_map(map.disk, map.uv);
    const PlanarValidity iterative = check_unit_square_map(map.disk, uv);
    EXPECT_TRUE(direct.bijective);
    EXPECT_EQ(iterative.bijective, direct.bijective);
    EXPECT_EQ(iterative.flipped_faces, direct.flipped_faces);
  }
}

// Two free vertices that weigh only each other: a's block [1 -1; -1 1] is singular. Every solver
// says so instead of returning a map.
TEST(Project, EverySolverReportsASingularSystem) {
  Eigen::SparseMatrix<double> a(3, 3);
  std::vector<Eigen::Triplet<double>> entries = {
      {0, 0, 1}, {0, 1, -1}, {1, 0, -1}, {1, 1, 1}, {2, 2, 1}};
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixX2d rhs(3, 2);
  rhs << 0.5, 0, 0, 0, 0.5, 0.25;
  for (LinearSolver solver :
       {LinearSolver::umfpack, LinearSolver::sparse_lu, LinearSolver::cholmod_bicgstab}) {
    try {
      solve_floater_system(a, rhs, solver);
      ADD_FAILURE() << "solver " << static_cast<int>(solver) << " solved a singular system";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      std::printf("solver %d: %s\n", static_cast<int>(solver), e.what());
      EXPECT_NE(what.find("singular"), std::string::npos) << what;
    }
  }
}

// A well-posed disk with too few iterations allowed: the error names the residual reached
// and the limit, and the uv is not returned.
TEST(Project, PreconditionedBicgstabReportsWhenItDoesNotConverge) {
  const DiskMesh disk = testing::grid_disk(60, 0.2, 0.4, 5);
  const FloaterWeights w = floater_weights(disk);
  std::vector<int> row(disk.vertex_count(), -1);
  int n = 0;
  for (int v = 0; v < disk.vertex_count(); ++v)
    if (w.row_size(v) > 0) row[v] = n++;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
  for (int v = 0; v < disk.vertex_count(); ++v) {
    if (row[v] < 0) continue;
    entries.emplace_back(row[v], row[v], 1.0);
    for (int k = w.start[v]; k < w.start[v + 1]; ++k) {
      const int j = w.neighbour[k];
      if (row[j] >= 0)
        entries.emplace_back(row[v], row[j], -w.weight[k]);
      else
        rhs.row(row[v]) += w.weight[k] * disk.positions[j].head<2>().transpose();
    }
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  // Enough iterations: converges, and agrees with the LU.
  const Eigen::MatrixX2d lu = solve_floater_system(a, rhs, LinearSolver::umfpack);
  const Eigen::MatrixX2d it = solve_floater_system(a, rhs, LinearSolver::cholmod_bicgstab);
  EXPECT_LT((it - lu).cwiseAbs().maxCoeff(), 1e-10);
  try {
    solve_floater_system(a, rhs, LinearSolver::cholmod_bicgstab, 1);
    ADD_FAILURE() << "one iteration reached a relative residual of 1e-12";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    std::printf("%s\n", e.what());
    EXPECT_NE(what.find("did not converge"), std::string::npos) << what;
    EXPECT_NE(what.find("after 1 iterations (limit 1"), std::string::npos) << what;
  }
  EXPECT_THROW(solve_floater_system(a, rhs, LinearSolver::cholmod_bicgstab, 0), InputError);
  EXPECT_THROW(solve_floater_system(a, Eigen::MatrixX2d::Zero(n + 1, 2), LinearSolver::umfpack),
               InputError);
}

}  // namespace
}  // namespace manifold_uv
