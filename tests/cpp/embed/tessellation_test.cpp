// The tessellation of the smooth surface: closed where the mesh is, wound like it, and its
// area converging to the quadrature area.
#include <Eigen/Geometry>
#include <map>

#include "embed_test_support.h"
#include "manifold_uv/embed/surface_area.h"
#include "manifold_uv/embed/tessellation.h"
#include "manifold_uv/error.h"

namespace manifold_uv::testing {
namespace {

struct EdgeCount {
  int interior = 0, boundary = 0, other = 0, same_direction = 0;
};

EdgeCount count_edges(const Tessellation& t) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : t.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{f[k], f[(k + 1) % 3]}];
  EdgeCount c;
  std::map<std::pair<int, int>, int> undirected;
  for (const auto& [e, n] : directed) {
    if (n > 1) ++c.same_direction;
    undirected[std::minmax(e.first, e.second)] += n;
  }
  for (const auto& [e, n] : undirected) (n == 2 ? c.interior : n == 1 ? c.boundary : c.other)++;
  return c;
}

double area(const Tessellation& t) {
  double a = 0;
  for (const auto& f : t.triangles)
    a += 0.5 * (t.positions[f[1]] - t.positions[f[0]]).cross(t.positions[f[2]] - t.positions[f[0]]).norm();
  return a;
}

TEST(Tessellation, ClosedSurfacesStayClosedAndConverge) {
  for (const PolygonMesh& mesh : {icosphere(3), torus_surface(3.0, 1.0, 40, 20).mesh}) {
    const ComponentEmbedding e = embed_with(mesh, EmbedMethod::spline).components.at(0);
    ASSERT_TRUE(e.surface);
    double previous = INFINITY;
    for (int k : {1, 2, 4, 8}) {
      const Tessellation t = tessellate(*e.surface, e.map, k);
      const EdgeCount c = count_edges(t);
      EXPECT_EQ(c.boundary, 0);
      EXPECT_EQ(c.other, 0);
      EXPECT_EQ(c.same_direction, 0);
      EXPECT_EQ(t.triangles.size(), e.map.triangles.size() * k * k);
      // Euler characteristic of the refined mesh equals the mesh's.
      const long long chi = static_cast<long long>(t.positions.size()) - c.interior + static_cast<long long>(t.triangles.size());
      EXPECT_EQ(chi, e.map.genus == 1 ? 0 : 2);
      const double gap = std::abs(area(t) - e.area) / e.area;
      EXPECT_LT(gap, previous);
      previous = gap;
      if (k == 8) EXPECT_LT(gap, 1e-3);
      std::printf("[ figures  ] %s k=%d: %zu triangles, area gap %.3e\n", to_string(e.map.manifold).c_str(), k, t.triangles.size(), gap);
    }
  }
}

TEST(Tessellation, BoundaryOfAnOpenCylinder) {
  const AnalyticSurface s = cylinder_surface(1.0, 1.0, 24, 6);
  const ComponentEmbedding e = embed_with(s.mesh, EmbedMethod::spline).components.at(0);
  ASSERT_TRUE(e.surface);
  const Tessellation t = tessellate(*e.surface, e.map, 3);
  const EdgeCount c = count_edges(t);
  EXPECT_EQ(c.boundary, 2 * 24 * 3);
  EXPECT_EQ(c.other, 0);
  EXPECT_EQ(c.same_direction, 0);
  // Normals follow the mesh's winding: outward on this cylinder.
  for (std::size_t i = 0; i < t.positions.size(); ++i) {
    const Eigen::Vector3d radial(t.positions[i].x(), 0, t.positions[i].z());
    EXPECT_GT(t.normals[i].dot(radial), 0.9);
  }
}

TEST(Tessellation, RejectsZeroSegments) {
  const ComponentEmbedding e = embed_with(icosphere(2), EmbedMethod::spline).components.at(0);
  ASSERT_TRUE(e.surface);
  EXPECT_THROW(tessellate(*e.surface, e.map, 0), InputError);
}

}  // namespace
}  // namespace manifold_uv::testing
