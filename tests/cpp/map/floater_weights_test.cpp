#include "manifold_uv/map/floater_weights.h"

#include <gtest/gtest.h>

#include <cmath>

#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

void expect_convex_rows(const DiskMesh& disk, const FloaterWeights& w) {
  const VertexStars stars = vertex_stars(disk);
  for (int v = 0; v < disk.vertex_count(); ++v) {
    if (stars.on_boundary[v]) {
      EXPECT_EQ(w.row_size(v), 0) << "boundary vertex " << v;
      continue;
    }
    ASSERT_EQ(w.row_size(v), stars.degree(v)) << "vertex " << v;
    double sum = 0;
    for (int k = w.start[v]; k < w.start[v + 1]; ++k) {
      EXPECT_GT(w.weight[k], 0) << "vertex " << v;
      sum += w.weight[k];
    }
    EXPECT_NEAR(sum, 1, 1e-14) << "vertex " << v;
  }
}

// A fan of n triangles round the origin, the rim at the given points.
DiskMesh fan(const std::vector<Eigen::Vector3d>& rim) {
  std::vector<Eigen::Vector3d> p{Eigen::Vector3d::Zero()};
  p.insert(p.end(), rim.begin(), rim.end());
  std::vector<std::array<int, 3>> t;
  const int n = static_cast<int>(rim.size());
  for (int i = 0; i < n; ++i) t.push_back({0, 1 + i, 1 + (i + 1) % n});
  return make_disk(p, t);
}

TEST(FloaterWeights, RegularStarGetsEqualWeights) {
  for (int n : {3, 5, 6, 9}) {
    std::vector<Eigen::Vector3d> rim;
    for (int i = 0; i < n; ++i)
      rim.push_back({std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0});
    const FloaterWeights w = floater_weights(fan(rim));
    ASSERT_EQ(w.row_size(0), n);
    for (int k = 0; k < n; ++k) EXPECT_NEAR(w.weight[w.start[0] + k], 1.0 / n, 1e-14) << "n " << n;
    EXPECT_EQ(w.mean_value_fallbacks + w.uniform_fallbacks, 0);
  }
}

TEST(FloaterWeights, PlanarStarsReproduceTheCentre) {
  const DiskMesh disk = testing::grid_disk(12, 0.2, 0, 7);
  const FloaterWeights w = floater_weights(disk);
  expect_convex_rows(disk, w);
  EXPECT_EQ(w.mean_value_fallbacks + w.uniform_fallbacks, 0);
  for (int v = 0; v < disk.vertex_count(); ++v) {
    if (!w.row_size(v)) continue;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = w.start[v]; k < w.start[v + 1]; ++k)
      c += w.weight[k] * disk.positions[w.neighbour[k]];
    EXPECT_LT((c - disk.positions[v]).norm(), 1e-14) << "vertex " << v;
  }
}

TEST(FloaterWeights, CurvedStarsArePositiveAndSumToOne) {
  const DiskMesh disk = testing::grid_disk(10, 0.2, 0.8, 3);
  const FloaterWeights w = floater_weights(disk);
  expect_convex_rows(disk, w);
  EXPECT_EQ(w.mean_value_fallbacks + w.uniform_fallbacks, 0);
}

TEST(FloaterWeights, DegenerateStarsFallBackAndStayConvex) {
  // A zero-length edge: mean-value weights divide by it too, so the row goes uniform.
  DiskMesh disk = testing::grid_disk(4, 0);
  const VertexStars stars = vertex_stars(disk);
  int centre = -1;
  for (int v = 0; v < disk.vertex_count() && centre < 0; ++v)
    if (!stars.on_boundary[v]) centre = v;
  disk.positions[stars.ring[stars.start[centre]]] = disk.positions[centre];
  FloaterWeights w = floater_weights(disk);
  expect_convex_rows(disk, w);
  EXPECT_GE(w.uniform_fallbacks, 1);

  // A zero angle (two neighbours on one ray): no polar triangle holds the centre in its
  // interior, mean-value weights are still positive.
  std::vector<Eigen::Vector3d> rim{{1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  w = floater_weights(fan(rim));
  expect_convex_rows(fan(rim), w);
  EXPECT_EQ(w.mean_value_fallbacks, 1);

  // An edge 1e-13 long: the polar map counts it as zero-length, and its mean-value weight
  // would swamp the others (below 1e-12 of the row), so the row goes uniform.
  std::vector<Eigen::Vector3d> tiny{{1, 0, 0}, {0, 1e-13, 0}, {-1, 0, 0}, {0, -1, 1}};
  w = floater_weights(fan(tiny));
  expect_convex_rows(fan(tiny), w);
  EXPECT_EQ(w.uniform_fallbacks, 1);

  // Rim points at 0°, 200° and 280° make star angles of 160°, 80° and 80° (the first wedge
  // folds over), scaled to 180°, 90°, 90°: the polar centre lies on the edge opposite the
  // wedge, outside every polar triangle's interior. Mean-value weights hold.
  std::vector<Eigen::Vector3d> wide;
  for (double deg : {0.0, 200.0, 280.0})
    wide.push_back({std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180), 0});
  w = floater_weights(fan(wide));
  expect_convex_rows(fan(wide), w);
  EXPECT_EQ(w.mean_value_fallbacks, 1);
}

}  // namespace
}  // namespace manifold_uv
