// Every CGAL disk maps onto the plane's square as a bijection (§5.4.1, checked as §5.3 says).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "manifold_uv/map/distortion.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/project.h"
#include "manifold_uv/map/validity.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

// Faces with two boundary edges, the ears of the input disk whatever the corners.
int two_boundary_edge_faces(const DiskMesh& disk) {
  const VertexStars stars = vertex_stars(disk);
  const int nb = static_cast<int>(disk.boundary.size());
  std::vector<int> next(disk.vertex_count(), -1);
  for (int i = 0; i < nb; ++i) next[disk.boundary[i]] = disk.boundary[(i + 1) % nb];
  int ears = 0;
  for (const auto& t : disk.triangles) {
    int edges = 0;
    for (int k = 0; k < 3; ++k) edges += next[t[k]] == t[(k + 1) % 3];
    ears += edges >= 2;
  }
  return ears;
}

TEST(CgalDisks, EveryDiskMapsBijectivelyOntoTheSquare) {
  const std::string dir = testing::cgal_meshes_dir();
  ASSERT_FALSE(dir.empty()) << "tests/cgal_data.py could not extract CGAL's meshes";
  const auto names = testing::cgal_disks();
  ASSERT_GE(names.size(), 30u) << "the census lists CGAL's disks";
  int with_ears = 0, with_splits = 0, fallbacks = 0;
  std::printf("%-32s %6s %5s %5s %5s %4s %9s %8s %8s %8s %7s\n", "mesh", "tris", "ears", "divid",
              "bsplit", "fall", "min area", "area_rms", "conf_mean", "stretch", "ms");
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const PolygonMesh mesh = testing::read_off_for_tests(dir + "/" + name);
    const DiskMesh disk = testing::disk_of(mesh);
    const int ears = two_boundary_edge_faces(disk);
    with_ears += ears > 0;
    const auto start = std::chrono::steady_clock::now();
    const PlaneMap map = build_plane_map(disk);
    const PlanarValidity validity = check_unit_square_map(map.disk, map.uv);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(validity.bijective);
    EXPECT_EQ(validity.flipped_faces, 0);
    EXPECT_LE(validity.area_error, 1e-9);
    EXPECT_EQ(validity.boundary_off, 0);
    EXPECT_EQ(validity.boundary_order_breaks, 0);
    EXPECT_GT(validity.area, 0) << "the loop runs counter-clockwise round the square";
    // Weights: positive, each row summing to 1.
    for (int v = 0; v < map.disk.vertex_count(); ++v) {
      double sum = 0;
      for (int k = map.weights.start[v]; k < map.weights.start[v + 1]; ++k) {
        EXPECT_GT(map.weights.weight[k], 0);
        sum += map.weights.weight[k];
      }
      if (map.weights.row_size(v)) EXPECT_NEAR(sum, 1, 1e-12);
    }
    // Every triangle goes back to an input triangle of the disk, by a convex combination.
    for (int t = 0; t < map.disk.triangle_count(); ++t) {
      ASSERT_GE(map.disk.triangle_input[t], 0);
      ASSERT_LT(map.disk.triangle_input[t], disk.triangle_count());
      for (const auto& b : map.disk.triangle_bary[t]) EXPECT_NEAR(b.sum(), 1, 1e-15);
    }
    with_splits += map.dividing_edges > 0;
    fallbacks += map.weights.mean_value_fallbacks + map.weights.uniform_fallbacks;
    const Distortion d = plane_distortion(map.disk, map.uv);
    EXPECT_GE(d.stretch_l2, 1 - 1e-12);
    EXPECT_GE(d.conformal_mean, 1 - 1e-12);
    std::printf("%-32s %6d %5d %5d %5d %4d %9.2e %8.3f %8.3f %8.3f %7.1f\n", name.c_str(),
                disk.triangle_count(), ears, map.dividing_edges, map.boundary_splits,
                map.weights.mean_value_fallbacks + map.weights.uniform_fallbacks,
                validity.smallest_area, d.area_rms, d.conformal_mean, d.stretch_l2, ms);
  }
  std::printf("disks %zu, with ears %d, with dividing edges split %d, weight fallbacks %d\n",
              names.size(), with_ears, with_splits, fallbacks);
  // An independent count (shared/paper/NOTES.md): 12 of CGAL's disks have ears.
  EXPECT_EQ(with_ears, 12);
  EXPECT_GT(with_splits, 0);
}

TEST(CgalDisks, ReprojectionAndRelaxationKeepTheMapsValid) {
  // Start from Tutte's uniform-weight map of the same square boundary (valid, and not
  // Floater's), re-project inside an ellipse with Floater's weights, then relax.
  const std::string dir = testing::cgal_meshes_dir();
  ASSERT_FALSE(dir.empty());
  int solved_total = 0, moves_total = 0;
  for (const std::string& name : testing::cgal_disks()) {
    SCOPED_TRACE(name);
    const DiskMesh disk = testing::disk_of(testing::read_off_for_tests(dir + "/" + name));
    PlaneMap map = build_plane_map(disk);
    const VertexStars stars = vertex_stars(map.disk);
    FloaterWeights uniform = map.weights;
    for (int v = 0; v < map.disk.vertex_count(); ++v)
      for (int k = uniform.start[v]; k < uniform.start[v + 1]; ++k)
        uniform.weight[k] = 1.0 / uniform.row_size(v);
    Eigen::MatrixX2d boundary_uv(map.disk.boundary.size(), 2);
    for (std::size_t i = 0; i < map.disk.boundary.size(); ++i)
      boundary_uv.row(i) = map.uv.row(map.disk.boundary[i]);
    Eigen::MatrixX2d uv = project(map.disk, uniform, boundary_uv);
    ASSERT_TRUE(check_unit_square_map(map.disk, uv).bijective);
    Ellipse region;
    region.centre = {0.5, 0.45};
    region.radii = {0.4, 0.3};
    region.angle = 0.3;
    solved_total += reproject(map.disk, map.weights, region, uv);
    PlanarValidity v = check_unit_square_map(map.disk, uv);
    EXPECT_TRUE(v.bijective) << "after re-projection, flipped " << v.flipped_faces;
    moves_total += relax(map.disk, stars, map.weights, 5, uv).moves;
    v = check_unit_square_map(map.disk, uv);
    EXPECT_TRUE(v.bijective) << "after relaxing, flipped " << v.flipped_faces;
  }
  std::printf("re-projected %d vertices, relax moved %d times\n", solved_total, moves_total);
  EXPECT_GT(solved_total, 0);
  EXPECT_GT(moves_total, 0);
}

}  // namespace
}  // namespace manifold_uv
