// All charts of an atlas share one orientation: (∂s × ∂t) · outward normal has one sign,
// outward on the sphere (and +z on the plane), inward on the torus and cylinder (notes).
#include <gtest/gtest.h>

#include "atlas_fixture.h"

namespace manifold_uv::test {
namespace {

TEST(AtlasOrientation, OneSignPerAtlas) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    const double expected =
        (atlas->kind() == ManifoldKind::torus || atlas->kind() == ManifoldKind::cylinder) ? -1.0
                                                                                          : 1.0;
    std::mt19937_64 rng(kSeed + 30);
    double weakest = 1e300;  // least |cos| between the chart normal and the surface normal
    for (int n = 0; n < kSamples; ++n) {
      const int c = static_cast<int>(rng() % atlas->chart_count());
      const ChartJet<3> X = atlas->chart_to_canonical(c, random_st(rng));
      const Eigen::Vector3d normal = X.d.col(0).cross(X.d.col(1)).normalized();
      const double cosine = normal.dot(outward_normal(atlas->kind(), X.value));
      ASSERT_GT(expected * cosine, 0.0) << "chart " << c;
      weakest = std::min(weakest, expected * cosine);
    }
    report("min sign × cos(chart normal, outward normal)", *atlas, weakest);
    EXPECT_GT(weakest, 1.0 - 1e-9);  // the chart normal is the surface normal, not just near it
  }
}

}  // namespace
}  // namespace manifold_uv::test
