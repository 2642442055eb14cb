// LimitSurface::mesh_distance: how far the limit surface lies from the flat mesh, the peer that
// coarse embeddings are judged against (coarse_embedding.h).
#include <gtest/gtest.h>

#include <cmath>

#include "limit_test_support.h"
#include "manifold_uv/embed/limit_surface.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

PolygonMesh tetrahedron(double scale, const Eigen::Vector3d& shift) {
  PolygonMesh m;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -1, -1),
                                   Eigen::Vector3d(-1, 1, -1), Eigen::Vector3d(-1, -1, 1)})
    m.positions.push_back(scale * p + shift);
  for (const std::vector<int>& f : {std::vector<int>{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}})
    m.add_face(f);
  return m;
}

// Loop's limit stencil at a valence-3 vertex is 2/5 v + 1/5 Σ neighbours; on a regular
// tetrahedron centred at 0 (Σ neighbours = −v) that is v/5, 0.8 |v| = 0.8 √3 inside. With one
// step per side only the corners are measured.
TEST(LimitMeshDistance, TetrahedronCornersAreTheLoopStencil) {
  const LimitSurface limit(tetrahedron(1, Eigen::Vector3d::Zero()));
  EXPECT_NEAR(limit.mesh_distance({0, 1, 2, 3}, 1), 0.8 * std::sqrt(3.0), 1e-12);
  // Finer grids include the corners, so they can only find more.
  EXPECT_GE(limit.mesh_distance({0, 1, 2, 3}, 8), limit.mesh_distance({0, 1, 2, 3}, 1));
  EXPECT_NEAR(limit.mesh_distance({2}, 1), limit.mesh_distance({0, 1, 2, 3, 3}, 1), 1e-12);
}

// Catmull–Clark's limit stencil at a valence-n vertex is (n² v + 4 Σ e + Σ f) / (n (n + 5)):
// on the cube's corner (1, 1, 1), Σ e = (1, 1, 1) and Σ f = −(1, 1, 1), so the limit point is
// (1, 1, 1) / 2, √3 / 2 away.
TEST(LimitMeshDistance, CubeCornersAreTheCatmullClarkStencil) {
  const LimitSurface limit(testing::quad_cube());
  ASSERT_EQ(limit.scheme(), "catmark");
  EXPECT_NEAR(limit.mesh_distance({0, 1, 2, 3, 4, 5}, 1), std::sqrt(3.0) / 2, 1e-12);
}

// A length, like the surface: it moves with the mesh and scales with it.
TEST(LimitMeshDistance, ScalesWithTheMeshAndIgnoresTranslation) {
  const double d =
      LimitSurface(tetrahedron(1, Eigen::Vector3d::Zero())).mesh_distance({0, 1, 2, 3});
  const double moved =
      LimitSurface(tetrahedron(3, Eigen::Vector3d(5, -2, 7))).mesh_distance({0, 1, 2, 3});
  EXPECT_NEAR(moved, 3 * d, 1e-9 * moved);
  // n-gons (here the prism's caps, Catmull–Clark sub-faces) are measured at corners and centre.
  const LimitSurface prism(testing::prism(5));
  EXPECT_GT(prism.mesh_distance({0, 1}), 0);
  EXPECT_TRUE(std::isfinite(prism.mesh_distance({0, 1, 2, 3, 4, 5, 6})));
}

TEST(LimitMeshDistance, RejectsBadFacesAndSteps) {
  const LimitSurface limit(tetrahedron(1, Eigen::Vector3d::Zero()));
  EXPECT_THROW(limit.mesh_distance({4}), InputError);
  EXPECT_THROW(limit.mesh_distance({-1}), InputError);
  EXPECT_THROW(limit.mesh_distance({0}, 0), InputError);
  EXPECT_EQ(limit.mesh_distance({}), 0.0);
}

}  // namespace
}  // namespace manifold_uv
