#include "manifold_uv/surface/surface_distance.h"

#include <gtest/gtest.h>

#include <cmath>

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

// The two poles on ±y share no chart: the distance goes through an intermediate chart.
TEST(SurfaceDistance, PolesGoThroughAnIntermediateChart) {
  auto sphere = canonical_embedding(ManifoldKind::sphere);
  const SurfaceSample north = surface_sample(*sphere, {0, {0.5, 0.5}});
  const SurfaceSample south = surface_sample(*sphere, {1, {0.5, 0.5}});
  int shared = 0;
  for (const auto& p : north.charts) shared += coordinates_in(south, p.chart) != nullptr;
  ASSERT_EQ(shared, 0);
  const double l = SurfaceDistance(*sphere)(north, south);
  EXPECT_GE(l, M_PI * (1 - 1e-9));
  EXPECT_LT(l, 1.15 * M_PI);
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
