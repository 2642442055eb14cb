// The spline surface on real CGAL meshes whose maps pack regions densely (issue #6, item 1):
// the refinement levels hold every vertex within the guard's slip bound (5% of the diagonal;
// along the normal 0.5%), and the surface between the vertices stays near the mesh (distances
// to OpenSubdiv's Loop limit, relative to the diagonal). Where the 1% target is still missed,
// KnownGap pins the measured figures (strict expected failures: each fails the day its gap
// closes). Before the refinement levels (main's fit): elk's vertex error 1.2 and distance max
// 1.87 diagonals, rotor's 0.098 and 1.20, cactus's 0.30 and 0.79.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "embed_test_support.h"
#include "manifold_uv/io/mesh_io.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

struct Measured {
  double vertex_error_max = 0, distance_rms = 0, distance_max = 0;
};

// Each mesh is embedded once (elk takes 10 to 20 s) and its figures reused by the tests.
Measured embed_cgal(const std::string& name) {
  static std::map<std::string, Measured> done;
  if (const auto found = done.find(name); found != done.end()) return found->second;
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
  done[name] = r;
  return r;
}

// elk and rotor: torus maps with area_max up to 6e5; cactus: genus 0. Measured: 1.99%,
// 0.57%, 1.29%.
TEST(SplineCgal, VerticesWithinTheGuardsBound) {
  for (const char* name : {"elk.off", "rotor.off", "cactus.off"}) {
    SCOPED_TRACE(name);
    const Measured r = embed_cgal(name);
    EXPECT_GT(r.vertex_error_max, 0.0);
    EXPECT_LT(r.vertex_error_max, SplineOptions{}.slip_tolerance);
  }
}

// The 1% target met: rotor's vertices (0.57%).
TEST(SplineCgal, RotorVerticesWithinOnePercent) {
  EXPECT_LT(embed_cgal("rotor.off").vertex_error_max, 1e-2);
}

// Measured distance rms: elk 0.14%, rotor 0.56%, cactus 0.28%.
TEST(SplineCgal, SurfaceFollowsTheMeshOnAverage) {
  for (const char* name : {"elk.off", "rotor.off", "cactus.off"}) {
    SCOPED_TRACE(name);
    EXPECT_LT(embed_cgal(name).distance_rms, 1e-2);
  }
}

// Measured: the worst triangle centroid of elk 1.08%, rotor 1.69%, cactus 4.5% of the
// diagonal from OpenSubdiv's limit; elk's and cactus's worst vertices 1.99% and 1.29%. Each
// still stays within 5%.
TEST(SplineCgal, KnownGapOnePercentTarget) {
  for (const char* name : {"elk.off", "rotor.off", "cactus.off"}) {
    SCOPED_TRACE(name);
    const Measured r = embed_cgal(name);
    EXPECT_GT(r.distance_max, 1e-2) << "the gap closed: make this a real check";
    EXPECT_LT(r.distance_max, 5e-2);
  }
  for (const char* name : {"elk.off", "cactus.off"}) {
    SCOPED_TRACE(name);
    EXPECT_GT(embed_cgal(name).vertex_error_max, 1e-2) << "the gap closed: make this a check";
  }
}

}  // namespace
}  // namespace manifold_uv
