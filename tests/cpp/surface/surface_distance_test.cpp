#include "manifold_uv/surface/surface_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "manifold_uv/error.h"
#include "surface/canonical_surface.h"

namespace manifold_uv {
namespace {

using testing::canonical_embedding;

// In a torus chart s follows the tube angle θ and t the axis angle φ, each spanning 2/3 of a
// turn: an s segment is a meridian arc of length Δθ, a t segment a parallel arc of length
// (3/2 + cos θ) Δφ, exactly.
TEST(SurfaceDistance, MeridianAndParallelArcsOnTheTorusAreExact) {
  auto torus = canonical_embedding(ManifoldKind::torus);
  const double turn = (2.0 / 3) * 2 * M_PI;
  for (double x : {0.3, 0.5, 0.7}) {
    EXPECT_NEAR(segment_length(*torus, 4, {0.3, x}, {0.7, x}), 0.4 * turn, 1e-9);
    const Eigen::Vector3d p = torus->atlas().chart_to_canonical(4, {x, 0.3}).value;
    const double expected = (1.5 + std::cos(testing::torus_angles(p).first)) * 0.4 * turn;
    EXPECT_NEAR(segment_length(*torus, 4, {x, 0.3}, {x, 0.7}), expected, 1e-9 * expected);
  }
}

// Parameter lines are not geodesics, so the §7.2 distance is never shorter than the great-circle
// distance, and for nearby points it is close to it.
TEST(SurfaceDistance, SphereDistanceIsNearTheGreatCircle) {
  auto sphere = canonical_embedding(ManifoldKind::sphere);
  const SurfaceDistance distance(*sphere);
  double worst = 0;
  for (int c = 0; c < 6; ++c)
    for (double a : {0.2, 0.5, 0.8})
      for (double r : {0.02, 0.1, 0.25}) {
        const SurfaceSample p = surface_sample(*sphere, {c, {a, 0.5}});
        const SurfaceSample q = surface_sample(*sphere, {c, {0.5, a + r > 1 ? a - r : a + r}});
        const double great = std::acos(std::clamp(p.position.dot(q.position), -1.0, 1.0));
        const double l = distance(p, q);
        EXPECT_GE(l, great * (1 - 1e-9));
        worst = std::max(worst, l / great - 1);
      }
  EXPECT_LT(worst, 0.08);
}

// Antipodal points that share no chart: the distance goes through an intermediate chart's
// waypoint, so it is at least the great-circle distance π and not much longer.
TEST(SurfaceDistance, PointsWithoutASharedChartGoThroughAnIntermediateChart) {
  auto sphere = canonical_embedding(ManifoldKind::sphere);
  const SurfaceDistance distance(*sphere);
  int pairs = 0;
  double worst = 0;
  for (int c = 0; c < 6; ++c)
    for (double s : {0.1, 0.3, 0.5, 0.7, 0.9})
      for (double t : {0.1, 0.3, 0.5, 0.7, 0.9}) {
        const SurfaceSample a = surface_sample(*sphere, {c, {s, t}});
        const Eigen::Vector3d minus = -a.canonical;
        const SurfaceSample b =
            surface_sample(*sphere, sphere->atlas().manifold_point(minus).front());
        bool shared = false;
        for (const auto& p : a.charts) shared |= coordinates_in(b, p.chart) != nullptr;
        if (shared) continue;
        ++pairs;
        const double l = distance(a, b);
        EXPECT_GE(l, M_PI * (1 - 1e-9));
        worst = std::max(worst, l / M_PI - 1);
      }
  std::printf("%d antipodal pairs without a shared chart, longest %.3f x pi\n", pairs, 1 + worst);
  EXPECT_GT(pairs, 0);
  EXPECT_LT(worst, 0.25);
}

TEST(SurfaceDistance, RejectsBadArguments) {
  auto sphere = canonical_embedding(ManifoldKind::sphere);
  EXPECT_THROW(segment_length(*sphere, 0, {0.4, 0.4}, {0.5, 0.5}, 1), InputError);
  EXPECT_THROW(SurfaceDistance(*sphere, 0), InputError);
  EXPECT_THROW(surface_sample(*sphere, {0, {1.5, 0.5}}), InputError);
  EXPECT_THROW(surface_sample(*sphere, {7, {0.5, 0.5}}), InputError);
}

}  // namespace
}  // namespace manifold_uv
