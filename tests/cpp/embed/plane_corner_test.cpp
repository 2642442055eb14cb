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
    worst_arc = std::max(worst_arc, std::abs(side_position(u, 1, 1) - u));
    worst_sc = std::max(worst_sc, std::abs(side_position(u, 0.5, 0.5) - schwarz_christoffel(u)));
    const double f = side_position(u, 0.5, 1.5);
    EXPECT_GT(f, previous) << "increasing at u = " << u;
    previous = f;
  }
  std::printf("[ figures  ] side position: arc length %.1e, Schwarz-Christoffel %.1e\n", worst_arc,
              worst_sc);
  EXPECT_LT(worst_arc, 1e-9);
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
  const PlaneMap square = build_plane_map(make_disk(grid.positions, triangle_list(triangulated(grid))));
  for (double a : corner_exponents(square.disk, square.corners)) EXPECT_NEAR(a, 1.0, 1e-12);
}

// The mapped paraboloid (issue #6, item 3: 1% RMS): the map the builders make now, not an
// ideal one.
TEST(SquareBoundary, MappedParaboloidCurvatureWithinOnePercent) {
  const AnalyticSurface disk = paraboloid_surface(0.5, 57);
  MeshEmbedding m = embed_with(disk.mesh, EmbedMethod::spline);
  ASSERT_EQ(m.components.size(), 1u);
  const ComponentEmbedding& e = m.components[0];
  ASSERT_TRUE(e.surface) << e.failure;
  EXPECT_EQ(e.map.manifold, ManifoldKind::plane);
  const Accuracy a = measure(e, disk);
  print("paraboloid (mapped, angle-aware corners)", "spline", a, e);
  EXPECT_LT(a.gaussian_rms, 0.01);
  EXPECT_LT(a.mean_rms, 0.01);
  EXPECT_LT(a.area_error, 1e-3);
}

}  // namespace
}  // namespace manifold_uv::testing
