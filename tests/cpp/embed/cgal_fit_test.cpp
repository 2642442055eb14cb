// The spline surface on real CGAL meshes whose maps pack some regions densely and stretch
// others (issue #6): its area is the mesh's within a stated factor, its normals agree with the
// mesh's, and it stays near the mesh (distances to OpenSubdiv's Loop limit, relative to the
// diagonal). Where the 1% target is still missed, KnownGap pins the measured figures (each
// fails the day its gap closes).
//
// Why the area bound: a smooth surface through a mesh's vertices is a few percent larger than
// its polyhedron (the sphere's icosahedral meshes: 1 − cos of the edge's half angle), never 2×.
// On main before this fit the surface pleated (folded back and forth between the data points
// where the map stretches the chart): elk 15.9×, rotor 10.8×, cactus 8.0× the mesh's area, with
// 14%, 8% and 6% of the quadrature points' normals against the mesh's, while the signed area
// (area element × normal · mesh normal) stayed at 0.88, 0.17 and 1.01 of it: pleats, not a
// quadrature that counts twice (a 64-point rule per triangle gives the same totals).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <map>
#include <string>

#include "embed_test_support.h"
#include "manifold_uv/io/mesh_io.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

struct Measured {
  double vertex_error_max = 0, vertex_error_rms = 0, distance_rms = 0, distance_max = 0;
  double area_ratio = 0;            // quadrature area / the mesh's
  double flipped = 1;               // share of sample points whose normal opposes the mesh's
  double mean_normal_dot = 0;       // mean normal · mesh normal over the same points
  double worst_facet_distance = 0;  // the flat centroid's distance from the limit where the
                                    // surface's centroid is farthest from it, over the diagonal
};

// Each mesh is embedded once (elk takes about 10 s) and its figures reused by the tests.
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
  r.vertex_error_max = e.vertex_error_max;
  r.vertex_error_rms = e.vertex_error_rms;
  r.distance_rms = e.opensubdiv->distance_rms;
  r.distance_max = e.opensubdiv->distance_max;
  double flat = 0, dot = 0;
  long long samples = 0, flipped = 0;
  const int k = 4;  // a barycentric grid of k steps, interior points
  for (std::size_t t = 0; t < e.map.triangles.size(); ++t) {
    const auto& tri = e.map.triangles[t];
    const Eigen::Vector3d n = (mesh.positions[tri[1]] - mesh.positions[tri[0]])
                                  .cross(mesh.positions[tri[2]] - mesh.positions[tri[0]]);
    flat += 0.5 * n.norm();
    for (int j = 1; j < k; ++j)
      for (int i = 1; i + j < k; ++i) {
        const Eigen::Vector3d bary(double(k - i - j) / k, double(i) / k, double(j) / k);
        const double d = e.evaluate(static_cast<int>(t), bary).normal.dot(n.normalized());
        dot += d;
        flipped += d < 0;
        ++samples;
      }
  }
  {
    const LimitSurface limit(mesh);
    std::vector<Eigen::Vector3d> smooth, facet;
    const Eigen::Vector3d centroid = Eigen::Vector3d::Constant(1.0 / 3);
    for (std::size_t t = 0; t < e.map.triangles.size(); ++t) {
      const auto& tri = e.map.triangles[t];
      smooth.push_back(e.evaluate(static_cast<int>(t), centroid).position);
      facet.push_back((mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) /
                      3);
    }
    const std::vector<ClosestPoint> a = limit.closest_points(smooth),
                                    b = limit.closest_points(facet);
    std::size_t worst = 0;
    for (std::size_t t = 1; t < a.size(); ++t)
      if (a[t].distance > a[worst].distance) worst = t;
    r.worst_facet_distance = b[worst].distance / bounding_diagonal(mesh);
  }
  r.area_ratio = e.area / flat;
  r.flipped = double(flipped) / samples;
  r.mean_normal_dot = dot / samples;
  std::printf(
      "[ figures  ] %s: vertex_error max %.3e rms %.3e, distance rms %.3e max %.3e, area %.3f x "
      "the mesh's, normals: %.2f%% flipped, mean dot %.3f, worst centroid's facet %.3e, %.2f s "
      "(fit %.2f s)\n",
      name.c_str(), r.vertex_error_max, r.vertex_error_rms, r.distance_rms, r.distance_max,
      r.area_ratio, 100 * r.flipped, r.mean_normal_dot, r.worst_facet_distance, e.seconds,
      e.fit_seconds);
  done[name] = r;
  return r;
}

