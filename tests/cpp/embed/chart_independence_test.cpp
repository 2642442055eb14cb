// Eq. 52 evaluated in any chart that holds the point gives the same surface (issue #6, item 2):
// position, normal, curvatures and principal directions agree to ~1e-10.
#include <random>

#include "embed_test_support.h"

namespace manifold_uv::testing {
namespace {

void expect_chart_independent(const PolygonMesh& mesh, EmbedMethod method) {
  const MeshEmbedding m = embed_with(mesh, method);
  ASSERT_EQ(m.components.size(), 1u);
  const ComponentEmbedding& e = m.components[0];
  ASSERT_TRUE(e.surface) << e.failure;
  const Atlas& atlas = e.surface->atlas();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int t = static_cast<int>(random() % e.map.triangles.size());
    double a = unit(random), b = unit(random);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const ChartPoint home = e.chart_point(t, {1 - a - b, a, b});
    const SurfacePoint p = e.surface->point(home.chart, home.st);
    const double scale = std::abs(p.k1) + std::abs(p.k2) + 1;
    for (int k = 0; k < atlas.chart_count(); ++k) {
      if (k == home.chart) continue;
      const auto psi = atlas.transition(home.chart, k, home.st);
      if (!psi) continue;
      const SurfacePoint q = e.surface->point(k, psi->value);
      ++compared;
      EXPECT_LT((p.position - q.position).norm(), 1e-10) << "chart " << home.chart << " vs " << k;
      EXPECT_LT((p.normal - q.normal).norm(), 1e-9);
      EXPECT_NEAR(p.gaussian, q.gaussian, 1e-9 * scale * scale);
      EXPECT_NEAR(p.mean, q.mean, 1e-9 * scale);
      EXPECT_NEAR(p.k1, q.k1, 1e-9 * scale);
      EXPECT_NEAR(p.k2, q.k2, 1e-9 * scale);
      if (p.k1 - p.k2 > 1e-3 * scale) EXPECT_GT(std::abs(p.d1.dot(q.d1)), 1 - 1e-8);
    }
  }
  EXPECT_GT(compared, 200);
}

TEST(ChartIndependence, SphereSpline) { expect_chart_independent(icosphere(3), EmbedMethod::spline); }
TEST(ChartIndependence, TorusSpline) { expect_chart_independent(torus_surface(3.0, 1.0, 48, 24).mesh, EmbedMethod::spline); }
TEST(ChartIndependence, CylinderRbf) { expect_chart_independent(cylinder_surface(1.0, 1.0, 32, 8).mesh, EmbedMethod::rbf); }
TEST(ChartIndependence, SphereRbfExact) { expect_chart_independent(icosphere(2), EmbedMethod::rbf_exact); }

}  // namespace
}  // namespace manifold_uv::testing
