#include "manifold_uv/surface/point_distribution.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "generated_meshes.h"
#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/error.h"
#include "surface/canonical_surface.h"
#include "surface/surface_measures.h"

namespace manifold_uv {
namespace {

// Every surface point within about d of a sample, no two samples closer than about d.
void expect_spread(const Embedding& surface, double d, double area, const char* name) {
  PointOptions o;
  o.spacing = d;
  const auto start = std::chrono::steady_clock::now();
  const PointDistribution r = distribute_points(surface, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const testing::Spread s = testing::spread(surface, r.points, d);
  std::printf(
      "%s: d %.3f, %zu points (area / (sqrt(3)/2 d^2) = %.0f), %d iterations, %d added, "
      "%d deleted, closest %.3f d, coverage %.3f d, %.2f s\n",
      name, d, r.points.size(), area / (0.866 * d * d), r.iterations, r.added, r.deleted, s.closest,
      s.coverage, seconds);
  EXPECT_GE(s.closest, 0.8);
  EXPECT_LE(s.coverage, 1.1);
  EXPECT_NEAR(r.closest, s.closest, 1e-9);
}

TEST(PointDistribution, CanonicalSphere) {
  expect_spread(*testing::canonical_embedding(ManifoldKind::sphere), 0.3, 4 * M_PI, "sphere");
}

TEST(PointDistribution, CanonicalTorus) {
  expect_spread(*testing::canonical_embedding(ManifoldKind::torus), 0.5, 6 * M_PI * M_PI, "torus");
}

// The whole pipeline: a mesh, its map and its spline embedding.
TEST(PointDistribution, EmbeddedTorusMesh) {
  const PolygonMesh mesh = testing::quad_grid(24, 12, true, true);
  EmbedOptions eo;
  eo.compare_limit = false;
  const MeshEmbedding e = embed(mesh, eo);
  ASSERT_EQ(e.components.size(), 1u);
  ASSERT_TRUE(e.components[0].surface) << e.components[0].failure;
  expect_spread(*e.components[0].surface, 0.6, e.components[0].area, "embedded torus mesh");
}

TEST(PointDistribution, RejectsBadOptions) {
  auto sphere = testing::canonical_embedding(ManifoldKind::sphere);
  PointOptions o;
  EXPECT_THROW(distribute_points(*sphere, o), InputError);  // spacing 0
  o.spacing = 0.3;
  o.add_delete_every = 0;
  EXPECT_THROW(distribute_points(*sphere, o), InputError);
  o.add_delete_every = 10;
  o.max_iterations = -1;
  EXPECT_THROW(distribute_points(*sphere, o), InputError);
}

}  // namespace
}  // namespace manifold_uv
