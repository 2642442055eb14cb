// surface_point() against surfaces whose curvature is known in closed form.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "manifold_uv/embed/differential_geometry.h"

namespace manifold_uv {
namespace {

// The jet of z = (a x² + b y²)/2 + c x y at (x, y).
ChartJet<3> graph(double a, double b, double c, double x = 0, double y = 0) {
  ChartJet<3> E;
  E.value = {x, y, (a * x * x + b * y * y) / 2 + c * x * y};
  E.d.col(0) = Eigen::Vector3d(1, 0, a * x + c * y);
  E.d.col(1) = Eigen::Vector3d(0, 1, b * y + c * x);
  E.dd[0] = {0, 0, a};
  E.dd[1] = {0, 0, c};
  E.dd[2] = {0, 0, b};
  return E;
}

// A sphere of radius r by longitude u and latitude v.
ChartJet<3> sphere(double r, double u, double v) {
  ChartJet<3> E;
  const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
  E.value = r * Eigen::Vector3d(cu * cv, su * cv, sv);
  E.d.col(0) = r * Eigen::Vector3d(-su * cv, cu * cv, 0);
  E.d.col(1) = r * Eigen::Vector3d(-cu * sv, -su * sv, cv);
  E.dd[0] = r * Eigen::Vector3d(-cu * cv, -su * cv, 0);
  E.dd[1] = r * Eigen::Vector3d(su * sv, -cu * sv, 0);
  E.dd[2] = r * Eigen::Vector3d(-cu * cv, -su * cv, -sv);
  return E;
}

TEST(DifferentialGeometry, SphereOutwardIsPositive) {
  const SurfacePoint p = surface_point(sphere(2.0, 0.3, 0.4), 1);  // ∂u × ∂v points outward
  EXPECT_NEAR(p.gaussian, 0.25, 1e-12);
  EXPECT_NEAR(p.mean, 0.5, 1e-12);
  EXPECT_NEAR(p.k1, 0.5, 1e-7);
  EXPECT_NEAR(p.k2, 0.5, 1e-7);
  EXPECT_NEAR(p.normal.dot(p.position.normalized()), 1.0, 1e-12);
  EXPECT_NEAR(p.area_element, 4 * std::cos(0.4), 1e-12);
  const SurfacePoint q = surface_point(sphere(2.0, 0.3, 0.4), -1);
  EXPECT_NEAR(q.mean, -0.5, 1e-12);
  EXPECT_NEAR(q.gaussian, 0.25, 1e-12);
  EXPECT_NEAR(q.normal.dot(p.normal), -1.0, 1e-12);
}

TEST(DifferentialGeometry, PrincipalCurvaturesAndDirections) {
  // Normal +z, the surface bends towards it: curvatures −a and −b in the sphere convention.
  const SurfacePoint p = surface_point(graph(3.0, -1.0, 0.0), 1);
  EXPECT_NEAR(p.k1, 1.0, 1e-12);
  EXPECT_NEAR(p.k2, -3.0, 1e-12);
  EXPECT_NEAR(p.gaussian, -3.0, 1e-12);
  EXPECT_NEAR(p.mean, -1.0, 1e-12);
  EXPECT_NEAR(std::abs(p.d1.y()), 1.0, 1e-12);  // k1 = 1 along y
  EXPECT_NEAR(std::abs(p.d2.x()), 1.0, 1e-12);
  EXPECT_NEAR(p.d1.cross(p.d2).dot(p.normal), 1.0, 1e-12);
}

TEST(DifferentialGeometry, SaddleAwayFromTheOrigin) {
  // z = xy, normal up: K = −1/(1 + x² + y²)², and the usual H = −xy/(1 + x² + y²)^{3/2} with
  // the sign flipped by the sphere-positive convention.
  const double x = 0.3, y = -0.7, w = 1 + x * x + y * y;
  const SurfacePoint p = surface_point(graph(0.0, 0.0, 1.0, x, y), 1);
  EXPECT_NEAR(p.gaussian, -1 / (w * w), 1e-12);
  EXPECT_NEAR(p.mean, x * y / std::pow(w, 1.5), 1e-12);
  EXPECT_NEAR(p.k1 * p.k2, p.gaussian, 1e-12);
  EXPECT_NEAR((p.k1 + p.k2) / 2, p.mean, 1e-12);
  EXPECT_NEAR(p.d1.dot(p.d2), 0.0, 1e-12);
  EXPECT_NEAR(p.d1.dot(p.normal), 0.0, 1e-12);
}

TEST(DifferentialGeometry, DegenerateJetGivesNaN) {
  ChartJet<3> E = graph(1, 1, 0);
  E.d.col(1) = E.d.col(0);
  const SurfacePoint p = surface_point(E, 1);
  EXPECT_TRUE(std::isnan(p.gaussian));
  EXPECT_TRUE(std::isnan(p.normal.x()));
  EXPECT_EQ(p.area_element, 0.0);
}

}  // namespace
}  // namespace manifold_uv
