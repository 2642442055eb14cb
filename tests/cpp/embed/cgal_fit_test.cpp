// The spline surface on real CGAL meshes whose maps pack regions densely (issue #6, item 1):
// the refinement levels hold every vertex within the guard's slip bound (5% of the diagonal;
// along the normal 0.5%), and the surface between the vertices stays near the mesh on
// average. Where the 1% target is still missed, KnownGap pins the measured figures (strict
// expected failures: each fails the day its gap closes).
#include <gtest/gtest.h>

#include <cstdio>

#include "embed_test_support.h"
#include "manifold_uv/io/mesh_io.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

struct Measured {
  double vertex_error_max = 0, distance_rms = 0, distance_max = 0;
};

Measured embed_cgal(const std::string& name) {
  const std::string dir = testing::cgal_meshes_dir();
  EXPECT_FALSE(dir.empty()) << "tests/cgal_data.py could not extract CGAL's meshes";
  const PolygonMesh mesh = read_mesh(dir + "/" + name);
  const MeshEmbedding m = embed(mesh);
  EXPECT_EQ(m.components.size(), 1u);
  const ComponentEmbedding& e = m.components.at(0);
  EXPECT_TRUE(e.surface) << e.failure;
  Measured r;
  if (!e.surface || !e.opensubdiv) return r;
  r = {e.vertex_error_max, e.opensubdiv->distance_rms, e.opensubdiv->distance_max};
  std::printf("[ figures  ] %s: vertex_error_max %.3e, distance rms %.3e max %.3e, %.2f s\n",
              name.c_str(), r.vertex_error_max, r.distance_rms, r.distance_max, e.seconds);
  return r;
}

// elk and rotor: torus maps with area_max up to 6e5; cactus and oblong: genus 0. Measured:
// 0.62%, 0.87%, 1.32%, 0.54% (before the levels: elk 3.5 diagonals).
TEST(SplineCgal, VerticesWithinTheGuardsBound) {
  for (const char* name : {"elk.off", "rotor.off", "cactus.off", "oblong.off"}) {
    SCOPED_TRACE(name);
    const Measured r = embed_cgal(name);
    EXPECT_GT(r.vertex_error_max, 0.0);
    EXPECT_LT(r.vertex_error_max, SplineOptions{}.slip_tolerance);
  }
}

// Before the refinement levels: distance rms 0.42 and max 10.8 diagonals on elk.
TEST(SplineCgal, SurfaceFollowsTheMeshOnAverage) {
  for (const char* name : {"elk.off", "cactus.off"}) {
    SCOPED_TRACE(name);
    EXPECT_LT(embed_cgal(name).distance_rms, 1e-2);
  }
}

// Measured: cactus's worst vertex 1.32% of the diagonal (the 1% target); rotor's and oblong's
// worst triangle centroids 1.6% and 62% of the diagonal from OpenSubdiv's limit (oblong: huge
// triangles whose images cross several charts).
TEST(SplineCgal, KnownGapOnePercentTarget) {
  EXPECT_GT(embed_cgal("cactus.off").vertex_error_max, 1e-2) << "gap closed: make it a check";
  for (const char* name : {"rotor.off", "oblong.off"}) {
    SCOPED_TRACE(name);
    EXPECT_GT(embed_cgal(name).distance_max, 1e-2) << "the gap closed: make this a real check";
  }
}

}  // namespace
}  // namespace manifold_uv
