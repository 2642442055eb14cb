// The plane's corner charts (corner_charts.h, issue #6 item 3): z = (R_k (w − corner))^p, the
// jets' chain and product rules, the surface evaluated in the corner chart against the square's
// (s, t), the corners' normals, and bad input.
#include "manifold_uv/embed/corner_charts.h"

#include <Eigen/Geometry>
#include <cmath>

#include "embed_test_support.h"
#include "manifold_uv/embed/tessellation.h"
#include "manifold_uv/error.h"

namespace manifold_uv::testing {
namespace {

TEST(CornerCharts, CoordinateUnfoldsTheQuarterPlaneOntoTheHalfPlane) {
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d c = square_corner(k);
    // The square's two sides at corner k go to the real axis, on opposite sides of 0; the
    // inside to the upper half-plane; |z| = |w − corner|².
    const Eigen::Vector2d next = square_corner((k + 1) % 4), previous = square_corner((k + 3) % 4);
    const Eigen::Vector2d a = corner_coordinate(k, 2, c + 0.3 * (next - c)).value;
    const Eigen::Vector2d b = corner_coordinate(k, 2, c + 0.3 * (previous - c)).value;
    EXPECT_NEAR(a.y(), 0, 1e-15);
    EXPECT_NEAR(b.y(), 0, 1e-15);
    EXPECT_LT(a.x() * b.x(), 0) << "corner " << k;
    EXPECT_NEAR(a.norm(), 0.09, 1e-15);
    const Eigen::Vector2d inside = corner_coordinate(k, 2, Eigen::Vector2d(0.5, 0.5)).value;
    EXPECT_GT(inside.y(), 0) << "corner " << k;
    EXPECT_NEAR(inside.norm(), 0.5, 1e-15);
  }
}

TEST(CornerCharts, CoordinateJetMatchesFiniteDifferences) {
  const double h = 1e-5;
  for (double p : {2.0, 1.5, 0.7})
    for (int k = 0; k < 4; ++k)
      for (const Eigen::Vector2d& st : {Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(0.7, 0.05),
                                        Eigen::Vector2d(0.9, 0.8), Eigen::Vector2d(0.3, 0.6)}) {
        const ChartJet<2> z = corner_coordinate(k, p, st);
        for (int a = 0; a < 2; ++a) {
          const Eigen::Vector2d e = Eigen::Vector2d::Unit(a) * h;
          const ChartJet<2> plus = corner_coordinate(k, p, st + e),
                            minus = corner_coordinate(k, p, st - e);
          EXPECT_LT(((plus.value - minus.value) / (2 * h) - z.d.col(a)).norm(), 1e-8)
              << "p " << p << " corner " << k;
          // dd[0] = ∂ss, dd[1] = ∂st, dd[2] = ∂tt: the derivative of column a in s is dd[a], in t
          // dd[a + 1].
          EXPECT_LT(((plus.d.col(0) - minus.d.col(0)) / (2 * h) - z.dd[a]).norm(), 1e-7);
          EXPECT_LT(((plus.d.col(1) - minus.d.col(1)) / (2 * h) - z.dd[a + 1]).norm(), 1e-7);
        }
        // Conformal: the Jacobian is a rotation times a scale, orientation kept.
        EXPECT_NEAR(z.d(0, 0), z.d(1, 1), 1e-12);
        EXPECT_NEAR(z.d(0, 1), -z.d(1, 0), 1e-12);
        EXPECT_GT(z.d.determinant(), 0);
      }
  const ChartJet<2> at = corner_coordinate(2, 2, Eigen::Vector2d(1, 1));
  EXPECT_EQ(at.value.norm(), 0);
  EXPECT_EQ(at.d.norm(), 0);
}

TEST(CornerCharts, BadInputIsRefused) {
  EXPECT_THROW(square_corner(4), InputError);
  EXPECT_THROW(square_corner(-1), InputError);
  EXPECT_THROW(corner_coordinate(0, 0, Eigen::Vector2d(0.1, 0.1)), InputError);
  EXPECT_THROW(corner_coordinate(0, -2, Eigen::Vector2d(0.1, 0.1)), InputError);
  EXPECT_THROW(CorneredEmbedding(nullptr, {}, {2, 2, 2, 2}, {}), InputError);
  ChartSamples samples;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      samples.st.push_back({i / 9.0, j / 9.0});
      samples.position.push_back({i / 9.0, j / 9.0, 0.0});
    }
  CornerChartOptions crossed;
  crossed.inner_radius = 0.4;
  crossed.outer_radius = 0.3;
  EXPECT_THROW(CorneredEmbedding(fit_spline(samples), {}, {2, 2, 2, 2}, crossed), InputError);
  CornerChartOptions overlapping;
  overlapping.outer_radius = 0.6;
  EXPECT_THROW(CorneredEmbedding(fit_spline(samples), {}, {2, 2, 2, 2}, overlapping), InputError);
  std::array<std::unique_ptr<ChartEmbedding>, 4> one;
  one[1] = fit_spline(samples);
  EXPECT_THROW(CorneredEmbedding(fit_spline(samples), std::move(one), {2, 0, 2, 2}, {}),
               InputError);
  ChartSamples short_positions = samples;
  short_positions.position.pop_back();
  EXPECT_THROW(fit_corner_charts(fit_spline(samples), short_positions, {2, 2, 2, 2}), InputError);
  ComponentMap map;
  map.triangles.push_back({0, 1, 2});
  EXPECT_THROW(corner_powers(map, samples.position), InputError);
  map.triangle_chart.push_back(0);
  map.corner_st.push_back({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)});
  map.triangles[0] = {0, 1, 500};
  EXPECT_THROW(corner_powers(map, samples.position), InputError);
}

