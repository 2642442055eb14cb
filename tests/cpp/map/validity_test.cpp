#include "manifold_uv/map/validity.h"

#include <gtest/gtest.h>

#include "manifold_uv/error.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

Eigen::MatrixX2d identity_uv(const DiskMesh& disk) {
  Eigen::MatrixX2d uv(disk.vertex_count(), 2);
  for (int v = 0; v < disk.vertex_count(); ++v) uv.row(v) = disk.positions[v].head<2>().transpose();
  return uv;
}

TEST(Validity, IdentityOfTheSquareIsBijective) {
  const DiskMesh disk = testing::grid_disk(8, 0.2);
  const PlanarValidity v = check_unit_square_map(disk, identity_uv(disk));
  EXPECT_TRUE(v.bijective);
  EXPECT_EQ(v.flipped_faces, 0);
  EXPECT_NEAR(v.area, 1, 1e-12);
  EXPECT_LT(v.area_error, 1e-12);
  EXPECT_EQ(v.boundary_off, 0);
  EXPECT_EQ(v.boundary_order_breaks, 0);
}

TEST(Validity, MirrorImageIsBijectiveToo) {
  const DiskMesh disk = testing::grid_disk(5, 0.2);
  Eigen::MatrixX2d uv = identity_uv(disk);
  uv.col(0) = 1 - uv.col(0).array();
  const PlanarValidity v = check_unit_square_map(disk, uv);
  EXPECT_LT(v.area, 0);
  EXPECT_TRUE(v.bijective);
}

TEST(Validity, FoldedInteriorIsCaught) {
  const DiskMesh disk = testing::grid_disk(6, 0.1);
  Eigen::MatrixX2d uv = identity_uv(disk);
  // Push an interior vertex across its neighbours: areas still sum to 1, but with signs.
  const int v = 3 * 7 + 3;
  uv.row(v) += Eigen::RowVector2d(0.4, 0.0);
  const PlanarValidity r = check_unit_square_map(disk, uv);
  EXPECT_GT(r.flipped_faces, 0);
  EXPECT_LT(r.area_error, 1e-12);
  EXPECT_FALSE(r.bijective);
}

TEST(Validity, ZeroAreaImagesCountAsFlipped) {
  const DiskMesh disk = testing::grid_disk(4, 0);
  Eigen::MatrixX2d uv = identity_uv(disk);
  // Collapse an interior vertex onto a neighbour.
  uv.row(6) = uv.row(7);
  const PlanarValidity r = check_unit_square_map(disk, uv);
  EXPECT_GE(r.flipped_faces, 2);
  EXPECT_EQ(r.smallest_area, 0);
  EXPECT_FALSE(r.bijective);
}

TEST(Validity, BoundaryMustRunOnceRoundTheSquare) {
  const DiskMesh disk = testing::grid_disk(6, 0.2);
  // Shrunk: the area and the boundary are wrong.
  Eigen::MatrixX2d uv = 0.5 * identity_uv(disk);
  PlanarValidity r = check_unit_square_map(disk, uv);
  EXPECT_GT(r.boundary_off, 0);
  EXPECT_NEAR(r.area_error, 0.75, 1e-12);
  EXPECT_FALSE(r.bijective);
  // A boundary vertex slid back along its side past its neighbour.
  uv = identity_uv(disk);
  uv.row(disk.boundary[2]) = Eigen::RowVector2d(0.05, 0);
  r = check_unit_square_map(disk, uv);
  EXPECT_GT(r.boundary_order_breaks, 0);
  EXPECT_FALSE(r.bijective);
  // A boundary vertex pulled inside.
  uv = identity_uv(disk);
  uv.row(disk.boundary[3]) += Eigen::RowVector2d(0, 0.01);
  r = check_unit_square_map(disk, uv);
  EXPECT_EQ(r.boundary_off, 1);
  EXPECT_FALSE(r.bijective);
  // NaN.
  uv = identity_uv(disk);
  uv(10, 0) = NAN;
  r = check_unit_square_map(disk, uv);
  EXPECT_FALSE(r.bijective);
  EXPECT_THROW(check_unit_square_map(disk, uv.topRows(4)), InputError);
}

}  // namespace
}  // namespace manifold_uv
