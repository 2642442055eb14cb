// How much the charts overlap (§4: "they overlap substantially (approximately one-third
// area)"), measured on area-uniform canonical points and compared with the analytic areas.
#include <gtest/gtest.h>

#include "atlas_fixture.h"

namespace manifold_uv::test {
namespace {

// The fraction of the surface in chart c, from the areas of §4 (Archimedes for the sphere's
// band, ∫(3/2 + cos θ) dθ dφ for the torus).
double expected_chart_fraction(const Atlas& atlas, int c) {
  switch (atlas.kind()) {
    case ManifoldKind::plane:
      return 1.0;
    case ManifoldKind::cylinder:
      return 2.0 / 3.0;
    case ManifoldKind::sphere:
      return std::sin(3.0 * M_PI / 8.0) / 2.0;  // a hemisphere's share of the band |h| <= sin 3π/8
    default: {
      const double t0 = 2.0 * M_PI * (c % 3) / 3.0, t1 = t0 + 4.0 * M_PI / 3.0;
      return (2.0 / 3.0) *
             (2.0 / 3.0 + (std::sin(t1) - std::sin(t0)) / (2.0 * M_PI * kMajorRadius));
    }
  }
}

TEST(AtlasOverlap, ChartAreasAndTheOneThirdOverlap) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    const int C = atlas->chart_count();
    std::mt19937_64 rng(kSeed + 60);
    std::vector<long long> in_chart(C, 0), in_pair(C * C, 0);
    double count_sum = 0.0, count_square_sum = 0.0;
    int fewest = C, most = 0;
    for (int n = 0; n < kSamples; ++n) {
      const ManifoldPoint point = atlas->manifold_point(uniform_point(atlas->kind(), rng));
      const double k = static_cast<double>(point.size());
      count_sum += k;
      count_square_sum += k * k;
      fewest = std::min(fewest, static_cast<int>(point.size()));
      most = std::max(most, static_cast<int>(point.size()));
      for (const ChartPoint& a : point) {
        ++in_chart[a.chart];
        for (const ChartPoint& b : point) ++in_pair[a.chart * C + b.chart];
      }
    }
    const double mean = count_sum / kSamples;
    const double deviation = std::sqrt(std::max(0.0, count_square_sum / kSamples - mean * mean));
    double expected_mean = 0.0;
    for (int c = 0; c < C; ++c) expected_mean += expected_chart_fraction(*atlas, c);
    report("mean number of charts holding a point", *atlas, mean);
    report("analytic mean number of charts", *atlas, expected_mean);
    report("fewest charts holding a point", *atlas, fewest);
    report("most charts holding a point", *atlas, most);
    // The plane has one chart; the cylinder two per point, the torus two per periodic
    // direction; on the sphere opposite charts do not meet, so one of each pair at most.
    const int most_expected[] = {1, 2, 3, 4};
    EXPECT_EQ(most, most_expected[static_cast<int>(atlas->kind())]);
    EXPECT_NEAR(mean, expected_mean, 5.0 * deviation / std::sqrt(kSamples) + 1e-12);
    for (int c = 0; c < C; ++c) {
      const double p = expected_chart_fraction(*atlas, c);
      const double measured = in_chart[c] / static_cast<double>(kSamples);
      report("fraction of the surface in chart " + std::to_string(c), *atlas, measured);
      EXPECT_NEAR(measured, p, 5.0 * std::sqrt(p * (1.0 - p) / kSamples) + 1e-12);
    }
    if (C == 1) continue;
    // The paper's "one third": how much of a chart its neighbour shares, |U_ij| / |U_i|,
    // averaged over the adjacent pairs. Analytically 1/2 on the cylinder (charts offset by a
    // third of the circle, each spanning two), 3/8 on the torus (1/2 for its four side
    // neighbours, 1/4 for the four diagonal ones), about 0.46 on the sphere. "About a third"
    // read as within [1/4, 0.55]: more than a quarter of the chart, so local work usually
    // fits in one chart, and no pair nearly the same chart.
    double ratio_sum = 0.0, surface_sum = 0.0;
    int pairs = 0;
    for (int i = 0; i < C; ++i) {
      for (int j = 0; j < C; ++j) {
        if (i == j || !atlas->adjacent(i, j)) continue;
        ratio_sum += in_pair[i * C + j] / static_cast<double>(in_chart[i]);
        surface_sum += in_pair[i * C + j] / static_cast<double>(kSamples);
        ++pairs;
      }
    }
    report("mean |U_ij| / |U_i| over adjacent pairs", *atlas, ratio_sum / pairs);
    report("mean |U_ij| / |surface| over adjacent pairs", *atlas, surface_sum / pairs);
    EXPECT_GE(ratio_sum / pairs, 0.25);
    EXPECT_LE(ratio_sum / pairs, 0.55);
    EXPECT_GE(fewest, 2);  // no point of a closed atlas is held by one chart alone
  }
}

}  // namespace
}  // namespace manifold_uv::test
