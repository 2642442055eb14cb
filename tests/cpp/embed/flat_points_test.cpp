// The uneven-chart rule of flat_points.h: spacing percentiles, the finer grid, and the flat
// points' placement and weights on a mapped square.
#include "manifold_uv/embed/flat_points.h"

#include <gtest/gtest.h>

#include <cmath>

#include "embed_test_support.h"
#include "generated_meshes.h"
#include "manifold_uv/embed/spline_embedding.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

// Samples whose spacings √area are 1, 2, …, 100 (and one without area, which is left out).
ChartSamples spaced_samples(double side) {
  ChartSamples s;
  for (int i = 0; i < 100; ++i) {
    s.st.push_back(Eigen::Vector2d(side * (i % 10) / 9, side * (i / 10) / 9));
    s.position.push_back(Eigen::Vector3d(i, 0, 0));
    s.area.push_back(double(i + 1) * (i + 1));
  }
  s.st.push_back({0, 0});
  s.position.push_back({0, 0, 0});
  s.area.push_back(0);
  return s;
}

TEST(FlatPoints, ChartSpacingPercentiles) {
  const ChartSpacing r = chart_spacing(spaced_samples(1));
  EXPECT_DOUBLE_EQ(r.typical, 51);  // sorted spacing[50]
  EXPECT_DOUBLE_EQ(r.fine, 6);      // spacing[5]
  EXPECT_DOUBLE_EQ(r.uneven, 96.0 / 6);
  EXPECT_TRUE(is_uneven(r));
  const ChartSpacing none = chart_spacing(ChartSamples{});
  EXPECT_EQ(none.uneven, 1);
  EXPECT_FALSE(is_uneven(none));
}

TEST(FlatPoints, UnevenChartIntervals) {
  const ChartSamples s = spaced_samples(1);
  ChartSpacing spacing{0.05, 0.01, 5};
  EXPECT_EQ(uneven_chart_intervals(s, spacing, 3),
            static_cast<int>(std::ceil(1 / (kUnevenCellSpacing * 0.01))));
  spacing.fine = 1e-4;  // capped
  EXPECT_EQ(uneven_chart_intervals(s, spacing, 3), kMaxSplineIntervals);
  spacing.fine = 0.5;  // never coarser than the spline's own grid
  EXPECT_EQ(uneven_chart_intervals(s, spacing, 3), spline_intervals(s.st.size(), 3));
  spacing.uneven = kUnevenSpacing * 0.99;  // even: the spline's own grid
  EXPECT_EQ(uneven_chart_intervals(s, spacing, 3), 0);
  EXPECT_EQ(uneven_chart_intervals(ChartSamples{}, ChartSpacing{1, 1, 10}, 3), 0);
}

struct MappedSquare {
  PolygonMesh mesh = testing::quad_grid(6, 6, false, false);
  ComponentMap map;
  std::shared_ptr<const Atlas> atlas;
  std::vector<std::vector<int>> sample_of;
  MappedSquare() {
    map = parameterize(mesh).components.at(0);
    atlas = make_atlas(map.manifold, map.genus);
    sample_of.assign(atlas->chart_count(), std::vector<int>(mesh.vertex_count(), -1));
    for (std::size_t i = 0; i < map.vertex_ids.size(); ++i) sample_of[0][map.vertex_ids[i]] = i;
  }
};

// On the plane's one chart every triangle is held whole: the flat points of a chart called
// uneven weigh kFlatWeight × the chart area in all, lie in their triangles' chart images, and
// sit on the flat mesh there; a chart called even gets none.
TEST(FlatPoints, PointsCoverTheTrianglesAtTheirWeight) {
  const MappedSquare m;
  ASSERT_EQ(m.map.manifold, ManifoldKind::plane);
  ASSERT_EQ(m.atlas->chart_count(), 1);
  double chart_area = 0;
  for (const auto& q : m.map.corner_st)
    chart_area +=
        std::abs((q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x()) / 2;
  std::vector<ChartSamples> samples(1);
  const std::vector<ChartSpacing> uneven{{1e-3, 1e-4, 10}};
  const double cell = 0.05;  // about 4 cells per triangle side (6 × 6 quads on the unit square)
  add_flat_points(*m.atlas, m.map, m.mesh.positions, m.sample_of, uneven, INFINITY, {cell},
                  samples);
  const ChartSamples& s = samples[0];
  ASSERT_FALSE(s.extra_st.empty());
  double total = 0;
  for (std::size_t i = 0; i < s.extra_st.size(); ++i) {
    total += s.extra_area[i];
    EXPECT_GE(s.extra_st[i].minCoeff(), -1e-12);
    EXPECT_LE(s.extra_st[i].maxCoeff(), 1 + 1e-12);
    EXPECT_NEAR(s.extra_position[i].z(), 0, 1e-12);  // the grid is flat
  }
  EXPECT_NEAR(total, kFlatWeight * chart_area, 1e-12);
  // Finer cells, more points per triangle (kFlatPointsPerCell per cell per side).
  std::vector<ChartSamples> finer(1);
  add_flat_points(*m.atlas, m.map, m.mesh.positions, m.sample_of, uneven, INFINITY, {cell / 2},
                  finer);
  EXPECT_GT(finer[0].extra_st.size(), s.extra_st.size());
  std::vector<ChartSamples> even(1);
  add_flat_points(*m.atlas, m.map, m.mesh.positions, m.sample_of, {{1e-3, 1e-4, 2}}, INFINITY,
                  {cell}, even);
  EXPECT_TRUE(even[0].extra_st.empty());
}

TEST(FlatPoints, RefusesArraysOfTheWrongSize) {
  const MappedSquare m;
  std::vector<ChartSamples> samples(1);
  const std::vector<ChartSpacing> spacing(1);
  EXPECT_THROW(
      add_flat_points(*m.atlas, m.map, m.mesh.positions, m.sample_of, spacing, 4, {}, samples),
      InputError);
  EXPECT_THROW(
      add_flat_points(*m.atlas, m.map, m.mesh.positions, m.sample_of, {}, 4, {0.1}, samples),
      InputError);
  std::vector<ChartSamples> two(2);
  EXPECT_THROW(
      add_flat_points(*m.atlas, m.map, m.mesh.positions, m.sample_of, spacing, 4, {0.1}, two),
      InputError);
  std::vector<std::vector<int>> short_index{std::vector<int>(3, 0)};
  EXPECT_THROW(
      add_flat_points(*m.atlas, m.map, m.mesh.positions, short_index, spacing, 4, {0.1}, samples),
      InputError);
}

}  // namespace
}  // namespace manifold_uv
