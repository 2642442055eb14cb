#include "manifold_uv/map/distortion.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "manifold_uv/error.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

Eigen::MatrixX2d affine_uv(const DiskMesh& disk, const Eigen::Matrix2d& a,
                           const Eigen::Vector2d& b) {
  Eigen::MatrixX2d uv(disk.vertex_count(), 2);
  for (int v = 0; v < disk.vertex_count(); ++v)
    uv.row(v) = (a * disk.positions[v].head<2>() + b).transpose();
  return uv;
}

void expect_ideal(const Distortion& d) {
  EXPECT_NEAR(d.area_rms, 0, 1e-12);
  EXPECT_NEAR(d.area_max, 1, 1e-12);
  EXPECT_NEAR(d.conformal_mean, 1, 1e-12);
  EXPECT_NEAR(d.conformal_max, 1, 1e-12);
  EXPECT_NEAR(d.stretch_l2, 1, 1e-12);
  EXPECT_NEAR(d.stretch_linf, 1, 1e-12);
}

TEST(Distortion, SimilaritiesAreIdeal) {
  const DiskMesh disk = testing::grid_disk(7, 0.2);
  expect_ideal(plane_distortion(disk, affine_uv(disk, Eigen::Matrix2d::Identity(), {0, 0})));
  // Scaled, turned and moved: the normalisation makes it ideal too.
  const Eigen::Matrix2d turn = 0.3 * Eigen::Rotation2Dd(0.7).toRotationMatrix();
  const Distortion d = plane_distortion(disk, affine_uv(disk, turn, {0.2, 0.1}));
  expect_ideal(d);
  EXPECT_EQ(d.faces, disk.triangle_count());
  // The mesh turned in space and mapped by its original coordinates.
  DiskMesh turned = disk;
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& p : turned.positions) p = r * p;
  expect_ideal(plane_distortion(turned, affine_uv(disk, Eigen::Matrix2d::Identity(), {0, 0})));
}

TEST(Distortion, AffineStretchGivesTheAnalyticFigures) {
  const DiskMesh disk = testing::grid_disk(6, 0.2);
  for (auto [a, b] : {std::pair{2.0, 0.5}, std::pair{0.3, 0.9}, std::pair{1.0, 4.0}}) {
    // A stretch along a turned axis: σ1/σ2 = max/min whatever the turn.
    const Eigen::Matrix2d rot = Eigen::Rotation2Dd(0.4).toRotationMatrix();
    const Eigen::Matrix2d m = rot * Eigen::Vector2d(a, b).asDiagonal() * rot.transpose();
    const Distortion d = plane_distortion(disk, affine_uv(disk, m, {0, 0}));
    const double hi = std::max(a, b), lo = std::min(a, b);
    EXPECT_NEAR(d.area_rms, 0, 1e-12);
    EXPECT_NEAR(d.area_max, 1, 1e-12);
    EXPECT_NEAR(d.conformal_mean, hi / lo, 1e-10);
    EXPECT_NEAR(d.conformal_max, hi / lo, 1e-10);
    // Image scaled by 1/sqrt(ab): the image -> mesh map has singular values sqrt(ab)/a and
    // sqrt(ab)/b, so L2 = sqrt((a² + b²) / 2ab) and L∞ = sqrt(hi/lo).
    EXPECT_NEAR(d.stretch_l2, std::sqrt((a * a + b * b) / (2 * a * b)), 1e-12);
    EXPECT_NEAR(d.stretch_linf, std::sqrt(hi / lo), 1e-12);
    for (double c : d.conformal) EXPECT_NEAR(c, hi / lo, 1e-10);
  }
}

TEST(Distortion, AreaFiguresOfTwoUnequalTriangles) {
  // Two mesh triangles of equal area mapped to images of areas 1 and 3: r = 1/2 and 3/2.
  const Eigen::Vector3d o(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  std::vector<std::array<Eigen::Vector3d, 3>> mesh{{o, x, y}, {o, x, y}};
  std::vector<std::array<Eigen::Vector3d, 3>> image{{o, 2 * x, y}, {o, 2 * x, 3 * y}};
  const Distortion d = distortion(mesh, image, 0);
  EXPECT_NEAR(d.area_ratio[0], 0.5, 1e-15);
  EXPECT_NEAR(d.area_ratio[1], 1.5, 1e-15);
  EXPECT_NEAR(d.area_rms,
              std::sqrt((std::log(0.5) * std::log(0.5) + std::log(1.5) * std::log(1.5)) / 2),
              1e-14);
  EXPECT_NEAR(d.area_max, 2, 1e-14);
  EXPECT_NEAR(d.conformal[0], 2, 1e-14);
  EXPECT_NEAR(d.conformal[1], 1.5, 1e-14);
  EXPECT_NEAR(d.conformal_mean, 1.75, 1e-14);
  EXPECT_NEAR(d.conformal_max, 2, 1e-14);
  // Image areas 1 and 3 against mesh areas 1/2 and 1/2: 1/s = sqrt(4 / 1) = 2. Sander et
  // al. weigh by surface area: L2² = (½ (1/4 + 1) / 2 + ½ (1/4 + 1/9) / 2) / 1, L∞ = 2 / 1.
  EXPECT_NEAR(d.stretch_l2, 2 * std::sqrt((0.5 * 1.25 / 2 + 0.5 * (0.25 + 1.0 / 9) / 2) / 1), 1e-14);
  EXPECT_NEAR(d.stretch_linf, 2, 1e-14);
}

TEST(Distortion, ZeroAreaMeshFacesAreLeftOut) {
  const Eigen::Vector3d o(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  std::vector<std::array<Eigen::Vector3d, 3>> mesh{{o, x, y}, {o, x, 2 * x}};
  std::vector<std::array<Eigen::Vector3d, 3>> image{{o, x, y}, {o, x, 5 * y}};
  const Distortion d = distortion(mesh, image, 1e-14);
  EXPECT_EQ(d.faces, 1);
  EXPECT_TRUE(std::isnan(d.area_ratio[1]));
  EXPECT_TRUE(std::isnan(d.conformal[1]));
  EXPECT_NEAR(d.area_max, 1, 1e-15);
  EXPECT_NEAR(d.conformal_max, 1, 1e-15);
  // A zero-area image is infinitely distorted.
  image[0] = {o, x, 2 * x};
  EXPECT_TRUE(std::isinf(distortion(mesh, image, 1e-14).conformal_max));
  image.pop_back();
  EXPECT_THROW(distortion(mesh, image, 0), InputError);
  const DiskMesh disk = testing::grid_disk(3, 0);
  EXPECT_THROW(plane_distortion(disk, Eigen::MatrixX2d::Zero(2, 2)), InputError);
}

}  // namespace
}  // namespace manifold_uv
