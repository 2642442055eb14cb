// α_c⁻¹(α_c(P)) = P for every chart holding P, and α_c(α_c⁻¹(st)) = st over each whole chart.
#include <gtest/gtest.h>

#include "atlas_fixture.h"

namespace manifold_uv::test {
namespace {

TEST(AtlasRoundTrip, CanonicalToChartAndBack) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed);
    double worst = 0.0;
    long long visits = 0;
    for (int n = 0; n < kSamples; ++n) {
      const Eigen::Vector3d P = uniform_point(atlas->kind(), rng);
      for (int c = 0; c < atlas->chart_count(); ++c) {
        const auto st = atlas->canonical_to_chart(c, P);
        if (!st) continue;
        ASSERT_TRUE(atlas->in_chart(c, st->value));
        worst = std::max(worst, (atlas->chart_to_canonical(c, st->value).value - P).norm());
        ++visits;
      }
    }
    report("max |α⁻¹(α(P)) − P|", *atlas, worst);
    EXPECT_LE(worst, 1e-12);
    EXPECT_GE(visits, kSamples);
  }
}

TEST(AtlasRoundTrip, ChartToCanonicalAndBack) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 1);
    double worst = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      const int c = static_cast<int>(rng() % atlas->chart_count());
      const Eigen::Vector2d st = random_st(rng);
      const Eigen::Vector3d P = atlas->chart_to_canonical(c, st).value;
      const auto back = atlas->canonical_to_chart(c, P);
      ASSERT_TRUE(back.has_value()) << "chart " << c << " does not hold its own point";
      worst = std::max(worst, (back->value - st).norm());
    }
    report("max |α(α⁻¹(st)) − st|", *atlas, worst);
    EXPECT_LE(worst, 1e-12);
  }
}

// The chart's image is the canonical surface: unit sphere, the torus' tube of radius 1, the
// cylinder of radius 1 with |y| <= 1/2, the plane z = 0.
TEST(AtlasRoundTrip, ChartsLandOnTheCanonicalSurface) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 2);
    double worst = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      const int c = static_cast<int>(rng() % atlas->chart_count());
      const Eigen::Vector3d P = atlas->chart_to_canonical(c, random_st(rng)).value;
      double off = 0.0;
      switch (atlas->kind()) {
        case ManifoldKind::plane:
          off = std::abs(P.z());
          break;
        case ManifoldKind::cylinder:
          off = std::abs(std::hypot(P.x(), P.z()) - 1.0) + std::max(0.0, std::abs(P.y()) - 0.5);
          break;
        case ManifoldKind::sphere:
          off = std::abs(P.norm() - 1.0);
          break;
        default:
          off = std::abs(std::hypot(std::hypot(P.x(), P.y()) - kMajorRadius, P.z()) - 1.0);
      }
      worst = std::max(worst, off);
    }
    EXPECT_LE(worst, 1e-14);
  }
}

// The sphere charts are centred as INTERFACES.md says: α_c⁻¹(½, ½) = +y, −y, +x, −x, +z, −z.
TEST(AtlasRoundTrip, SphereChartCentres) {
  SphereAtlas sphere;
  const Eigen::Vector3d centres[6] = {Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                      Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                      Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
  for (int c = 0; c < 6; ++c) {
    EXPECT_LE((sphere.chart_to_canonical(c, {0.5, 0.5}).value - centres[c]).norm(), 1e-15)
        << "chart " << c;
  }
  // Chart 1 is chart 0 turned by π about z (eq. 3).
  std::mt19937_64 rng(kSeed + 3);
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Vector2d st = random_st(rng);
    const Eigen::Vector3d p0 = sphere.chart_to_canonical(0, st).value;
    const Eigen::Vector3d p1 = sphere.chart_to_canonical(1, st).value;
    EXPECT_LE((p1 - Eigen::Vector3d(-p0.x(), -p0.y(), p0.z())).norm(), 1e-15);
  }
}

}  // namespace
}  // namespace manifold_uv::test