// The powers are the corners' surface angles over π/2: hand-made maps whose triangles meet
// corner 0 at known angles (a fan of two right angles: a smooth boundary, p = 2), corner 1 at
// 60°, corner 2 at 10° (p = 1/9, clamped to 1/2), and no vertex on corner 3 (p = 1).
TEST(CornerCharts, PowersAreTheSurfaceAnglesOverARightAngle) {
  std::vector<Eigen::Vector3d> positions = {
      {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {5, 0, 0}, {6, 0, 0}, {5.5, std::sqrt(0.75), 0},
      {9, 0, 0}, {10, 0, 0}};
  const double ten = 10 * M_PI / 180;
  positions.push_back({9 + std::cos(ten), std::sin(ten), 0});
  ComponentMap map;
  auto add = [&](std::array<int, 3> t, std::array<Eigen::Vector2d, 3> st) {
    map.triangles.push_back(t);
    map.triangle_chart.push_back(0);
    map.corner_st.push_back(st);
  };
  const Eigen::Vector2d far(0.5, 0.5), near(0.4, 0.6);
  add({0, 1, 2}, {square_corner(0), far, near});
  add({0, 2, 3}, {square_corner(0), near, far});
  add({4, 5, 6}, {square_corner(1), far, near});
  add({9, 7, 8}, {far, square_corner(2), near});
  const std::array<double, 4> p = corner_powers(map, positions);
  EXPECT_NEAR(p[0], 2, 1e-12);
  EXPECT_NEAR(p[1], 2.0 / 3, 1e-12);
  EXPECT_EQ(p[2], 0.5);
  EXPECT_EQ(p[3], 1);
}

// A flat square grid has right-angled corners: the square chart is regular there and gets no
// corner chart; the ideal disk map puts no vertex on the corners.
TEST(CornerCharts, RightAnglesAndEmptyCornersGetNone) {
  const PolygonMesh grid = quad_grid(12, 12, false, false);
  const MeshEmbedding m = embed_with(grid, EmbedMethod::spline);
  ASSERT_EQ(m.components.size(), 1u);
  const ComponentEmbedding& e = m.components[0];
  ASSERT_TRUE(e.surface) << e.failure;
  for (double p : corner_powers(e.map, grid.positions)) EXPECT_NEAR(p, 1, 1e-9);
  EXPECT_EQ(dynamic_cast<const CorneredEmbedding*>(e.surface->chart_embedding(0)), nullptr);
  ComponentMap empty;
  for (double p : corner_powers(empty, grid.positions)) EXPECT_EQ(p, 1);
}

class MappedParaboloidCorners : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    disk_ = new AnalyticSurface(paraboloid_surface(0.5, 40));
    embedding_ = new MeshEmbedding(embed_with(disk_->mesh, EmbedMethod::spline));
  }
  static void TearDownTestSuite() {
    delete embedding_;
    delete disk_;
  }
  const ComponentEmbedding& component() const { return embedding_->components.at(0); }
  const CorneredEmbedding* cornered() const {
    return dynamic_cast<const CorneredEmbedding*>(component().surface->chart_embedding(0));
  }
  static AnalyticSurface* disk_;
  static MeshEmbedding* embedding_;
};
AnalyticSurface* MappedParaboloidCorners::disk_ = nullptr;
MeshEmbedding* MappedParaboloidCorners::embedding_ = nullptr;

