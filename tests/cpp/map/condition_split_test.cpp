#include "manifold_uv/map/condition_split.h"

#include <gtest/gtest.h>

#include <cmath>

#include "manifold_uv/error.h"
#include "manifold_uv/map/floater_weights.h"
#include "manifold_uv/map/project.h"
#include "manifold_uv/map/validity.h"

namespace manifold_uv {
namespace {

// Seven boundary vertices on the unit circle and two inside. With the square's corners at
// loop positions 0, 2, 5, 6, side 0 holds vertices 0, 1, 2 and side 1 holds 2, 3, 4, 5:
// triangle (0, 1, 2) is an ear (its middle vertex 1 is no corner), its edge 0-2 a dividing
// edge, and edge 2-4 a dividing edge that belongs to no ear (vertex 8 lies between).
DiskMesh ear_and_dividing_edge() {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 7; ++i)
    p.push_back({std::cos(2 * M_PI * i / 7), std::sin(2 * M_PI * i / 7), 0});
  p.push_back({0, 0, 0.3});
  p.push_back(0.8 * p[3]);
  return make_disk(p, {{0, 1, 2},
                       {2, 3, 8},
                       {3, 4, 8},
                       {4, 2, 8},
                       {0, 2, 7},
                       {2, 4, 7},
                       {4, 5, 7},
                       {5, 6, 7},
                       {6, 0, 7}});
}

const std::vector<int> kCorners{0, 2, 5, 6};

// The chart positions of the boundary: corners at the square's corners, side vertices
// evenly between.
Eigen::MatrixX2d square_boundary() {
  Eigen::MatrixX2d b(7, 2);
  b << 0, 0, 0.5, 0, 1, 0, 1, 1.0 / 3, 1, 2.0 / 3, 1, 1, 0, 1;
  return b;
}

TEST(ConditionSplit, FindsTheEarAndBothDividingEdges) {
  const DiskMesh disk = ear_and_dividing_edge();
  const auto edges = dividing_edges(disk, vertex_stars(disk), kCorners);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0], (std::array<int, 2>{0, 2}));
  EXPECT_EQ(edges[1], (std::array<int, 2>{2, 4}));
  const ConditionSplit split = condition_split(disk, kCorners);
  EXPECT_EQ(split.ears, 1);
  EXPECT_EQ(split.dividing_edges, 2);
  EXPECT_EQ(split.disk.vertex_count(), 11);
  EXPECT_EQ(split.disk.triangle_count(), 13);  // four triangles became two each
  EXPECT_EQ(split.disk.boundary, disk.boundary);
  EXPECT_TRUE(dividing_edges(split.disk, vertex_stars(split.disk), kCorners).empty());
  EXPECT_EQ(condition_split(split.disk, kCorners).ears, 0);
}

TEST(ConditionSplit, WithoutTheSplitTheProjectionDegenerates) {
  const DiskMesh disk = ear_and_dividing_edge();
  const Eigen::MatrixX2d uv = project(disk, floater_weights(disk), square_boundary());
  const PlanarValidity before = check_unit_square_map(disk, uv);
  // The ear lies on v = 0, and vertex 8, a combination of 2, 3, 4, on u = 1.
  EXPECT_EQ(before.flipped_faces, 4);
  EXPECT_FALSE(before.bijective);
  EXPECT_NEAR(uv(8, 0), 1, 1e-12);

  const ConditionSplit split = condition_split(disk, kCorners);
  const Eigen::MatrixX2d fixed =
      project(split.disk, floater_weights(split.disk), square_boundary());
  const PlanarValidity after = check_unit_square_map(split.disk, fixed);
  EXPECT_TRUE(after.bijective);
  EXPECT_EQ(after.flipped_faces, 0);
  EXPECT_GT(after.smallest_area, 1e-3);
}

TEST(ConditionSplit, SplitRecordLeadsBackToTheInput) {
  const DiskMesh disk = ear_and_dividing_edge();
  const DiskMesh split = condition_split(disk, kCorners).disk;
  for (int v = disk.vertex_count(); v < split.vertex_count(); ++v) {
    const auto combination = input_combination(split, v);
    ASSERT_EQ(combination.size(), 2u);
    EXPECT_EQ(combination[0].second, 0.5);
    EXPECT_EQ(combination[1].second, 0.5);
    EXPECT_LT((0.5 * (disk.positions[combination[0].first] + disk.positions[combination[1].first]) -
               split.positions[v])
                  .norm(),
              1e-15);
  }
  for (int t = 0; t < split.triangle_count(); ++t) {
    const auto& input = disk.triangles[split.triangle_input[t]];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& b = split.triangle_bary[t][k];
      EXPECT_TRUE((b.array() >= 0).all());
      const Eigen::Vector3d q = b[0] * disk.positions[input[0]] + b[1] * disk.positions[input[1]] +
                                b[2] * disk.positions[input[2]];
      EXPECT_LT((q - split.positions[split.triangles[t][k]]).norm(), 1e-15);
    }
  }
}

TEST(ConditionSplit, InputCornersAreFoundAmongThePieces) {
  const DiskMesh disk = ear_and_dividing_edge();
  const DiskMesh split = condition_split(disk, kCorners).disk;
  const auto corners = input_corner_vertices(split, disk.triangle_count());
  ASSERT_EQ(corners.size(), 9u);
  for (int t = 0; t < disk.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(corners[t][k], disk.triangles[t][k]) << "triangle " << t << " corner " << k;
  const auto missing = input_corner_vertices(split, 10);
  EXPECT_EQ(missing[9], (std::array<int, 3>{-1, -1, -1}));
  EXPECT_THROW(input_corner_vertices(split, 5), InputError);
}

TEST(ConditionSplit, RejectsBadCorners) {
  const DiskMesh disk = ear_and_dividing_edge();
  EXPECT_THROW(condition_split(disk, {0, 3}), InputError);         // too few
  EXPECT_THROW(condition_split(disk, {0, 3, 2, 5}), InputError);   // not ascending
  EXPECT_THROW(condition_split(disk, {0, 2, 2, 5}), InputError);   // repeated
  EXPECT_THROW(condition_split(disk, {0, 2, 5, 7}), InputError);   // past the loop
  EXPECT_THROW(condition_split(disk, {-1, 2, 5, 6}), InputError);  // negative
}

}  // namespace
}  // namespace manifold_uv
