// The n-holed torus inverse map on crowded triangles (issue 5): couplingdown's map has needles
// of hyperbolic area 1e-12 whose connected copies reach |z| = 1 − 4e-5, where a vertex's own
// canonical point came back with its own barycentric coordinate below 1 − 1e-7 at 63 of its
// 1841 vertices (as low as 0.83).
#include <gtest/gtest.h>

#include <cmath>

#include "manifold_uv/atlas/fundamental_polygon.h"
#include "manifold_uv/error.h"
#include "manifold_uv/map/inverse_map.h"

namespace manifold_uv {
namespace {

Eigen::Vector3d point(Complex z) { return {z.real(), z.imag(), 0}; }

// A needle near a point of the central polygon (sides 1e-9 and 1e-13 across), and its
// connected copy moved far out by a product of side pairings.
struct FarNeedle {
  FundamentalPolygon polygon{2};
  std::array<Complex, 3> inside, far;
  Lft out;
  FarNeedle() {
    const Complex a(0.31, 0.12);
    inside = {a, a + Complex(1e-9, 2e-13), a + Complex(3e-10, 5e-13)};
    for (int i = 0; i < 6; ++i) out = (polygon.pairing(i % 2) * out).normalized();
    for (int k = 0; k < 3; ++k) far[k] = out(inside[k]);
  }
};

TEST(NTorusInverse, AVertexOfAFarCrowdedTriangleIsItsCorner) {
  const FarNeedle n;
  ASSERT_GT(std::abs(n.far[0]), 1 - 1e-4);  // the copy lies near the rim, as couplingdown's
  for (int k = 0; k < 3; ++k)               // the copy's corners reduce to the needle's points
    ASSERT_LT(std::abs(n.polygon.reduction(n.far[k])(n.far[k]) - n.inside[k]), 1e-9);
  // A neighbour triangle, so that the query has more than one candidate.
  const Complex b = n.inside[0] + Complex(0, 1e-9);
  const std::vector<std::array<Eigen::Vector3d, 3>> corners{
      {point(n.far[0]), point(n.far[1]), point(n.far[2])},
      {point(n.inside[0]), point(n.inside[2]), point(b)}};
  const std::vector<std::array<Eigen::Vector3d, 3>> anchors{
      {point(n.inside[0]), point(n.inside[1]), point(n.inside[2])},
      {point(n.inside[0]), point(n.inside[2]), point(b)}};
  const auto inverse = make_hyperbolic_inverse_map(2, corners, anchors);
  for (int k = 0; k < 3; ++k) {
    const auto [t, bary] = inverse->locate(point(n.inside[k]));
    ASSERT_GE(t, 0) << "corner " << k;
    const int corner = t == 0 ? k : k == 0 ? 0 : 1;  // vertex 2 is corner 1 of the neighbour
    if (t == 1) ASSERT_NE(k, 1);
    EXPECT_EQ(bary[corner], 1.0) << "corner " << k << " found in triangle " << t;
  }
  // A point inside the needle, at coordinates (0.1, 0.45, 0.45): located there, with
  // coordinates that match the construction to the round-off of its points (1e-16 over the
  // needle's height of 4e-13).
  const Complex q =
      n.inside[0] + 0.45 * (n.inside[1] - n.inside[0]) + 0.45 * (n.inside[2] - n.inside[0]);
  const auto [t, bary] = inverse->locate(point(q));
  EXPECT_EQ(t, 0);
  EXPECT_NEAR(bary[1], 0.45, 1e-3);
  EXPECT_NEAR(bary[2], 0.45, 1e-3);
  EXPECT_NEAR(bary.sum(), 1, 1e-12);
}

TEST(NTorusInverse, CoordinatesAreThoseOfTheOwnCopysKleinImage) {
  // A triangle of ordinary size across the polygon's side: its Klein centroid, in the copy as
  // given, comes back as (1/3, 1/3, 1/3) whichever moved copy holds it.
  const FundamentalPolygon polygon(2);
  const Complex m = polygon.edge_midpoint(0);
  const std::array<Complex, 3> z{0.9 * m, 1.1 * m * Complex(1, 0.05), 1.05 * m * Complex(1, -0.1)};
  std::array<Eigen::Vector3d, 3> anchor;
  for (int k = 0; k < 3; ++k) anchor[k] = point(polygon.reduction(z[k])(z[k]));
  const auto inverse =
      make_hyperbolic_inverse_map(2, {{point(z[0]), point(z[1]), point(z[2])}}, {anchor});
  Complex k(0.0);
  for (const Complex& p : z) k += poincare_to_klein(p);
  const auto [t, bary] = inverse->locate(point(klein_to_poincare(k / 3.0)));
  ASSERT_EQ(t, 0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(bary[i], 1.0 / 3, 1e-12);
}

TEST(NTorusInverse, RejectsAnchorsOfAnotherLength) {
  const FarNeedle n;
  const std::vector<std::array<Eigen::Vector3d, 3>> corners{
      {point(n.far[0]), point(n.far[1]), point(n.far[2])}};
  EXPECT_THROW(make_hyperbolic_inverse_map(2, corners, {corners[0], corners[0]}), InputError);
}

}  // namespace
}  // namespace manifold_uv
