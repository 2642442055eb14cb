#include "manifold_uv/map/repair.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "manifold_uv/error.h"
#include "manifold_uv/map/convex_sphere_map.h"
#include "manifold_uv/map/grow_disk.h"
#include "manifold_uv/map/plane_builder.h"
#include "manifold_uv/map/symmetric_weights.h"
#include "manifold_uv/map/validity.h"
#include "manifold_uv/topology/homology_basis.h"
#include "map/map_test_support.h"
#include "map/mesh_algorithms_support.h"

namespace manifold_uv {
namespace {

// Moves interior vertex v across the line through two consecutive ring neighbours, past the
// edge by half the vertex's distance to it: the triangle on that edge flips.
void push_across(const DiskMesh& disk, int v, Eigen::MatrixX2d& uv) {
  const VertexStars stars = vertex_stars(disk);
  ASSERT_FALSE(stars.on_boundary[v]);
  const Eigen::Vector2d a = uv.row(stars.begin(v)[0]), b = uv.row(stars.begin(v)[1]);
  const Eigen::Vector2d p = uv.row(v), dir = (b - a).normalized();
  const Eigen::Vector2d foot = a + dir * (p - a).dot(dir);
  uv.row(v) = (foot + 1.5 * (foot - p)).transpose();
}

TEST(Repair, BrokenPlaneMapComesBackBijective) {
  const PlaneMap plane = build_plane_map(testing::grid_disk(24, 0.2, 0.5));
  ASSERT_TRUE(check_unit_square_map(plane.disk, plane.uv).bijective);
  Eigen::MatrixX2d uv = plane.uv;
  // Three spots, one near the square's side.
  for (int v : {12 * 25 + 12, 4 * 25 + 5, 25 + 2}) push_across(plane.disk, v, uv);
  const PlanarValidity broken = check_unit_square_map(plane.disk, uv);
  ASSERT_FALSE(broken.bijective);
  ASSERT_GE(broken.flipped_faces, 3);
  const RepairStats stats = repair_planar_map(plane.disk.triangles, plane.disk.positions, 1.0, uv);
  EXPECT_EQ(stats.flipped_before, broken.flipped_faces);
  EXPECT_EQ(stats.flipped_after, 0);
  EXPECT_GE(stats.regions, 1);
  const PlanarValidity repaired = check_unit_square_map(plane.disk, uv);
  EXPECT_TRUE(repaired.bijective);
  EXPECT_EQ(repaired.flipped_faces, 0);
  // The boundary never moved.
  for (int b : plane.disk.boundary) EXPECT_EQ(uv.row(b), plane.uv.row(b));
  // Far from the spots the map is untouched.
  int untouched = 0;
  for (int v = 0; v < plane.disk.vertex_count(); ++v) untouched += uv.row(v) == plane.uv.row(v);
  EXPECT_GT(untouched, plane.disk.vertex_count() / 2);
}

TEST(Repair, ReprojectingAConvexRegionRestoresFloatersSolution) {
  // A region of a Floater map, scrambled inside but with its boundary intact, is re-solved to
  // the same Floater map (the interior equations are the same).
  const PlaneMap plane = build_plane_map(testing::grid_disk(16, 0.2, 0.3));
  const HalfedgeMesh he = triangle_halfedges(plane.disk.triangles, plane.disk.vertex_count());
  GrowDiskOptions options;
  options.target_faces = 60;
  const GrownDisk region = grow_disk(he, plane.disk.positions, 200, options);
  Eigen::MatrixX2d uv = plane.uv;
  const DiskMesh local = make_disk(plane.disk.positions, [&] {
    std::vector<std::array<int, 3>> t;
    for (int f : region.faces) t.push_back(plane.disk.triangles[f]);
    return t;
  }());
  const VertexStars stars = vertex_stars(local);
  for (int v = 0; v < local.vertex_count(); ++v)
    if (!stars.on_boundary[v]) uv.row(local.vertex_input[v]) += Eigen::RowVector2d(1e-3, -2e-3);
  const RegionProjection r =
      reproject_region(plane.disk.triangles, plane.disk.positions, region.faces, 1.0, uv);
  EXPECT_TRUE(r.accepted);
  EXPECT_GT(r.solved, 5);
  EXPECT_LT((uv - plane.uv).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Repair, BrokenSphereMapComesBackBijective) {
  const testing::TriangleMesh m = testing::triangle_mesh(testing::icosphere(3));
  const HalfedgeMesh he = m.halfedges();
  std::vector<Eigen::Vector3d> sphere =
      convex_sphere_map(he, symmetric_mean_value_weights(he, m.positions)).position;
  // Reflect two vertices across the great circle of an edge of their star.
  for (int v : {50, 400}) {
    const int h = he.vertex_halfedge(v);
    const Eigen::Vector3d a = sphere[he.head(h)], b = sphere[he.head(he.next(h))];
    const Eigen::Vector3d n = a.cross(b).normalized();
    Eigen::Vector3d p = sphere[v];
    p -= 2.5 * p.dot(n) * n;
    sphere[v] = p.normalized();
  }
  auto folded = [&] {
    int n = 0;
    for (const auto& t : m.triangles)
      n += !(sphere_orientation(sphere[t[0]], sphere[t[1]], sphere[t[2]]) > 0);
    return n;
  };
  ASSERT_GT(folded(), 0);
  const RepairStats stats = repair_sphere_map(m.triangles, m.positions, sphere);
  EXPECT_EQ(stats.flipped_after, 0);
  EXPECT_EQ(folded(), 0);
  double solid = 0;
  for (const auto& t : m.triangles) {
    const auto &a = sphere[t[0]], &b = sphere[t[1]], &c = sphere[t[2]];
    solid += 2 * std::atan2(a.dot(b.cross(c)), 1 + a.dot(b) + b.dot(c) + c.dot(a));
  }
  EXPECT_NEAR(solid, 4 * M_PI, 1e-9);
  for (const auto& p : sphere) EXPECT_NEAR(p.norm(), 1, 1e-12);
}

TEST(Repair, ValidMapsAreLeftAlone) {
  const PlaneMap plane = build_plane_map(testing::grid_disk(8, 0.2));
  Eigen::MatrixX2d uv = plane.uv;
  const RepairStats stats = repair_planar_map(plane.disk.triangles, plane.disk.positions, 1.0, uv);
  EXPECT_EQ(stats.flipped_before, 0);
  EXPECT_EQ(stats.attempts, 0);
  EXPECT_EQ(uv, plane.uv);
}

TEST(Repair, RefusesBadInput) {
  const PlaneMap plane = build_plane_map(testing::grid_disk(4, 0));
  Eigen::MatrixX2d uv = plane.uv;
  const auto& t = plane.disk.triangles;
  const auto& p = plane.disk.positions;
  EXPECT_THROW(repair_planar_map(t, p, 0.0, uv), InputError);
  Eigen::MatrixX2d short_uv = uv.topRows(3);
  EXPECT_THROW(repair_planar_map(t, p, 1.0, short_uv), InputError);
  EXPECT_THROW(reproject_region(t, p, {0, 99}, 1.0, uv), InputError);
  // Two faces apart from each other are no disk.
  EXPECT_THROW(reproject_region(t, p, {0, 31}, 1.0, uv), InputError);
  std::vector<Eigen::Vector3d> sphere(3);
  EXPECT_THROW(repair_sphere_map(t, p, sphere), InputError);
}

}  // namespace
}  // namespace manifold_uv

namespace manifold_uv {
namespace {

TEST(Repair, BrokenTorusMapComesBackBijective) {
  const testing::TriangleMesh m = testing::triangle_mesh(testing::quad_grid(24, 12, true, true));
  const HalfedgeMesh he = m.halfedges();
  PeriodicMap map = periodic_harmonic_map(he, homology_basis(he, m.positions),
                                          symmetric_mean_value_weights(he, m.positions));
  auto cover_check = [&](int& flipped) {
    double area = 0;
    flipped = 0;
    for (int f = 0; f < he.face_count(); ++f) {
      const auto c = cover_triangle(he, map, f);
      const double a = 0.5 * signed_area2(c[0], c[1], c[2]);
      flipped += !(a > 0);
      area += a;
    }
    return area;
  };
  int flipped = 0;
  ASSERT_NEAR(cover_check(flipped), 1, 1e-9);
  ASSERT_EQ(flipped, 0);
  // Two vertices away from the square's sides, pushed across an edge of their star (their
  // positions stay in [0,1)², so the translations still hold).
  int broken = 0;
  for (int v = 0; v < he.vertex_count() && broken < 2; ++v) {
    const Eigen::Vector2d p = map.position[v];
    if (p.minCoeff() < 0.3 || p.maxCoeff() > 0.7 || v % 7) continue;
    const int h = he.vertex_halfedge(v);
    const Eigen::Vector2d a = map.position[he.head(h)] + map.shift[h].cast<double>();
    const int g = he.next(h);
    const Eigen::Vector2d b =
        a + map.position[he.head(g)] + map.shift[g].cast<double>() - map.position[he.tail(g)];
    const Eigen::Vector2d dir = (b - a).normalized(), foot = a + dir * (p - a).dot(dir);
    map.position[v] = foot + 1.5 * (foot - p);
    ++broken;
  }
  ASSERT_EQ(broken, 2);
  cover_check(flipped);
  ASSERT_GT(flipped, 0);
  const RepairStats stats = repair_periodic_map(he, m.positions, map, true);
  EXPECT_EQ(stats.flipped_after, 0);
  EXPECT_NEAR(cover_check(flipped), 1, 1e-9);
  EXPECT_EQ(flipped, 0);
  for (const auto& p : map.position) {
    EXPECT_GE(p.minCoeff(), 0);
    EXPECT_LT(p.maxCoeff(), 1);
  }
}

TEST(Repair, PeriodicRepairRefusesBadInput) {
  const testing::TriangleMesh m = testing::triangle_mesh(testing::quad_grid(6, 4, true, true));
  const HalfedgeMesh he = m.halfedges();
  PeriodicMap map;
  map.position.resize(3);
  EXPECT_THROW(repair_periodic_map(he, m.positions, map, true), InputError);
}

}  // namespace
}  // namespace manifold_uv
