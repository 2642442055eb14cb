#include "manifold_uv/surface/curvature_lines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "manifold_uv/error.h"
#include "surface/canonical_surface.h"

namespace manifold_uv {
namespace {

// On the torus the lines of k1 (= 1, the tube's curvature) are meridians, those of k2 are
// parallels: every chord of a traced line follows the analytic direction at its midpoint.
TEST(CurvatureLines, TorusLinesAreMeridiansAndParallels) {
  auto torus = testing::canonical_embedding(ManifoldKind::torus);
  LineOptions o;
  o.spacing = 0.5;
  const std::vector<CurvatureLine> lines = trace_curvature_lines(*torus, o);
  int counts[2] = {0, 0}, closed = 0;
  double worst = 0, sum = 0, length_error = 0;
  long chords = 0;
  for (const CurvatureLine& line : lines) {
    ++counts[line.family - 1];
    closed += line.closed;
    double length = 0;
    for (std::size_t k = 0; k + 1 < line.points.size(); ++k) {
      const Eigen::Vector3d chord = line.points[k + 1] - line.points[k];
      const Eigen::Vector3d mid = 0.5 * (line.points[k + 1] + line.points[k]);
      const auto [theta, phi] = testing::torus_angles(mid);
      const Eigen::Vector3d meridian(-std::sin(theta) * std::cos(phi),
                                     -std::sin(theta) * std::sin(phi), std::cos(theta));
      const Eigen::Vector3d parallel(-std::sin(phi), std::cos(phi), 0);
      const Eigen::Vector3d& expected = line.family == 1 ? meridian : parallel;
      const double angle = std::acos(std::min(1.0, std::abs(chord.normalized().dot(expected))));
      worst = std::max(worst, angle);
      sum += angle;
      ++chords;
      length += chord.norm();
    }
    if (line.closed && line.family == 1)
      length_error = std::max(length_error, std::abs(length / (2 * M_PI) - 1));
  }
  std::printf(
      "torus: %d meridians, %d parallels, %d closed; chord angle error max %.2e rad, "
      "mean %.2e rad over %ld chords; closed meridian length error %.2e\n",
      counts[0], counts[1], closed, worst, sum / chords, chords, length_error);
  EXPECT_LT(worst, 1e-3);
  // Meridians 0.5 apart on the outer equator (radius 2.5): about 2π·2.5/0.5 of them, fewer
  // where they crowd on the inner side and stop; at least the inner circle's 2π·0.5/0.5.
  EXPECT_GE(counts[0], 6);
  EXPECT_GE(counts[1], 6);
  EXPECT_GE(closed, 6);
  EXPECT_LT(length_error, 0.02);
}

// Every point of a sphere is an umbilic: no line starts.
TEST(CurvatureLines, SphereHasNoLines) {
  auto sphere = testing::canonical_embedding(ManifoldKind::sphere);
  LineOptions o;
  o.spacing = 0.5;
  EXPECT_TRUE(trace_curvature_lines(*sphere, o).empty());
}

TEST(CurvatureLines, RejectsBadOptions) {
  auto torus = testing::canonical_embedding(ManifoldKind::torus);
  LineOptions o;
  EXPECT_THROW(trace_curvature_lines(*torus, o), InputError);  // spacing 0
  o.spacing = 0.5;
  o.step = 0;
  EXPECT_THROW(trace_curvature_lines(*torus, o), InputError);
  o.step = 0.1;
  o.stop = 1;
  EXPECT_THROW(trace_curvature_lines(*torus, o), InputError);
  o.stop = 0.5;
  o.max_steps = 0;
  EXPECT_THROW(trace_curvature_lines(*torus, o), InputError);
}

}  // namespace
}  // namespace manifold_uv
