// A coarse smooth mesh wants a smooth surface through its vertices, not its facets: on a
// 24 × 12 quad torus (radii 1.5 and 1) the spline's refinement and flat-triangle points must
// leave the facet-vs-smooth gap alone (its sagitta is 0.034, the refinement tolerance 0.037).
// Before the sagitta allowance and the flat_far rule, the refined fit left the torus by 0.34
// and rang.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analytic_surfaces.h"
#include "embed_test_support.h"

namespace manifold_uv {
namespace {

using testing::AnalyticSurface;
using testing::embed_with;
using testing::torus_surface;

TEST(SplineCoarse, TorusStaysOnTheTorusBetweenItsVertices) {
  const AnalyticSurface s = torus_surface(1.5, 1.0, 24, 12);
  MeshEmbedding m = embed_with(s.mesh, EmbedMethod::spline);
  ASSERT_EQ(m.components.size(), 1u);
  const ComponentEmbedding& e = m.components[0];
  ASSERT_TRUE(e.surface) << e.failure;
  // The torus distance of the surface and of the flat mesh at the same mesh points.
  const auto off = [](const Eigen::Vector3d& p) {
    return std::abs(std::hypot(std::hypot(p.x(), p.y()) - 1.5, p.z()) - 1);
  };
  double worst = 0, flat = 0;
  for (int t = 0; t < static_cast<int>(e.map.triangles.size()); ++t)
    for (const Eigen::Vector3d bary :
         {Eigen::Vector3d(1.0 / 3, 1.0 / 3, 1.0 / 3), Eigen::Vector3d(0.5, 0.5, 0),
          Eigen::Vector3d(0.6, 0.2, 0.2)}) {
      worst = std::max(worst, off(e.evaluate(t, bary).position));
      Eigen::Vector3d q = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) q += bary[k] * s.mesh.positions[e.map.triangles[t][k]];
      flat = std::max(flat, off(q));
    }
  const double area_error = std::abs(e.area / s.area - 1);
  std::printf(
      "[ figures  ] torus 24 x 12: %.4f off the torus at worst (the facets %.4f), area "
      "error %.2e\n",
      worst, flat, area_error);
  EXPECT_LT(worst, flat / 2);   // measured 0.025 against the facets' 0.054
  EXPECT_LT(area_error, 2e-3);  // the facets' area is 1.8% short
}

}  // namespace
}  // namespace manifold_uv
