// Coverage and partition: every canonical point is in a chart and in exactly one partition
// region, partition_chart agrees with in_partition, and the regions are the ones of §4.
#include <gtest/gtest.h>

#include "atlas_fixture.h"

namespace manifold_uv::test {
namespace {

TEST(AtlasPartition, EveryPointInOnePartition) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 20);
    std::vector<long long> region(atlas->chart_count(), 0);
    for (int n = 0; n < kSamples; ++n) {
      const Eigen::Vector3d P = uniform_point(atlas->kind(), rng);
      const ManifoldPoint point = atlas->manifold_point(P);
      ASSERT_FALSE(point.empty()) << "a point in no chart";
      int owners = 0, owner = -1;
      for (const ChartPoint& a : point) {
        if (atlas->in_partition(a.chart, a.st)) {
          ++owners;
          owner = a.chart;
        }
      }
      ASSERT_EQ(owners, 1);
      ASSERT_EQ(atlas->partition_chart(P), owner);
      ++region[owner];
    }
    for (int c = 0; c < atlas->chart_count(); ++c) {
      report("area fraction of partition region " + std::to_string(c), *atlas,
             region[c] / static_cast<double>(kSamples));
    }
  }
}

// The six cube faces have equal area, as have the cylinder's three stripes; the torus regions
// have area (1/3)(1/3 + (sin θ1 − sin θ0)/(2π · 3/2)) of the whole, θ0..θ1 their middle third.
TEST(AtlasPartition, RegionAreas) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    const int C = atlas->chart_count();
    std::vector<double> expected(C, 1.0 / C);
    if (atlas->kind() == ManifoldKind::torus) {
      for (int c = 0; c < C; ++c) {
        const double t0 = 2.0 * M_PI * ((c % 3) / 3.0 + 1.0 / 6.0), t1 = t0 + 2.0 * M_PI / 3.0;
        expected[c] =
            (1.0 / 3.0) * (1.0 / 3.0 + (std::sin(t1) - std::sin(t0)) / (2.0 * M_PI * kMajorRadius));
      }
    }
    std::mt19937_64 rng(kSeed + 21);
    std::vector<long long> region(C, 0);
    for (int n = 0; n < kSamples; ++n)
      ++region[atlas->partition_chart(uniform_point(atlas->kind(), rng))];
    for (int c = 0; c < C; ++c) {
      const double p = expected[c], measured = region[c] / static_cast<double>(kSamples);
      // 5 standard deviations of a binomial proportion.
      EXPECT_NEAR(measured, p, 5.0 * std::sqrt(p * (1.0 - p) / kSamples) + 1e-12) << "chart " << c;
    }
  }
}

// In chart coordinates the sphere's cube face is the paper's region: ¼ <= s <= ¾ (eqs. 12,
// 13) and tan|φ| <= sin θ, bounded by the great arcs of the neighbouring faces.
TEST(AtlasPartition, SpherePartitionIsThePapersRegion) {
  SphereAtlas sphere;
  std::mt19937_64 rng(kSeed + 22);
  int checked = 0;
  for (int n = 0; n < kSamples; ++n) {
    const int c = static_cast<int>(rng() % 6);
    const Eigen::Vector2d st = random_st(rng);
    const double theta = M_PI * st.x(), phi = 0.75 * M_PI * (st.y() - 0.5);
    const double margin = std::min({std::abs(st.x() - 0.25), std::abs(st.x() - 0.75),
                                    std::abs(std::sin(theta) - std::tan(std::abs(phi)))});
    if (margin < 1e-9) continue;
    const bool paper = st.x() > 0.25 && st.x() < 0.75 && std::tan(std::abs(phi)) < std::sin(theta);
    EXPECT_EQ(sphere.in_partition(c, st), paper) << "chart " << c << " at " << st.transpose();
    ++checked;
  }
  EXPECT_GT(checked, kSamples * 99 / 100);
  // The corners of the region (eq. 12): s = ¼, t = ½ ± 4 asin(√⅓) / 3π.
  const double t_corner = 0.5 + 4.0 * std::asin(std::sqrt(1.0 / 3.0)) / (3.0 * M_PI);
  const Eigen::Vector3d corner = sphere.chart_to_canonical(0, {0.25, t_corner}).value;
  EXPECT_NEAR(std::abs(corner.x()), std::abs(corner.y()), 1e-12);
  EXPECT_NEAR(std::abs(corner.y()), std::abs(corner.z()), 1e-12);
}

// Ties on the cube's edges and corners go to the lower chart, the same way every time.
TEST(AtlasPartition, SphereTiesGoToTheLowerChart) {
  SphereAtlas sphere;
  EXPECT_EQ(sphere.partition_chart(Eigen::Vector3d(1, 1, 0)), 0);    // +x | +y -> +y
  EXPECT_EQ(sphere.partition_chart(Eigen::Vector3d(-1, -1, 0)), 1);  // −x | −y -> −y
  EXPECT_EQ(sphere.partition_chart(Eigen::Vector3d(1, 0, 1)), 2);    // +x | +z -> +x
  EXPECT_EQ(sphere.partition_chart(Eigen::Vector3d(0, 0, -1)), 5);
  EXPECT_EQ(sphere.partition_chart(Eigen::Vector3d(-1, 1, -1)), 0);  // cube corner
  EXPECT_EQ(sphere.partition_chart(Eigen::Vector3d(-1, 0.5, -1)), 3);
}

// The cylinder's and torus' regions are half open: a point on a region's edge is owned by
// exactly one chart.
TEST(AtlasPartition, HalfOpenEdgesOnTheCylinderAndTorus) {
  CylinderAtlas cylinder;
  EXPECT_TRUE(cylinder.in_partition(0, {0.25, 0.0}));
  EXPECT_FALSE(cylinder.in_partition(0, {0.75, 1.0}));
  EXPECT_TRUE(cylinder.in_partition(0, {0.5, 1.0}));  // the rims belong too
  TorusAtlas torus;
  EXPECT_TRUE(torus.in_partition(4, {0.25, 0.25}));
  EXPECT_FALSE(torus.in_partition(4, {0.25, 0.75}));
  EXPECT_FALSE(torus.in_partition(4, {0.75, 0.5}));
}

}  // namespace
}  // namespace manifold_uv::test
