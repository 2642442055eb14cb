#include "manifold_uv/map/periodic_strip_map.h"

#include <gtest/gtest.h>

#include <random>

#include "generated_meshes.h"
#include "manifold_uv/error.h"
#include "manifold_uv/map/symmetric_weights.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {
namespace {

using testing::triangulated;

// Every face positive in the cover of the flat cylinder, areas adding up to 1, rims on t = 0
// and t = 1.
void expect_bijective(const PolygonMesh& mesh) {
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  ASSERT_TRUE(same_rim_edges(he).empty());
  const PeriodicMap map = periodic_strip_map(he, mesh.positions, symmetric_mean_value_weights(he, mesh.positions));
  double total = 0, smallest = 1;
  for (int f = 0; f < he.face_count(); ++f) {
    const auto t = cover_triangle(he, map, f);
    const double a = 0.5 * ((t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x());
    smallest = std::min(smallest, a);
    total += a;
  }
  EXPECT_GT(smallest, 0);
  EXPECT_NEAR(std::abs(total), 1.0, 1e-9);
  for (int h = 0; h < he.halfedge_count(); ++h)
    if (he.is_boundary(h)) {
      const double t = map.position[he.tail(h)].y();
      EXPECT_TRUE(t == 0 || t == 1) << t;
    }
}

TEST(PeriodicStripMap, Tube) { expect_bijective(triangulated(testing::quad_grid(24, 6, true, false))); }

TEST(PeriodicStripMap, JitteredTube) {
  PolygonMesh m = triangulated(testing::quad_grid(31, 9, true, false));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> d(-0.01, 0.01);
  for (auto& p : m.positions) p += Eigen::Vector3d(d(rng), d(rng), d(rng));
  expect_bijective(m);
}

TEST(PeriodicStripMap, FindsDividingEdgesAndRejectsOtherTopology) {
  // A one-row tube: every quad's diagonal joins the two rims (fine); a triangle fan across
  // one rim would join two vertices of the same rim.
  const PolygonMesh tube = triangulated(testing::quad_grid(8, 1, true, false));
  const Topology t = analyze(tube);
  const HalfedgeMesh he(tube, t.flipped);
  EXPECT_TRUE(same_rim_edges(he).empty());
  const PolygonMesh disk = triangulated(testing::quad_grid(3, 3, false, false));
  const Topology td = analyze(disk);
  const HalfedgeMesh hd(disk, td.flipped);
  EXPECT_THROW(periodic_strip_map(hd, disk.positions, std::vector<double>(hd.halfedge_count(), 1.0)), InputError);
}

}  // namespace
}  // namespace manifold_uv
