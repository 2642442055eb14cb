#include "manifold_uv/mesh/triangulation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "generated_meshes.h"

namespace manifold_uv {
namespace {

double signed_area_z(const PolygonMesh& m, const std::array<int, 3>& t) {
  return 0.5 * (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).z();
}

TEST(Triangulation, NonConvexPolygonGivesPositiveTrianglesCoveringItsArea) {
  // An L-shaped hexagon and a comb-shaped octagon, counter-clockwise in the xy plane.
  for (const std::vector<Eigen::Vector2d>& outline :
       {std::vector<Eigen::Vector2d>{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}},
        std::vector<Eigen::Vector2d>{{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}) {
    PolygonMesh m;
    std::vector<int> face;
    for (const auto& p : outline) {
      face.push_back(m.vertex_count());
      m.positions.push_back({p.x(), p.y(), 0});
    }
    m.add_face(face);
    const Triangulation t = triangulate(m);
    ASSERT_EQ(t.triangles.size(), outline.size() - 2);
    double area = 0;
    for (std::size_t i = 0; i < t.triangles.size(); ++i) {
      EXPECT_GT(signed_area_z(m, t.triangles[i]), 0) << "triangle " << i << " is flipped";
      area += signed_area_z(m, t.triangles[i]);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(m.corner_vertex[t.triangle_corner[i][k]], t.triangles[i][k]);
    }
    EXPECT_NEAR(area, polygon_area(m, 0), 1e-12);
  }
}

TEST(Triangulation, QuadSplitsAlongTheDiagonalInsideIt) {
  // A dart: the diagonal 0-2 lies outside, so only 1-3 gives two positive triangles.
  PolygonMesh m;
  m.positions = {{0, 0, 0}, {2, 1, 0}, {0, 2, 0}, {0.5, 1, 0}};
  m.add_face({0, 1, 2, 3});
  const Triangulation t = triangulate(m);
  ASSERT_EQ(t.triangles.size(), 2u);
  for (const auto& tri : t.triangles) EXPECT_GT(signed_area_z(m, tri), 0);
}

TEST(Triangulation, KeepsFaceAndCornerOfEveryTriangle) {
  const PolygonMesh m = testing::quad_grid(3, 2, false, false);
  const Triangulation t = triangulate(m);
  ASSERT_EQ(t.triangles.size(), 12u);
  for (std::size_t i = 0; i < t.triangles.size(); ++i) {
    const int f = t.triangle_face[i];
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(t.triangle_corner[i][k], m.face_start[f]);
      EXPECT_LT(t.triangle_corner[i][k], m.face_start[f + 1]);
    }
  }
}

}  // namespace
}  // namespace manifold_uv
