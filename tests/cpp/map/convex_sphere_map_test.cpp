#include "manifold_uv/map/convex_sphere_map.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "generated_meshes.h"
#include "manifold_uv/map/symmetric_weights.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {
namespace {

// Van Oosterom & Strackee: the solid angle of the spherical triangle abc.
double solid_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return 2 * std::atan2(a.dot(b.cross(c)), 1 + a.dot(b) + b.dot(c) + c.dot(a));
}

void expect_bijective(const PolygonMesh& input) {
  const Triangulation t = triangulate(input);
  PolygonMesh mesh;
  mesh.positions = input.positions;
  for (const auto& tri : t.triangles) mesh.add_face({tri[0], tri[1], tri[2]});
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  const SphereMapResult map = convex_sphere_map(he, symmetric_mean_value_weights(he, mesh.positions));
  double total = 0, smallest = 1;
  for (int f = 0; f < he.face_count(); ++f) {
    const int h = he.face_halfedge(f);
    const auto& a = map.position[he.tail(h)];
    const auto& b = map.position[he.head(h)];
    const auto& c = map.position[he.head(he.next(h))];
    smallest = std::min(smallest, a.dot((b - a).cross(c - a)));
    total += solid_angle(a, b, c);
  }
  for (const auto& p : map.position) EXPECT_NEAR(p.norm(), 1.0, 1e-12);
  EXPECT_GT(smallest, 0) << "a face folded";
  EXPECT_NEAR(total, 4 * M_PI, 1e-9);
}

TEST(ConvexSphereMap, Icospheres) {
  for (int level = 0; level <= 4; ++level) expect_bijective(testing::icosphere(level));
}

TEST(ConvexSphereMap, JitteredAndIrregular) {
  PolygonMesh m = testing::icosphere(3);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-0.05, 0.05);
  for (auto& p : m.positions) p += Eigen::Vector3d(d(rng), d(rng), d(rng));
  expect_bijective(m);
  // A long thin closed box (a cylinder capped by the holed-slab construction with no holes).
  expect_bijective(testing::holed_slab(0));
}

}  // namespace
}  // namespace manifold_uv
