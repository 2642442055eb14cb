// The plane map's corners (issue #6, item 3): a round disk's boundary is smooth, and the unit
// square's corners sit on it. Placed by arc length, the chart → surface map is a cone there
// (E(w) − E(corner) ~ |w| e^(2i arg w)) and the spline's curvature is off by 12% RMS; placed
// after the corners' surface angles (square_boundary.h) it is smooth, E ~ w².
#include <cmath>

#include "embed_test_support.h"
#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/square_boundary.h"

namespace manifold_uv::testing {
namespace {

// ∫_0^u (sin πx)^(-1/2) dx by the substitution x = t² near 0 (and the mirror near 1), a fine
// midpoint rule: the Schwarz–Christoffel boundary correspondence of the round disk onto the
// square, worked out apart from square_boundary's incomplete beta function.
double schwarz_christoffel(double u) {
  auto half = [](double x) {  // ∫_0^x for x ≤ 1/2
    const int n = 200000;
    const double top = std::sqrt(x), h = top / n;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) * h;
      sum += 2 * t / std::sqrt(std::sin(M_PI * t * t));
    }
    return sum * h;
  };
  const double whole = 2 * half(0.5);
  return (u <= 0.5 ? half(u) : whole - half(1 - u)) / whole;
}

TEST(SquareBoundary, SidePositionIsArcLengthAtRightAnglesAndConformalOnARoundDisk) {
  double worst_arc = 0, worst_sc = 0, previous = -1;
  for (int i = 0; i <= 100; ++i) {
    const double u = i / 100.0;
    EXPECT_EQ(side_position(u, 1, 1), u);
    // a = b = 2: I_z(1, 1) = z, so f(u) = sin²(πu/2) (the quadrature, checked analytically).
    worst_arc =
        std::max(worst_arc, std::abs(side_position(u, 2, 2) - std::pow(std::sin(M_PI * u / 2), 2)));
    worst_sc = std::max(worst_sc, std::abs(side_position(u, 0.5, 0.5) - schwarz_christoffel(u)));
    const double f = side_position(u, 0.5, 1.5);
    EXPECT_GT(f, previous) << "increasing at u = " << u;
    previous = f;
  }
  std::printf("[ figures  ] side position: a = b = 2 %.1e, Schwarz-Christoffel %.1e\n", worst_arc,
              worst_sc);
  EXPECT_LT(worst_arc, 1e-8);
  EXPECT_LT(worst_sc, 1e-6);
  EXPECT_EQ(side_position(0, 0.5, 0.5), 0);
  EXPECT_EQ(side_position(1, 0.5, 0.5), 1);
  // Near a smooth corner the chart distance grows like the square root of the arc length.
  const double r = side_position(1e-4, 0.5, 1) / side_position(1e-6, 0.5, 1);
  EXPECT_NEAR(r, 10, 0.05);
}

TEST(SquareBoundary, CornerExponentsFollowTheSurfaceAngle) {
  // The paraboloid's boundary is smooth (α ≈ π), a flat grid's corners are right angles.
  const AnalyticSurface disk = paraboloid_surface(0.5, 20);
  const PlaneMap round = build_plane_map(make_disk(disk.mesh.positions, triangle_list(disk.mesh)));
  for (double a : corner_exponents(round.disk, round.corners)) EXPECT_NEAR(a, 0.5, 0.01);
  const PolygonMesh grid = quad_grid(6, 4, false, false);
  const PlaneMap square =
      build_plane_map(make_disk(grid.positions, triangle_list(triangulated(grid))));
  for (double a : corner_exponents(square.disk, square.corners)) EXPECT_NEAR(a, 1.0, 1e-12);
}

// The mapped paraboloid (issue #6, item 3: 1% RMS over the whole disk), the map the builders
// make. Measured with the corners placed by arc length: K 1.2e-1, H 7.0e-2; after their
// surface angles (E ~ w² at the corners) with the square chart alone: K 3.1e-2, H 6.3e-2,
// all of it in the corners' fans, where the square's (s, t) are singular. With the corner
// charts (corner_charts.h) the surface is regular in some chart everywhere, and the whole disk
// is checked, as are the fans alone (the samples within 0.15 chart units of a corner).
TEST(SquareBoundary, MappedParaboloidCurvature) {
  const AnalyticSurface disk = paraboloid_surface(0.5, 57);
  MeshEmbedding m = embed_with(disk.mesh, EmbedMethod::spline);
  ASSERT_EQ(m.components.size(), 1u);
  const ComponentEmbedding& e = m.components[0];
  ASSERT_TRUE(e.surface) << e.failure;
  ASSERT_EQ(e.map.manifold, ManifoldKind::plane);
  const Accuracy whole = measure(e, disk);
  print("paraboloid (mapped)", "spline", whole, e);
  double dk = 0, dh = 0, tk = 0, th = 0;
  int fan = 0, all = 0;
  const Eigen::Vector3d points[4] = {
      {1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.2, 0.2}, {0.2, 0.6, 0.2}, {0.2, 0.2, 0.6}};
  for (int t = 0; t < static_cast<int>(e.map.triangles.size()); ++t)
    for (const auto& b : points) {
      ++all;
      const Eigen::Vector2d st = e.chart_point(t, b).st;
      const Eigen::Vector2d nearest_corner = st.array().round().matrix();
      if ((st - nearest_corner).norm() >= 0.15) continue;
      ++fan;
      const SurfacePoint p = e.evaluate(t, b);
      const Curvature c = disk.curvature(p.position);
      dk += (p.gaussian - c.gaussian) * (p.gaussian - c.gaussian);
      dh += (p.mean - c.mean) * (p.mean - c.mean);
      tk += c.gaussian * c.gaussian;
      th += c.mean * c.mean;
    }
  const double k_rms = std::sqrt(dk / tk), h_rms = std::sqrt(dh / th);
  std::printf(
      "[ figures  ] paraboloid (mapped) within 0.15 of the corners (%d of %d samples): K rms "
      "%.3e, H rms %.3e\n",
      fan, all, k_rms, h_rms);
  EXPECT_GT(fan, 0.01 * all);
  EXPECT_LT(k_rms, 0.01);
  EXPECT_LT(h_rms, 0.01);
  EXPECT_LT(whole.gaussian_rms, 0.01);
  EXPECT_LT(whole.mean_rms, 0.01);
  EXPECT_LT(whole.area_error, 1e-3);
}

}  // namespace
}  // namespace manifold_uv::testing
