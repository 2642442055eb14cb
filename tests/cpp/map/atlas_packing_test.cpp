#include "manifold_uv/map/atlas_packing.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "generated_meshes.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

// A grid whose faces are split into charts by column band; chart coordinates are the grid's
// own (u, v) shifted per chart, so each band is one island.
struct Fixture {
  PolygonMesh mesh = testing::quad_grid(12, 6, false, false);
  std::vector<Eigen::Vector2d> uv;
  std::vector<int> chart;
  Fixture() {
    for (int f = 0; f < mesh.face_count(); ++f) {
      const int band = (f % 12) / 4;
      chart.push_back(band);
      for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k) {
        const Eigen::Vector3d& p = mesh.positions[mesh.corner_vertex[k]];
        uv.push_back(Eigen::Vector2d(p.x() + band, p.y()));
      }
    }
  }
};

TEST(AtlasPacking, IslandsInsideTheSquareApartByThePadding) {
  Fixture fx;
  const PackOptions options{256, 4};
  const PackedAtlas atlas = pack_atlas(fx.mesh, fx.uv, fx.chart, options);
  EXPECT_EQ(atlas.islands, 3);
  std::vector<Eigen::AlignedBox2d> boxes(atlas.islands);
  for (int f = 0; f < fx.mesh.face_count(); ++f)
    for (int k = fx.mesh.face_start[f]; k < fx.mesh.face_start[f + 1]; ++k) {
      boxes[atlas.face_island[f]].extend(atlas.corner_uv[k]);
      EXPECT_GE(atlas.corner_uv[k].minCoeff(), 4.0 / 256 - 1e-12);
      EXPECT_LE(atlas.corner_uv[k].maxCoeff(), 1 - 4.0 / 256 + 1e-12);
    }
  for (int a = 0; a < atlas.islands; ++a)
    for (int b = a + 1; b < atlas.islands; ++b) {
      // Separated along some axis by at least the padding.
      const Eigen::Vector2d gap = (boxes[a].min() - boxes[b].max()).cwiseMax(boxes[b].min() - boxes[a].max());
      EXPECT_GE(gap.maxCoeff(), 4.0 / 256 - 1e-12) << "islands " << a << " and " << b;
    }
  // Three bands of area 1/3 each: the packed faces' area is the utilisation.
  EXPECT_GT(atlas.utilisation, 0.3);
  EXPECT_LE(atlas.utilisation, 1.0);
}

TEST(AtlasPacking, SameTexelDensityForEveryIsland) {
  Fixture fx;
  // Stretch one band's chart coordinates: after packing its density matches the others.
  for (int f = 0; f < fx.mesh.face_count(); ++f)
    if (fx.chart[f] == 1)
      for (int k = fx.mesh.face_start[f]; k < fx.mesh.face_start[f + 1]; ++k) fx.uv[k] *= 3.0;
  const PackedAtlas atlas = pack_atlas(fx.mesh, fx.uv, fx.chart);
  std::vector<double> area3(3, 0), area2(3, 0);
  for (int f = 0; f < fx.mesh.face_count(); ++f) {
    const int b = fx.mesh.face_start[f];
    const Eigen::Vector2d e1 = atlas.corner_uv[b + 1] - atlas.corner_uv[b], e2 = atlas.corner_uv[b + 3] - atlas.corner_uv[b];
    area2[fx.chart[f]] += std::abs(e1.x() * e2.y() - e1.y() * e2.x());
    area3[fx.chart[f]] += 1.0 / 72;
  }
  EXPECT_NEAR(area2[1] / area3[1], area2[0] / area3[0], 1e-9);
  EXPECT_NEAR(area2[2] / area3[2], area2[0] / area3[0], 1e-9);
}

TEST(AtlasPacking, DisagreeingCoordinatesSplitAnIsland) {
  Fixture fx;
  for (int f = 0; f < fx.mesh.face_count(); ++f) fx.chart[f] = 0;  // one chart, but bands shifted
  EXPECT_EQ(pack_atlas(fx.mesh, fx.uv, fx.chart).islands, 3);
}

TEST(AtlasPacking, Deterministic) {
  Fixture fx;
  EXPECT_EQ(pack_atlas(fx.mesh, fx.uv, fx.chart).corner_uv, pack_atlas(fx.mesh, fx.uv, fx.chart).corner_uv);
}

TEST(AtlasPacking, RejectsPaddingThatCannotFit) {
  Fixture fx;
  EXPECT_THROW(pack_atlas(fx.mesh, fx.uv, fx.chart, {16, 8}), InputError);
  EXPECT_THROW(pack_atlas(fx.mesh, fx.uv, fx.chart, {0, 0}), InputError);
}

// A skew planar quad in 3D laid flat: its edge lengths and diagonals kept (an isometry), its
// winding counter-clockwise, its first corner at the origin and first edge along +u.
TEST(AtlasPacking, LayFlatIsAnIsometryWindingCounterClockwise) {
  PolygonMesh mesh;
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(2.5, 1, 0),
                                   Eigen::Vector3d(-0.5, 1.5, 0)})
    mesh.positions.push_back(turn * p + Eigen::Vector3d(1, -2, 0.5));
  mesh.corner_vertex = {0, 1, 2, 3};
  mesh.face_start = {0, 4};
  const std::vector<Eigen::Vector2d> uv = lay_flat(mesh, 0);
  ASSERT_EQ(uv.size(), 4u);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      EXPECT_NEAR((uv[i] - uv[j]).norm(), (mesh.positions[i] - mesh.positions[j]).norm(), 1e-12);
  double twice_area = 0;
  for (int i = 0; i < 4; ++i) twice_area += uv[i].x() * uv[(i + 1) % 4].y() - uv[i].y() * uv[(i + 1) % 4].x();
  EXPECT_GT(twice_area, 0);
  EXPECT_EQ(uv[0], Eigen::Vector2d::Zero());
  EXPECT_NEAR(uv[1].y(), 0, 1e-12);
  EXPECT_GT(uv[1].x(), 0);
}

TEST(AtlasPacking, LayFlatRefusesAFaceOutOfRangeAndFlattensADegenerateOneToAPoint) {
  PolygonMesh mesh;
  mesh.positions = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 2)};
  mesh.corner_vertex = {0, 1, 2};
  mesh.face_start = {0, 3};
  EXPECT_THROW(lay_flat(mesh, 1), InputError);
  EXPECT_THROW(lay_flat(mesh, -1), InputError);
  for (const Eigen::Vector2d& p : lay_flat(mesh, 0)) EXPECT_EQ(p, Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace manifold_uv
