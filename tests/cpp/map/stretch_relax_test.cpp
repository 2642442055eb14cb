#include "manifold_uv/map/stretch_relax.h"

#include <gtest/gtest.h>

#include "manifold_uv/error.h"
#include "manifold_uv/map/distortion.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/validity.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

TEST(StretchRelax, LowersStretchAndKeepsTheMapBijectiveOnCgalDisks) {
  const std::string dir = testing::cgal_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "CGAL meshes not extracted";
  int improved = 0, measured = 0;
  for (const std::string name : {"mushroom.off", "lion-head.off", "three_peaks.off", "blob.off",
                                 "plane.off", "patch-01.off"}) {
    SCOPED_TRACE(name);
    const PlaneMap plane =
        build_plane_map(testing::disk_of(testing::read_off_for_tests(dir + "/" + name)));
    Eigen::MatrixX2d uv = plane.uv;
    const Distortion before = plane_distortion(plane.disk, uv);
    const StretchRelaxStats stats = stretch_relax(plane.disk, plane.weights, {}, uv);
    const Distortion after = plane_distortion(plane.disk, uv);
    EXPECT_TRUE(check_unit_square_map(plane.disk, uv).bijective);
    // The relax measures stretch in one pass of its own: the same figure to the last bit.
    EXPECT_EQ(stats.stretch_before, before.stretch_l2);
    EXPECT_EQ(stats.stretch_after, after.stretch_l2);
    EXPECT_LE(after.stretch_l2, before.stretch_l2);
    for (int b : plane.disk.boundary) EXPECT_EQ(uv.row(b), plane.uv.row(b));
    ++measured;
    improved += after.stretch_l2 < 0.8 * before.stretch_l2 && after.area_rms < before.area_rms;
  }
  // Floater's map of a curved disk squeezes its middle: the reweighting spreads it.
  EXPECT_GE(improved, measured - 1);
}

TEST(StretchRelax, LeavesAnIsometricMapAlone) {
  // A flat square grid maps onto the square with no distortion: nothing to improve.
  const PlaneMap plane = build_plane_map(testing::grid_disk(12, 0));
  Eigen::MatrixX2d uv = plane.uv;
  const StretchRelaxStats stats = stretch_relax(plane.disk, plane.weights, {}, uv);
  EXPECT_NEAR(stats.stretch_after, 1.0, 1e-9);
  EXPECT_LT((uv - plane.uv).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(StretchRelax, StretchWeightsAreConvexCombinations) {
  const PlaneMap plane = build_plane_map(testing::grid_disk(8, 0.2, 0.6));
  const std::vector<double> s = vertex_stretch(plane.disk, plane.uv);
  for (double x : s) EXPECT_GT(x, 0);
  const FloaterWeights w = stretch_weights(plane.weights, s);
  for (int v = 0; v < plane.disk.vertex_count(); ++v) {
    if (w.row_size(v) == 0) continue;
    double sum = 0;
    for (int k = w.start[v]; k < w.start[v + 1]; ++k) {
      EXPECT_GT(w.weight[k], 0);
      // Proportional to Floater's weight over the neighbour's stretch.
      EXPECT_NEAR(w.weight[k] / w.weight[w.start[v]],
                  (plane.weights.weight[k] / s[w.neighbour[k]]) /
                      (plane.weights.weight[w.start[v]] / s[w.neighbour[w.start[v]]]),
                  1e-12);
      sum += w.weight[k];
    }
    EXPECT_NEAR(sum, 1, 1e-12);
  }
}

TEST(StretchRelax, RefusesBadInput) {
  const PlaneMap plane = build_plane_map(testing::grid_disk(4, 0));
  Eigen::MatrixX2d uv = plane.uv;
  EXPECT_THROW(stretch_relax(plane.disk, plane.weights, {-1, 0}, uv), InputError);
  EXPECT_THROW(stretch_relax(plane.disk, plane.weights, {0, -2}, uv), InputError);
  std::vector<double> s(plane.disk.vertex_count(), 1.0);
  s[3] = 0;
  EXPECT_THROW(stretch_weights(plane.weights, s), InputError);
  EXPECT_THROW(stretch_weights(plane.weights, std::vector<double>(2, 1.0)), InputError);
  Eigen::MatrixX2d short_uv = uv.topRows(2);
  EXPECT_THROW(vertex_stretch(plane.disk, short_uv), InputError);
  EXPECT_THROW(stretch_relax(plane.disk, plane.weights, {}, short_uv), InputError);
}

}  // namespace
}  // namespace manifold_uv
