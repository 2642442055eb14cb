// The limit surface of real meshes from CGAL's data: irregular valences everywhere (elk, genus
// 1), quads (cube_quad), and faces wound inconsistently (cube-shuffled, re-oriented).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "limit_test_support.h"
#include "manifold_uv/embed/limit_surface.h"
#include "manifold_uv/io/mesh_io.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

TEST(LimitCgal, OffsetsFromIrregularMeshesComeBack) {
  for (const char* name : {"elk.off", "cube_quad.off", "cube-shuffled.off"}) {
    SCOPED_TRACE(name);
    const PolygonMesh mesh = testing::read_cgal_mesh(name);
    const LimitSurface limit(mesh);
    const double diagonal = bounding_diagonal(mesh);
    std::mt19937 rng(41);
    std::vector<Eigen::Vector3d> on, off;
    std::vector<LimitPoint> truth;
    for (int i = 0; i < 300; ++i) {
      const int f = std::uniform_int_distribution<int>(0, mesh.face_count() - 1)(rng);
      const Eigen::Vector2d uv = testing::random_face_point(limit.scheme(), mesh.face_size(f), rng);
      truth.push_back(limit.evaluate(f, uv[0], uv[1]));
      on.push_back(truth.back().position);
      off.push_back(truth.back().position + 1e-3 * diagonal * truth.back().normal);
    }
    const auto feet_on = limit.closest_points(on), feet_off = limit.closest_points(off);
    double worst_on = 0, worst_off = 0;
    for (std::size_t i = 0; i < on.size(); ++i) {
      worst_on = std::max(worst_on, feet_on[i].distance / diagonal);
      worst_off = std::max(worst_off, std::abs(feet_off[i].distance / diagonal - 1e-3));
    }
    std::cout << name << " (" << limit.scheme() << ", " << mesh.face_count()
              << " faces): on-surface distance max " << worst_on
              << ", offset 1e-3 recovered within " << worst_off << " (diagonals)\n";
    EXPECT_LT(worst_on, 1e-12);
    EXPECT_LT(worst_off, 1e-9);
  }
}

TEST(LimitCgal, ReorientedCubeHasOneConsistentNormalField) {
  // cube-shuffled.off has faces wound against their neighbours; the limit follows one winding.
  const PolygonMesh mesh = testing::read_cgal_mesh("cube-shuffled.off");
  const LimitSurface limit(mesh);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : mesh.positions) centre += p / mesh.vertex_count();
  int outward = 0, inward = 0;
  std::mt19937 rng(42);
  for (int i = 0; i < 500; ++i) {
    const int f = std::uniform_int_distribution<int>(0, mesh.face_count() - 1)(rng);
    const Eigen::Vector2d uv = testing::random_face_point(limit.scheme(), mesh.face_size(f), rng);
    const LimitPoint p = limit.evaluate(f, uv[0], uv[1]);
    (p.normal.dot(p.position - centre) > 0 ? outward : inward)++;
    EXPECT_GT(p.gaussian, 0);  // a smoothed cube is convex
  }
  EXPECT_TRUE(outward == 0 || inward == 0) << outward << " outward, " << inward << " inward";
}

}  // namespace
}  // namespace manifold_uv