TEST_F(MappedParaboloidCorners, EveryCornerIsSmoothAndHasAChart) {
  ASSERT_TRUE(component().surface) << component().failure;
  for (double p : corner_powers(component().map, disk_->mesh.positions)) EXPECT_NEAR(p, 2, 0.02);
  ASSERT_NE(cornered(), nullptr);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NE(cornered()->corner(k), nullptr) << "corner " << k;
    EXPECT_NEAR(cornered()->power(k), 2, 0.02);
  }
}

// The surface in the corner chart (Re z, 2 Im z) and in the square's (s, t) near the corners: the
// same position, normal, curvatures and principal directions; area elements related by the
// coordinates' Jacobian.
TEST_F(MappedParaboloidCorners, CornerChartAndSquareAgree) {
  ASSERT_NE(cornered(), nullptr);
  const CorneredEmbedding& f = *cornered();
  const int orientation = component().surface->orientation();
  int compared = 0;
  for (int k = 0; k < 4; ++k)
    for (double r : {1e-3, 0.01, 0.05, 0.1, 0.17})
      for (double angle : {0.1, 0.5, 0.9, 1.4}) {
        const Eigen::Vector2d c = square_corner(k);
        const Eigen::Vector2d inward = (Eigen::Vector2d(0.5, 0.5) - c).normalized();
        const Eigen::Rotation2Dd turn(angle - M_PI / 4);
        const Eigen::Vector2d st = c + r * (turn * inward);
        ASSERT_TRUE(st.minCoeff() >= 0 && st.maxCoeff() <= 1);
        const auto regular = f.regular_jet(st);
        ASSERT_TRUE(regular.has_value()) << "corner " << k << " r " << r;
        const SurfacePoint p = surface_point(f.evaluate(st), orientation);
        const SurfacePoint q = surface_point(regular->jet, orientation);
        const double scale = std::abs(q.k1) + std::abs(q.k2) + 1;
        // Round-off grows as |E_w|⁻² ~ r⁻² in the square's (s, t).
        const double tolerance = 1e-11 / (r * r);
        EXPECT_LT((p.position - q.position).norm(), 1e-14);
        EXPECT_LT((p.normal - q.normal).norm(), tolerance);
        EXPECT_NEAR(p.gaussian, q.gaussian, tolerance * scale * scale);
        EXPECT_NEAR(p.mean, q.mean, tolerance * scale);
        EXPECT_NEAR(p.k1, q.k1, tolerance * scale);
        EXPECT_NEAR(p.k2, q.k2, tolerance * scale);
        if (q.k1 - q.k2 > 1e-3 * scale) EXPECT_GT(std::abs(p.d1.dot(q.d1)), 1 - tolerance);
        EXPECT_NEAR(p.area_element, q.area_element * regular->jacobian,
                    1e-12 * p.area_element + 1e-300);
        // Embedding::point takes the regular chart there.
        const SurfacePoint s = component().surface->point(0, st);
        EXPECT_EQ(s.gaussian, q.gaussian);
        EXPECT_NEAR(s.area_element, p.area_element, 1e-12 * p.area_element);
        ++compared;
      }
  EXPECT_EQ(compared, 80);
  EXPECT_FALSE(f.regular_jet(Eigen::Vector2d(0.5, 0.5)).has_value());
  EXPECT_FALSE(f.regular_jet(Eigen::Vector2d(0.25, 0.0)).has_value());
}

