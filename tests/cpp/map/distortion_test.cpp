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

// The indexed overload and plane_distortion read the corners in place; their figures must be
// the copied corners' to the last bit, on a bumpy disk under a non-affine map.
TEST(Distortion, IndexedTrianglesGiveTheCopiedCornersFiguresBitForBit) {
  DiskMesh disk = testing::grid_disk(9, 0.2);
  for (auto& p : disk.positions) p.z() = 0.3 * std::sin(3 * p.x()) * std::cos(2 * p.y());
  Eigen::MatrixX2d uv(disk.vertex_count(), 2);
  for (int v = 0; v < disk.vertex_count(); ++v) {
    const Eigen::Vector3d& p = disk.positions[v];
    uv.row(v) << p.x() + 0.2 * p.y() * p.y(), 0.7 * p.y() + 0.1 * std::sin(5 * p.x());
  }
  std::vector<std::array<Eigen::Vector3d, 3>> mesh, image;
  for (const auto& t : disk.triangles) {
    std::array<Eigen::Vector3d, 3> m, q;
    for (int k = 0; k < 3; ++k) m[k] = disk.positions[t[k]], q[k] = {uv(t[k], 0), uv(t[k], 1), 0};
    mesh.push_back(m), image.push_back(q);
  }
  const double zero_area = 1e-12;
  const Distortion copied = distortion(mesh, image, zero_area);
  const Distortion indexed = distortion(disk.positions, disk.triangles, image, zero_area);
  ASSERT_EQ(copied.faces, disk.triangle_count());  // no NaN entries to compare
  // Not a map whose figures are trivially equal.
  EXPECT_GT(copied.area_rms, 0.01);
  EXPECT_EQ(indexed.faces, copied.faces);
  EXPECT_EQ(indexed.area_rms, copied.area_rms);
  EXPECT_EQ(indexed.area_max, copied.area_max);
  EXPECT_EQ(indexed.conformal_mean, copied.conformal_mean);
  EXPECT_EQ(indexed.conformal_max, copied.conformal_max);
  EXPECT_EQ(indexed.stretch_l2, copied.stretch_l2);
  EXPECT_EQ(indexed.stretch_linf, copied.stretch_linf);
  EXPECT_EQ(indexed.area_ratio, copied.area_ratio);
  EXPECT_EQ(indexed.conformal, copied.conformal);
  // plane_distortion measures against the disk's own zero-area bound.
  Eigen::AlignedBox3d box;
  for (const auto& p : disk.positions) box.extend(p);
  const double diagonal = box.diagonal().norm();
  const Distortion plane = plane_distortion(disk, uv);
  const Distortion reference = distortion(mesh, image, kZeroAreaTolerance * diagonal * diagonal);
  EXPECT_EQ(plane.area_rms, reference.area_rms);
  EXPECT_EQ(plane.stretch_l2, reference.stretch_l2);
  EXPECT_EQ(plane.conformal_mean, reference.conformal_mean);
  EXPECT_EQ(plane.area_ratio, reference.area_ratio);
}

TEST(Distortion, IndexedTrianglesAreValidated) {
  const DiskMesh disk = testing::grid_disk(3, 0);
  std::vector<std::array<Eigen::Vector3d, 3>> image(disk.triangle_count());
  EXPECT_THROW(distortion(disk.positions, disk.triangles, {}, 0), InputError);
  auto bad = disk.triangles;
  bad[1][2] = disk.vertex_count();
  try {
    distortion(disk.positions, bad, image, 0);
    FAIL() << "an index past the positions was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 1"), std::string::npos) << e.what();
  }
  bad[1][2] = -1;
  EXPECT_THROW(distortion(disk.positions, bad, image, 0), InputError);
}

}  // namespace
}  // namespace manifold_uv
