// The spline embedding against analytic surfaces of about 10k vertices (issue #6, item 3):
// Gaussian and mean curvature within 1% RMS, total area within 0.1%. "Ideal" maps take each
// vertex to its exact canonical point and measure the embedding alone; the builders' maps
// add their own distortion.
#include "embed_test_support.h"

namespace manifold_uv::testing {
namespace {

void expect_accurate(const char* name, const AnalyticSurface& s, const ComponentEmbedding& e) {
  ASSERT_TRUE(e.surface) << e.failure;
  const Accuracy a = measure(e, s);
  print(name, "spline", a, e);
  EXPECT_LT(a.gaussian_rms, 0.01);
  EXPECT_LT(a.mean_rms, 0.01);
  EXPECT_LT(a.area_error, 1e-3);
  const LimitSurface limit(s.mesh);
  const Accuracy l = limit_accuracy(e, s, limit);
  const LimitComparison c = compare_component(e, limit, bounding_diagonal(s.mesh));
  std::printf(
      "[ figures  ] %s %s limit: K rms %.3e, H rms %.3e; spline to limit: distance rms %.3e max "
      "%.3e, "
      "K difference rms %.3e (x diagonal^2)\n",
      name, c.scheme.c_str(), l.gaussian_rms, l.mean_rms, c.distance_rms, c.distance_max,
      c.gaussian_rms_difference);
  // Both surfaces approximate the same analytic one: they lie within a small fraction of the
  // diagonal of each other.
  EXPECT_LT(c.distance_max, 1e-2);
}

ComponentEmbedding embed_ideal(
    const AnalyticSurface& s, ManifoldKind kind,
    const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& canonical) {
  return embed_component(s.mesh, ideal_map(s.mesh, kind, canonical), {});
}

ComponentEmbedding embed_mapped(const AnalyticSurface& s, ManifoldKind kind) {
  MeshEmbedding m = embed_with(s.mesh, EmbedMethod::spline);
  EXPECT_EQ(m.components.size(), 1u);
  EXPECT_EQ(m.components[0].map.manifold, kind);
  return std::move(m.components[0]);
}

Eigen::Vector3d disk_canonical(const Eigen::Vector3d& p) {
  return {(p.x() + 1) / 2, (p.y() + 1) / 2, 0};
}

TEST(SplineAccuracy, SphereIdealMap) {
  const AnalyticSurface s = sphere_surface(2.0, 5);
  expect_accurate("sphere (ideal map)", s, embed_ideal(s, ManifoldKind::sphere, sphere_canonical));
}

TEST(SplineAccuracy, TorusIdealMap) {
  const AnalyticSurface s = torus_surface(3.0, 1.0, 144, 70);
  expect_accurate("torus (ideal map)", s,
                  embed_ideal(s, ManifoldKind::torus,
                              [](const Eigen::Vector3d& p) { return torus_canonical(p, 3.0); }));
}

TEST(SplineAccuracy, ParaboloidDiskIdealMap) {
  const AnalyticSurface s = paraboloid_surface(0.5, 57);
  expect_accurate("paraboloid (ideal map)", s, embed_ideal(s, ManifoldKind::plane, disk_canonical));
}

TEST(SplineAccuracy, TorusMapped) {
  const AnalyticSurface s = torus_surface(3.0, 1.0, 144, 70);
  expect_accurate("torus (mapped)", s, embed_mapped(s, ManifoldKind::torus));
}

TEST(SplineAccuracy, CylinderMapped) {
  const AnalyticSurface s = cylinder_surface(1.0, 2.0, 128, 80);
  expect_accurate("cylinder (mapped)", s, embed_mapped(s, ManifoldKind::cylinder));
}

TEST(SplineAccuracy, SphereMapped) {
  const AnalyticSurface s = sphere_surface(2.0, 5);
  expect_accurate("sphere (mapped)", s, embed_mapped(s, ManifoldKind::sphere));
}

// The disk's map onto the unit square puts four boundary vertices on the square's corners,
// where the square's (s, t) are singular on a smooth boundary; the corner charts
// (corner_charts.h) keep the surface regular there, so the mapped disk meets the same targets
// as the ideal map, and stays within 1% of the diagonal of every vertex.
TEST(SplineAccuracy, ParaboloidMapped) {
  const AnalyticSurface disk = paraboloid_surface(0.5, 57);
  const ComponentEmbedding b = embed_mapped(disk, ManifoldKind::plane);
  expect_accurate("paraboloid (mapped)", disk, b);
  EXPECT_LT(b.vertex_error_max, 0.01);
}

}  // namespace
}  // namespace manifold_uv::testing