// Through the blend ring (inner to outer radius) the composite's derivatives are those of its
// values: the weights' and the power's chain and product rules, checked by central differences.
TEST_F(MappedParaboloidCorners, BlendRingJetMatchesFiniteDifferences) {
  ASSERT_NE(cornered(), nullptr);
  const CorneredEmbedding& f = *cornered();
  const double h = 1e-5;
  double worst_d = 0, worst_dd = 0, scale_d = 0, scale_dd = 0;
  for (int k = 0; k < 4; ++k)
    for (double r : {0.19, 0.24, 0.29, 0.35})
      for (double angle : {0.2, 0.8, 1.3}) {
        const Eigen::Vector2d c = square_corner(k);
        const Eigen::Vector2d inward = (Eigen::Vector2d(0.5, 0.5) - c).normalized();
        const Eigen::Vector2d st = c + r * (Eigen::Rotation2Dd(angle - M_PI / 4) * inward);
        EXPECT_FALSE(f.regular_jet(st).has_value());
        const ChartJet<3> E = f.evaluate(st);
        for (int a = 0; a < 2; ++a) {
          const Eigen::Vector2d e = Eigen::Vector2d::Unit(a) * h;
          const ChartJet<3> plus = f.evaluate(st + e), minus = f.evaluate(st - e);
          worst_d = std::max(worst_d, ((plus.value - minus.value) / (2 * h) - E.d.col(a)).norm());
          worst_dd = std::max(
              worst_dd, ((plus.d.col(0) - minus.d.col(0)) / (2 * h) - E.dd[a]).norm() +
                            ((plus.d.col(1) - minus.d.col(1)) / (2 * h) - E.dd[a + 1]).norm());
          scale_d = std::max(scale_d, E.d.col(a).norm());
          scale_dd = std::max(scale_dd, E.dd[a].norm());
        }
      }
  std::printf(
      "[ figures  ] blend ring: first derivative error %.1e (of %.2f), second %.1e (of %.2f)\n",
      worst_d, scale_d, worst_dd, scale_dd);
  EXPECT_LT(worst_d, 1e-6 * scale_d);
  EXPECT_LT(worst_dd, 1e-5 * scale_dd);
}

// At the corners themselves (s, t) are singular, E_s = E_t = 0; the regular chart gives the
// tessellation finite normals everywhere, along the analytic paraboloid's.
TEST_F(MappedParaboloidCorners, TessellationNormalsAtTheCorners) {
  const ComponentEmbedding& e = component();
  ASSERT_NE(cornered(), nullptr);
  const ChartJet<3> singular = cornered()->evaluate(square_corner(1));
  EXPECT_LT(singular.d.norm(), 1e-12);
  const Tessellation mesh = tessellate(*e.surface, e.map, 2);
  double worst = 0, worst_corner = 0;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3d& x = mesh.positions[i];
    ASSERT_TRUE(mesh.normals[i].allFinite()) << "point " << i;
    const Eigen::Vector3d truth = Eigen::Vector3d(-x.x(), -x.y(), 1).normalized();  // a = 1/2
    worst = std::max(worst, std::acos(std::min(1.0, mesh.normals[i].dot(truth))));
  }
  for (int k = 0; k < 4; ++k) {
    const SurfacePoint p = e.surface->point(0, square_corner(k));
    ASSERT_TRUE(p.normal.allFinite() && std::isfinite(p.gaussian)) << "corner " << k;
    const Eigen::Vector3d& x = p.position;
    const Eigen::Vector3d truth = Eigen::Vector3d(-x.x(), -x.y(), 1).normalized();
    worst_corner = std::max(worst_corner, std::acos(std::min(1.0, p.normal.dot(truth))));
    const Curvature c = disk_->curvature(x);
    EXPECT_NEAR(p.gaussian, c.gaussian, 0.05 * c.gaussian) << "corner " << k;
    EXPECT_NEAR(p.mean, c.mean, 0.05 * std::abs(c.mean)) << "corner " << k;
    EXPECT_EQ(p.area_element, 0);
  }
  std::printf("[ figures  ] tessellation normals: worst %.1e rad, at the corners %.1e rad\n", worst,
              worst_corner);
  EXPECT_LT(worst, 5e-3);
  EXPECT_LT(worst_corner, 5e-3);
}

}  // namespace
}  // namespace manifold_uv::testing
