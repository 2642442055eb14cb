// The paper's sphere construction and the relax on the sphere.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "manifold_uv/error.h"
#include "manifold_uv/map/convex_sphere_map.h"
#include "manifold_uv/map/distortion.h"
#include "manifold_uv/map/paper_sphere_map.h"
#include "manifold_uv/map/sphere_relax.h"
#include "manifold_uv/map/symmetric_weights.h"
#include "map/map_test_support.h"
#include "map/mesh_algorithms_support.h"

namespace manifold_uv {
namespace {

struct SphereCheck {
  int folded = 0;
  double solid = 0;
};

SphereCheck check(const testing::TriangleMesh& m, const std::vector<Eigen::Vector3d>& s) {
  SphereCheck c;
  for (const auto& t : m.triangles) {
    const auto &a = s[t[0]], &b = s[t[1]], &d = s[t[2]];
    c.folded += !(sphere_orientation(a, b, d) > 0);
    c.solid += 2 * std::atan2(a.dot(b.cross(d)), 1 + a.dot(b) + b.dot(d) + d.dot(a));
  }
  return c;
}

Distortion sphere_distortion(const testing::TriangleMesh& m,
                             const std::vector<Eigen::Vector3d>& s) {
  std::vector<std::array<Eigen::Vector3d, 3>> mesh, image;
  for (const auto& t : m.triangles) {
    mesh.push_back({m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]});
    image.push_back({s[t[0]], s[t[1]], s[t[2]]});
  }
  return distortion(mesh, image, 1e-14);
}

TEST(PaperSphereMap, IcosphereIsBijectiveWithSixEqualShares) {
  const testing::TriangleMesh m = testing::triangle_mesh(testing::icosphere(4));
  const PaperSphereMap map = paper_sphere_map(m.triangles, m.positions);
  ASSERT_TRUE(map.valid) << map.failure;
  const SphereCheck c = check(m, map.position);
  EXPECT_EQ(c.folded, 0);
  EXPECT_NEAR(c.solid, 4 * M_PI, 1e-9);
  for (const auto& p : map.position) EXPECT_NEAR(p.norm(), 1, 1e-12);
  EXPECT_NEAR(map.cap_area_fraction, 1.0 / 6, 0.02);
  // Every cube face gets a share of the mesh's area near 1/6: count vertex areas per face.
  std::array<double, 6> share{};
  double total = 0;
  for (const auto& t : m.triangles) {
    const double a =
        0.5 *
        (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).norm();
    total += a;
    for (int v : t) {
      const Eigen::Vector3d& p = map.position[v];
      int axis;
      p.cwiseAbs().maxCoeff(&axis);
      share[2 * axis + (p[axis] < 0)] += a / 3;
    }
  }
  for (double s : share) EXPECT_NEAR(s / total, 1.0 / 6, 0.04);
}

TEST(PaperSphereMap, CgalMeshesVerifyOrSayWhy) {
  const std::string dir = testing::cgal_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "CGAL meshes not extracted";
  int valid = 0;
  for (const std::string name :
       {"bear.off", "fandisk.off", "blobby.off", "retinal.off", "spool.off", "cube.off"}) {
    SCOPED_TRACE(name);
    const testing::TriangleMesh m =
        testing::triangle_mesh(testing::read_off_for_tests(dir + "/" + name));
    const PaperSphereMap map = paper_sphere_map(m.triangles, m.positions);
    if (!map.valid) {
      EXPECT_FALSE(map.failure.empty());
      continue;
    }
    ++valid;
    const SphereCheck c = check(m, map.position);
    EXPECT_EQ(c.folded, 0);
    EXPECT_NEAR(c.solid, 4 * M_PI, 1e-9);
    // Less area distortion than the convex construction's squeeze, on these organic shapes.
    const HalfedgeMesh he = m.halfedges();
    const auto convex =
        convex_sphere_map(he, symmetric_mean_value_weights(he, m.positions)).position;
    if (name != "cube.off")
      EXPECT_LT(sphere_distortion(m, map.position).area_rms, sphere_distortion(m, convex).area_rms);
  }
  EXPECT_GE(valid, 5);  // the cube's 12 faces are too few for a cap of 1/6
}

TEST(PaperSphereMap, RefusesAMeshWithBoundary) {
  const DiskMesh d = testing::grid_disk(3, 0);
  EXPECT_THROW(paper_sphere_map(d.triangles, d.positions), InputError);
}

TEST(SphereRelax, KeepsTheMapBijectiveAndSpreadsTheSqueeze) {
  const std::string dir = testing::cgal_meshes_dir();
  if (dir.empty()) GTEST_SKIP() << "CGAL meshes not extracted";
  const testing::TriangleMesh m =
      testing::triangle_mesh(testing::read_off_for_tests(dir + "/bear.off"));
  const HalfedgeMesh he = m.halfedges();
  const std::vector<double> w = symmetric_mean_value_weights(he, m.positions);
  std::vector<Eigen::Vector3d> s = convex_sphere_map(he, w).position;
  const Distortion before = sphere_distortion(m, s);
  const RelaxStats stats = relax_sphere(he, sphere_stretch_weights(he, m.positions, w, s), 5, s);
  EXPECT_GT(stats.moves, 0);
  const SphereCheck c = check(m, s);
  EXPECT_EQ(c.folded, 0);
  EXPECT_NEAR(c.solid, 4 * M_PI, 1e-9);
  for (const auto& p : s) EXPECT_NEAR(p.norm(), 1, 1e-12);
  const Distortion after = sphere_distortion(m, s);
  EXPECT_LT(after.stretch_l2, before.stretch_l2);
  EXPECT_LT(after.area_rms, before.area_rms);
}

TEST(SphereRelax, NeverLeavesTheKernelEvenWithWildWeights) {
  // Weights that pull every vertex hard toward one neighbour would fold a plain centroid
  // iteration; the kernel bound keeps every face positive.
  const testing::TriangleMesh m = testing::triangle_mesh(testing::icosphere(3));
  const HalfedgeMesh he = m.halfedges();
  std::vector<Eigen::Vector3d> s =
      convex_sphere_map(he, symmetric_mean_value_weights(he, m.positions)).position;
  std::vector<double> w(he.halfedge_count(), 1e-6);
  for (int v = 0; v < he.vertex_count(); ++v) w[he.vertex_halfedge(v)] = 1e6;
  const RelaxStats stats = relax_sphere(he, w, 10, s);
  EXPECT_GT(stats.shortened, 0);
  const SphereCheck c = check(m, s);
  EXPECT_EQ(c.folded, 0);
  EXPECT_NEAR(c.solid, 4 * M_PI, 1e-9);
}

TEST(SphereRelax, RefusesBadInput) {
  const testing::TriangleMesh m = testing::triangle_mesh(testing::icosphere(1));
  const HalfedgeMesh he = m.halfedges();
  std::vector<Eigen::Vector3d> s = m.positions;
  const std::vector<double> w(he.halfedge_count(), 1.0);
  EXPECT_THROW(relax_sphere(he, w, -1, s), InputError);
  EXPECT_THROW(relax_sphere(he, std::vector<double>(3, 1.0), 1, s), InputError);
  std::vector<Eigen::Vector3d> short_s(3);
  EXPECT_THROW(relax_sphere(he, w, 1, short_s), InputError);
  const DiskMesh d = testing::grid_disk(3, 0);
  const testing::TriangleMesh disk{d.positions, d.triangles};
  const HalfedgeMesh dh = disk.halfedges();
  std::vector<Eigen::Vector3d> ds = d.positions;
  EXPECT_THROW(relax_sphere(dh, std::vector<double>(dh.halfedge_count(), 1.0), 1, ds), InputError);
  EXPECT_THROW(sphere_stretch_weights(he, m.positions, std::vector<double>(2, 1.0), s), InputError);
}

}  // namespace
}  // namespace manifold_uv