const char* const kMeshes[] = {"elk.off", "rotor.off", "cactus.off", "eight.off"};

// Measured: elk 1.038, rotor 1.010, cactus 1.046, eight 1.014 (before the uneven charts' finer
// grid: 1.065, 1.052, 1.027, 1.014; main's fit before the flat points: 15.9, 10.8, 8.0, 1.014).
TEST(SplineCgal, AreaIsTheMeshsWithinTenPercent) {
  for (const char* name : kMeshes) {
    SCOPED_TRACE(name);
    const double ratio = embed_cgal(name).area_ratio;
    EXPECT_GT(ratio, 0.95);
    EXPECT_LT(ratio, 1.10);
  }
}

// Measured: flipped elk 1.4%, rotor 0.03%, cactus 0.97%, eight 0 (main's fit 14%, 7.6%, 5.6%, 0).
TEST(SplineCgal, NormalsAgreeWithTheMeshs) {
  for (const char* name : kMeshes) {
    SCOPED_TRACE(name);
    const Measured r = embed_cgal(name);
    EXPECT_LT(r.flipped, 0.04);
    EXPECT_GT(r.mean_normal_dot, 0.85);
  }
}

// Measured distance rms: elk 0.11%, rotor 0.46%, cactus 0.14%, eight 0.44%; vertex error rms
// 0.096%, 0.032%, 0.014%, 0.79%.
TEST(SplineCgal, SurfaceFollowsTheMeshOnAverage) {
  for (const char* name : kMeshes) {
    SCOPED_TRACE(name);
    const Measured r = embed_cgal(name);
    EXPECT_LT(r.distance_rms, 1e-2);
    EXPECT_LT(r.vertex_error_rms, 1e-2);
  }
}

// The uneven charts' finer grid (flat_points.h) follows the packed regions' vertices: the worst
// vertex of elk 6.0e-3, rotor 3.4e-3, cactus 1.1e-3 of the diagonal (before: 5.9e-2, 1.3e-2,
// 1.1e-1), and the worst triangle centroid of elk 8.5e-3 and cactus 7.6e-3 from OpenSubdiv's
// limit (before: 2.5e-2, 2.9e-2).
TEST(SplineCgal, WorstPointsWithinOnePercent) {
  for (const char* name : {"elk.off", "rotor.off", "cactus.off"}) {
    SCOPED_TRACE(name);
    EXPECT_LT(embed_cgal(name).vertex_error_max, 1e-2);
  }
  for (const char* name : {"elk.off", "cactus.off"}) {
    SCOPED_TRACE(name);
    EXPECT_LT(embed_cgal(name).distance_max, 1e-2);
  }
}

// rotor's worst centroid (1.25e-2) is on a flat triangle 14% of the diagonal wide beside a
// crease, which the surface follows (to 3e-5) and Loop's limit rounds: the mesh's own facet
// centroid there is as far from the limit (1.25e-2). Fails the day the gap closes.
TEST(SplineCgal, KnownGapRotorLimitRoundsAFlatTriangle) {
  const Measured r = embed_cgal("rotor.off");
  EXPECT_GT(r.distance_max, 1e-2) << "the gap closed: make this a real check";
  EXPECT_LT(r.distance_max, 1.5e-2);
  EXPECT_GT(r.worst_facet_distance, 0.9 * r.distance_max);  // the facet is as far from the limit
}

// eight's charts (genus 2) are evenly sampled (95th/5th percentile spacing 2.9 to 4.0), so it
// keeps the plain fit (no finer grid, no flat points, no levels): vertex error max 3.0e-2,
// distance max 1.26e-2, as before. Fails the day the gap closes.
TEST(SplineCgal, KnownGapEightKeepsThePlainFit) {
  const Measured r = embed_cgal("eight.off");
  EXPECT_GT(r.vertex_error_max, 1e-2) << "the gap closed: make this a real check";
  EXPECT_LT(r.vertex_error_max, 4e-2);
  EXPECT_GT(r.distance_max, 1e-2) << "the gap closed: make this a real check";
  EXPECT_LT(r.distance_max, 2e-2);
}

}  // namespace
}  // namespace manifold_uv
