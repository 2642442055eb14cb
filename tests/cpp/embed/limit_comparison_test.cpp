// compare_with_limit: the `opensubdiv` fields of `manifold-uv embed`, checked on surfaces whose
// distances and curvature differences are known by construction, and on the analytic sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "limit_test_support.h"
#include "manifold_uv/embed/limit_surface.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

using testing::icosphere;
using testing::quad_grid;

TEST(LimitComparison, KnownOffsetsAndCurvatureShiftsAreMeasured) {
  const PolygonMesh mesh = quad_grid(24, 16, true, true);
  const LimitSurface limit(mesh);
  const double diagonal = bounding_diagonal(mesh);
  std::mt19937 rng(31);
  std::vector<Eigen::Vector3d> samples;
  std::vector<double> gaussian;
  // Half the samples 0.001 diagonals off the surface with K + 0.5 / diagonal^2, the other half
  // 0.003 off with K - 1.5 / diagonal^2 : RMS sqrt((1 + 9) / 2) e-3, max 3e-3, and K RMS
  // difference sqrt((0.25 + 2.25) / 2) in units of 1 / diagonal^2.
  for (int i = 0; i < 600; ++i) {
    const int f = std::uniform_int_distribution<int>(0, mesh.face_count() - 1)(rng);
    const Eigen::Vector2d uv = testing::random_face_point("catmark", 4, rng);
    const LimitPoint p = limit.evaluate(f, uv[0], uv[1]);
    const bool odd = i % 2;
    samples.push_back(p.position + (odd ? -0.003 : 0.001) * diagonal * p.normal);
    gaussian.push_back(p.gaussian + (odd ? -1.5 : 0.5) / (diagonal * diagonal));
  }
  const LimitComparison c = compare_with_limit(limit, diagonal, samples, gaussian);
  EXPECT_EQ(c.scheme, "catmark");
  EXPECT_NEAR(c.distance_rms, std::sqrt(5.0) * 1e-3, 1e-12);
  EXPECT_NEAR(c.distance_max, 3e-3, 1e-12);
  // The foot point moves by < 1e-8 diagonals, so K there changes by far less than the shift.
  EXPECT_NEAR(c.gaussian_rms_difference, std::sqrt(1.25), 1e-5);
}

TEST(LimitComparison, AnalyticSphereAgainstLoopLimitOfIcosphere) {
  // The manifold surface stand-in: the unit sphere with K = 1, sampled at the mesh vertices'
  // directions and between them.
  const PolygonMesh mesh = icosphere(4);
  const LimitSurface limit(mesh);
  const double diagonal = bounding_diagonal(mesh);
  std::mt19937 rng(32);
  std::normal_distribution<double> gauss;
  std::vector<Eigen::Vector3d> samples;
  for (int i = 0; i < 3000; ++i)
    samples.push_back(Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized());
  const std::vector<double> gaussian(samples.size(), 1.0);
  const LimitComparison c = compare_with_limit(limit, diagonal, samples, gaussian);
  // Independent check of the distance: the limit lies inside the sphere by 1 - |S| at the foot.
  const std::vector<ClosestPoint> feet = limit.closest_points(samples);
  double sq = 0, mx = 0;
  for (const ClosestPoint& f : feet) {
    const double gap = 1 - limit.evaluate(f.face, f.u, f.v).position.norm();
    EXPECT_NEAR(f.distance, gap, 1e-6);
    sq += gap * gap, mx = std::max(mx, gap);
  }
  EXPECT_NEAR(c.distance_rms, std::sqrt(sq / feet.size()) / diagonal, 1e-6);
  EXPECT_NEAR(c.distance_max, mx / diagonal, 1e-6);
  std::cout << "unit sphere vs Loop limit of the icosphere (5120 faces): distance_rms "
            << c.distance_rms << ", distance_max " << c.distance_max << ", gaussian_rms_difference "
            << c.gaussian_rms_difference << " (K x diagonal^2; "
            << 100 * c.gaussian_rms_difference / (diagonal * diagonal) << "% of K = 1)\n";
  EXPECT_LT(c.distance_max, 1e-3);
  EXPECT_LT(c.gaussian_rms_difference / (diagonal * diagonal), 0.06);
  EXPECT_GT(c.gaussian_rms_difference, 0);
}

TEST(LimitComparison, RejectsBadInput) {
  const PolygonMesh mesh = icosphere(1);
  const LimitSurface limit(mesh);
  const std::vector<Eigen::Vector3d> one = {{0, 0, 1}};
  EXPECT_THROW(compare_with_limit(limit, 1.0, one, {}), InputError);
  EXPECT_THROW(compare_with_limit(limit, 1.0, one, {1.0, 2.0}), InputError);
  EXPECT_THROW(compare_with_limit(limit, 1.0, {}, {}), InputError);
  EXPECT_THROW(compare_with_limit(limit, 0.0, one, {1.0}), InputError);
  EXPECT_THROW(compare_with_limit(limit, NAN, one, {1.0}), InputError);
  EXPECT_THROW(compare_with_limit(limit, 1.0, one, {NAN}), InputError);
  EXPECT_THROW(compare_with_limit(limit, 1.0, {{0, NAN, 1}}, {1.0}), InputError);
  try {
    compare_with_limit(limit, 1.0, one, {1.0, 2.0});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1 samples but 2 curvatures"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace manifold_uv
