// Mesh points of n-holed torus triangles that no chart window holds (in_extended_frame): the
// triangle is parametrised in its chart's extended frame and each point carried by one exact
// LFT into the chart whose partition region holds it (mesh_point.h). CGAL's 3torus keeps 16
// such triangles. (embed still refuses such components: on couplingdown and turbine some
// points' frames fail, see the README.)
#include <gtest/gtest.h>

#include <cmath>

#include "manifold_uv/atlas/n_torus.h"
#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/map/parameterization.h"
#include "map/map_test_support.h"

namespace manifold_uv::testing {
namespace {

PolygonMesh three_torus() {
  const std::string dir = cgal_meshes_dir();
  EXPECT_FALSE(dir.empty()) << "tests/cgal_data.py could not extract CGAL's meshes";
  return read_mesh(dir + "/3torus.off");
}

TEST(ExtendedMeshPoint, PointsGoIntoAChartHoldingThemThroughTheTrianglesFrame) {
  const ComponentMap m = parameterize(three_torus()).components.at(0);
  const NTorusAtlas atlas(m.genus);
  std::vector<Eigen::Vector3d> canonical_of(m.vertex_ids.size() + m.triangles.size() * 3);
  for (std::size_t i = 0; i < m.vertex_ids.size(); ++i) canonical_of.at(m.vertex_ids[i]) = m.vertex_canonical[i];
  constexpr int k = 6;
  int extended = 0, points = 0, located = 0;
  double worst_corner = 0, worst_st = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (!in_extended_frame(m, static_cast<int>(t))) continue;
    ++extended;
    for (int j = 0; j <= k; ++j)
      for (int i = 0; i + j <= k; ++i) {
        const Eigen::Vector3d bary(double(k - i - j) / k, double(i) / k, double(j) / k);
        const MeshPointChart p = mesh_point_chart(atlas, m, static_cast<int>(t), bary);
        ASSERT_TRUE(p.frame) << "triangle " << t;
        ASSERT_TRUE(atlas.in_chart(p.chart, p.st)) << "triangle " << t;
        const Eigen::Vector3d P = atlas.chart_to_canonical(p.chart, p.st).value;
        EXPECT_EQ(p.chart, atlas.partition_chart(P));
        // The quadratures' parametrisation gives the point back.
        worst_st = std::max(worst_st, (mesh_point_st(atlas, p, bary) - p.st).norm());
        const int corner = bary.maxCoeff() == 1 ? static_cast<int>(bary[1] == 1) + 2 * (bary[2] == 1) : -1;
        if (corner >= 0) {
          worst_corner = std::max(worst_corner, (P - canonical_of.at(m.triangles[t][corner])).norm());
        } else if (bary.minCoeff() > 0) {
          // Inside: a point of this triangle, never of another (locate has gaps on 3torus's
          // huge triangles, extended_frame_test.cpp).
          const int found = m.inverse->locate(P).first;
          EXPECT_TRUE(found == static_cast<int>(t) || found < 0) << "triangle " << t << " in " << found;
          located += found == static_cast<int>(t);
          ++points;
        }
      }
  }
  EXPECT_GT(extended, 0);
  EXPECT_GT(located, points / 2);
  EXPECT_LT(worst_corner, 1e-9);
  EXPECT_EQ(worst_st, 0);
  std::printf("[ figures  ] 3torus: %d extended triangles, corners back to %.1e, %d of %d inside "
              "points located in their own triangle\n",
              extended, worst_corner, located, points);
}

TEST(ExtendedMeshPoint, WindowTrianglesKeepTheirChartAndParametrisation) {
  const ComponentMap m = parameterize(three_torus()).components.at(0);
  const NTorusAtlas atlas(m.genus);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (in_extended_frame(m, static_cast<int>(t))) continue;
    const Eigen::Vector3d bary(0.2, 0.3, 0.5);
    const MeshPointChart p = mesh_point_chart(atlas, m, static_cast<int>(t), bary);
    EXPECT_FALSE(p.frame);
    EXPECT_EQ(p.st, atlas.triangle_point(p.chart, p.corners, bary));
    EXPECT_EQ(mesh_point_st(atlas, p, bary), p.st);
  }
}

TEST(ExtendedMeshPoint, BadMeshPointsAreRefused) {
  const ComponentMap m = parameterize(three_torus()).components.at(0);
  const NTorusAtlas atlas(m.genus);
  int t = 0;
  while (!in_extended_frame(m, t)) ++t;
  EXPECT_THROW(mesh_point_chart(atlas, m, -1, {1, 0, 0}), InputError);
  EXPECT_THROW(mesh_point_chart(atlas, m, static_cast<int>(m.triangles.size()), {1, 0, 0}),
               InputError);
  EXPECT_THROW(mesh_point_chart(atlas, m, t, {NAN, 0.5, 0.5}), InputError);
  // Far past the triangle: its Klein combination leaves the disk.
  EXPECT_THROW(mesh_point_chart(atlas, m, t, {-40, 20, 21}), InputError);
}

}  // namespace
}  // namespace manifold_uv::testing
