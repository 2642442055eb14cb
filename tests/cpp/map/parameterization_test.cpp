#include "manifold_uv/map/parameterization.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "generated_meshes.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

double signed_area(const std::array<Eigen::Vector2d, 3>& t) {
  const Eigen::Vector2d a = t[1] - t[0], b = t[2] - t[0];
  return a.x() * b.y() - a.y() * b.x();
}

const double* chart_st(const ComponentMap& c, std::size_t t, int k, int chart) {
  return &c.chart_st[((t * 3 + k) * c.charts + chart) * 2];
}

// The properties every map must have, whatever its manifold.
void expect_valid_map(const PolygonMesh& mesh, ManifoldKind kind) {
  const Parameterization p = parameterize(mesh);
  ASSERT_EQ(p.components.size(), 1u);
  const ComponentMap& c = p.components[0];
  EXPECT_EQ(c.manifold, kind);
  EXPECT_TRUE(c.bijective) << c.failure;
  EXPECT_EQ(c.flipped_faces, 0);
  EXPECT_EQ(c.faces_without_chart, 0);
  const auto atlas = make_atlas(kind, c.genus);

  // Every chart that holds a triangle places its corners on the same canonical point, and
  // the triangle has the same orientation in every chart (the charts share one).
  double sign = 0;
  for (std::size_t t = 0; t < c.triangles.size(); ++t) {
    for (int ch = 0; ch < c.charts; ++ch) {
      if (std::isnan(chart_st(c, t, 0, ch)[0])) continue;
      std::array<Eigen::Vector2d, 3> st;
      for (int k = 0; k < 3; ++k) {
        st[k] = {chart_st(c, t, k, ch)[0], chart_st(c, t, k, ch)[1]};
        ASSERT_TRUE(atlas->in_chart(ch, st[k]));
        const Eigen::Vector3d P = atlas->chart_to_canonical(ch, st[k]).value;
        ASSERT_LT((P - c.corner_canonical[t][k]).norm(), 1e-9) << "triangle " << t << " chart " << ch;
      }
      if (kind != ManifoldKind::sphere) {
        const double a = signed_area(st);
        if (sign == 0) sign = a > 0 ? 1 : -1;
        ASSERT_GT(a * sign, 0) << "triangle " << t << " chart " << ch;
      }
    }
    ASSERT_FALSE(std::isnan(chart_st(c, t, 0, c.triangle_chart[t])[0]));
  }

  // Inverse map: a point of a triangle, made through the atlas, comes back to it.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.05, 0.9);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t t = rng() % c.triangles.size();
    double b1 = u(rng), b2 = u(rng) * (1 - b1);
    const Eigen::Vector3d bary(1 - b1 - b2, b1, b2);
    const int ch = c.triangle_chart[t];
    const Eigen::Vector2d st = atlas->triangle_point(ch, c.corner_st[t], bary);
    const Eigen::Vector3d P = atlas->chart_to_canonical(ch, st).value;
    const auto [found, b] = c.inverse->locate(P);
    ASSERT_EQ(found, static_cast<int>(t));
    ASSERT_LT((b - bary).norm(), 1e-9);
  }

  // The packed atlas: inside the unit square, one island per chart region at most.
  for (const auto& uv : p.corner_atlas_uv) {
    EXPECT_GE(uv.minCoeff(), 0);
    EXPECT_LE(uv.maxCoeff(), 1);
  }
  EXPECT_GT(p.utilisation, 0.1);
  EXPECT_LE(p.utilisation, 1);
}

TEST(Parameterization, Plane) { expect_valid_map(testing::quad_grid(12, 9, false, false), ManifoldKind::plane); }
TEST(Parameterization, Cylinder) { expect_valid_map(testing::quad_grid(20, 6, true, false), ManifoldKind::cylinder); }
TEST(Parameterization, Sphere) { expect_valid_map(testing::icosphere(3), ManifoldKind::sphere); }
TEST(Parameterization, Torus) { expect_valid_map(testing::quad_grid(30, 14, true, true), ManifoldKind::torus); }

TEST(Parameterization, FlatSquareMapsWithoutDistortion) {
  // Floater's linear reproduction: the unit-square grid with its boundary on the square by
  // arc length and its corners on the square's corners is mapped by an isometry.
  const Parameterization p = parameterize(testing::quad_grid(10, 10, false, false));
  const Distortion& d = p.components[0].distortion;
  EXPECT_NEAR(d.area_rms, 0, 1e-9);
  EXPECT_NEAR(d.area_max, 1, 1e-6);
  EXPECT_NEAR(d.conformal_max, 1, 1e-6);
  EXPECT_NEAR(d.stretch_linf, 1, 1e-6);
}

TEST(Parameterization, HolesCappedComponentsAndRejections) {
  // Cylinder capped by --cap-holes all: a sphere whose virtual caps reach no output.
  MapOptions all;
  all.cap_holes = CapHoles::all;
  const PolygonMesh tube = testing::quad_grid(16, 4, true, false);
  const Parameterization p = parameterize(tube, all);
  ASSERT_EQ(p.components[0].manifold, ManifoldKind::sphere);
  EXPECT_TRUE(p.components[0].bijective);
  EXPECT_EQ(p.components[0].triangles.size(), 2u * tube.face_count());
  for (const auto& t : p.components[0].triangles)
    for (int v : t) EXPECT_LT(v, tube.vertex_count());

  EXPECT_THROW(parameterize(testing::quad_grid(9, 3, true, false, true)), InputError);  // Möbius
  // Genus 2 (quads, 3 x 5 cells): the n-holed torus builder maps it (issue #5).
  const Parameterization genus2 = parameterize(testing::holed_slab(2));
  EXPECT_EQ(genus2.components[0].manifold, ManifoldKind::n_torus);
  EXPECT_TRUE(genus2.components[0].bijective) << genus2.components[0].failure;
  EXPECT_TRUE(genus2.components[0].failure.empty());
  EXPECT_EQ(genus2.components[0].flipped_faces, 0);
}

TEST(Parameterization, Deterministic) {
  const PolygonMesh m = testing::quad_grid(14, 9, true, true);
  const Parameterization a = parameterize(m), b = parameterize(m);
  EXPECT_EQ(a.corner_atlas_uv, b.corner_atlas_uv);
  // Bit for bit (chart_st holds NaNs, which compare unequal).
  const auto& x = a.components[0].chart_st;
  const auto& y = b.components[0].chart_st;
  ASSERT_EQ(x.size(), y.size());
  EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace manifold_uv
