// The smoothed sphere map of coarse sphere components (issue #6): still a bijection, every
// triangle charted with corners that are its canonical points, closer to the radial map on an
// icosphere (by the RMS angle after the best rotation); inputs it cannot smooth come back as
// nullopt.
#include "manifold_uv/embed/sphere_map_smoothing.h"

#include <Eigen/SVD>

#include "embed_test_support.h"
#include "manifold_uv/map/sphere_stretch.h"

namespace manifold_uv::testing {
namespace {

// RMS angle between map points and the vertices' directions, after the best rotation.
double angle_from_radial(const PolygonMesh& mesh, const ComponentMap& m) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < m.vertex_ids.size(); ++i)
    H += m.vertex_canonical[i] * mesh.positions[m.vertex_ids[i]].normalized().transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d R = svd.matrixV() * svd.matrixU().transpose();
  double sum = 0;
  for (std::size_t i = 0; i < m.vertex_ids.size(); ++i) {
    const double c = (R * m.vertex_canonical[i]).dot(mesh.positions[m.vertex_ids[i]].normalized());
    sum += std::pow(std::acos(std::clamp(c, -1.0, 1.0)), 2);
  }
  return std::sqrt(sum / m.vertex_ids.size());
}

TEST(SphereMapSmoothing, IcosphereStaysBijectiveAndNearsTheRadialMap) {
  const PolygonMesh mesh = sphere_surface(2.0, 2).mesh;
  const ComponentMap map = parameterize(mesh).components[0];
  ASSERT_TRUE(map.bijective);
  const std::optional<ComponentMap> smooth = smooth_sphere_map(mesh, map);
  ASSERT_TRUE(smooth);
  std::vector<Eigen::Vector3d> canonical(mesh.vertex_count(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < smooth->vertex_ids.size(); ++i)
    canonical[smooth->vertex_ids[i]] = smooth->vertex_canonical[i];
  EXPECT_TRUE(sphere_map_valid(smooth->triangles, canonical));
  EXPECT_EQ(smooth->faces_without_chart, 0);
  const auto atlas = make_atlas(ManifoldKind::sphere, 0);
  double worst = 0;
  for (std::size_t t = 0; t < smooth->triangles.size(); ++t) {
    ASSERT_GE(smooth->triangle_chart[t], 0);
    for (int k = 0; k < 3; ++k)
      worst = std::max(
          worst,
          (atlas->chart_to_canonical(smooth->triangle_chart[t], smooth->corner_st[t][k]).value -
           smooth->corner_canonical[t][k])
              .norm());
  }
  EXPECT_LT(worst, 1e-12);
  const double before = angle_from_radial(mesh, map), after = angle_from_radial(mesh, *smooth);
  std::printf("[ figures  ] icosphere 162 v: angle from the radial map %.4f -> %.4f rad RMS\n",
              before, after);
  // Measured 0.117 -> 0.0915: what it removes is the vertex-scale roughness, and what is left a
  // smooth deviation that the fit follows (K 134% -> 2.1% RMS off).
  EXPECT_LT(after, 0.85 * before);
  EXPECT_NE(smooth->inverse, nullptr);
}

TEST(SphereMapSmoothing, RefusesWhatItCannotSmooth) {
  const PolygonMesh mesh = sphere_surface(2.0, 1).mesh;
  const ComponentMap map = parameterize(mesh).components[0];
  ASSERT_TRUE(smooth_sphere_map(mesh, map));
  ComponentMap broken = map;
  broken.bijective = false;
  EXPECT_FALSE(smooth_sphere_map(mesh, broken));
  broken = map;
  broken.vertex_ids[0] = mesh.vertex_count();  // outside the mesh
  EXPECT_FALSE(smooth_sphere_map(mesh, broken));
  EXPECT_FALSE(smooth_sphere_map(mesh, map, 0));
  // A torus map is not a sphere map.
  const PolygonMesh torus = torus_surface(3.0, 1.0, 12, 6).mesh;
  EXPECT_FALSE(smooth_sphere_map(torus, parameterize(torus).components[0]));
  // A stretch allowance below 1 refuses any change that does not lower the stretch as much.
  EXPECT_FALSE(smooth_sphere_map(mesh, map, kSmoothSphereSweeps, 0.5));
}

}  // namespace
}  // namespace manifold_uv::testing
