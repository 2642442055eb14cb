#include "manifold_uv/mesh/halfedge_mesh.h"

#include <gtest/gtest.h>

#include "generated_meshes.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {
namespace {

// The halfedge invariants, on meshes with and without boundary, after re-orientation.
void expect_consistent(const PolygonMesh& mesh) {
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  int boundary = 0;
  for (int h = 0; h < he.halfedge_count(); ++h) {
    ASSERT_EQ(he.twin(he.twin(h)), h);
    ASSERT_NE(he.twin(h), h);
    ASSERT_EQ(he.tail(he.twin(h)), he.head(h));
    ASSERT_EQ(he.face(he.next(h)), he.face(h));
    if (he.is_boundary(h)) {
      ++boundary;
      ASSERT_FALSE(he.is_boundary(he.twin(h))) << "an edge with no face";
      ASSERT_EQ(he.corner(h), -1);
    } else {
      ASSERT_EQ(mesh.corner_vertex[he.corner(h)], he.tail(h));
    }
  }
  // Every face's next() cycle has the polygon's size and visits its corners.
  for (int f = 0; f < he.face_count(); ++f) {
    int n = 0, h = he.face_halfedge(f);
    do {
      ++n;
      h = he.next(h);
    } while (h != he.face_halfedge(f) && n <= mesh.face_size(f));
    EXPECT_EQ(n, mesh.face_size(f));
  }
  // Boundary cycles are the topology's loops.
  std::vector<char> seen(he.halfedge_count(), 0);
  int loops = 0;
  for (int h = 0; h < he.halfedge_count(); ++h) {
    if (!he.is_boundary(h) || seen[h]) continue;
    ++loops;
    for (int g = h; !seen[g]; g = he.next(g)) seen[g] = 1;
  }
  int expected = 0;
  for (const auto& c : topo.components) expected += c.boundary_loops;
  EXPECT_EQ(loops, expected);
  // Rotating around a vertex comes back to where it started after its valence.
  for (int v = 0; v < he.vertex_count(); ++v) {
    const int h0 = he.vertex_halfedge(v);
    if (h0 < 0) continue;
    int h = h0, steps = 0;
    do {
      ASSERT_EQ(he.tail(h), v);
      h = he.rotate(h);
    } while (h != h0 && ++steps < 1000);
    EXPECT_LT(steps, 1000);
  }
}

TEST(HalfedgeMesh, ClosedSurfaces) {
  expect_consistent(testing::icosphere(2));
  expect_consistent(testing::quad_grid(7, 5, true, true));
  expect_consistent(testing::holed_slab(3));
}

TEST(HalfedgeMesh, SurfacesWithBoundary) {
  expect_consistent(testing::quad_grid(4, 3, false, false));
  expect_consistent(testing::quad_grid(6, 3, true, false));
}

TEST(HalfedgeMesh, ReorientedFacesAgreeWithTheirNeighbours) {
  PolygonMesh mesh = testing::icosphere(1);
  for (int f = 0; f < mesh.face_count(); f += 3)
    std::reverse(mesh.corner_vertex.begin() + mesh.face_start[f], mesh.corner_vertex.begin() + mesh.face_start[f + 1]);
  expect_consistent(mesh);
}

}  // namespace
}  // namespace manifold_uv
