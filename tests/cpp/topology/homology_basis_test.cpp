#include "manifold_uv/topology/homology_basis.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "generated_meshes.h"
#include "manifold_uv/error.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {
namespace {

void expect_basis(const PolygonMesh& mesh, int genus) {
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  const HomologyBasis basis = homology_basis(he, mesh.positions);
  ASSERT_EQ(basis.loops.size(), static_cast<std::size_t>(2 * genus));
  ASSERT_EQ(basis.cocycles.size(), basis.loops.size());
  for (std::size_t k = 0; k < basis.loops.size(); ++k) {
    const auto& loop = basis.loops[k];
    // A closed walk from the base vertex.
    EXPECT_EQ(he.tail(loop.front()), basis.base_vertex);
    EXPECT_EQ(he.head(loop.back()), basis.base_vertex);
    for (std::size_t i = 0; i + 1 < loop.size(); ++i)
      EXPECT_EQ(he.head(loop[i]), he.tail(loop[i + 1]));
    // The cocycles are dual to the loops.
    for (std::size_t j = 0; j < basis.cocycles.size(); ++j) {
      int period = 0;
      for (int h : loop) period += basis.cocycles[j][h];
      EXPECT_EQ(period, j == k ? 1 : 0) << "cocycle " << j << " on loop " << k;
    }
  }
  // Closed and antisymmetric.
  for (const auto& theta : basis.cocycles) {
    for (int h = 0; h < he.halfedge_count(); ++h) ASSERT_EQ(theta[h], -theta[he.twin(h)]);
    for (int f = 0; f < he.face_count(); ++f) {
      int sum = 0, h = he.face_halfedge(f);
      do sum += theta[h], h = he.next(h);
      while (h != he.face_halfedge(f));
      ASSERT_EQ(sum, 0) << "face " << f;
    }
  }
  EXPECT_EQ(basis.total_length > 0, genus > 0);
}

TEST(HomologyBasis, SphereHasNoLoops) { expect_basis(testing::icosphere(2), 0); }
TEST(HomologyBasis, TorusHasTwo) { expect_basis(testing::quad_grid(12, 7, true, true), 1); }
TEST(HomologyBasis, GenusN) {
  for (int n = 2; n <= 5; ++n) expect_basis(testing::holed_slab(n), n);
}

TEST(HomologyBasis, GreedyLoopsOnATorusAreTheInnerEquatorAndAMeridian) {
  // On the torus of radii 3/2 and 1 the base vertex (nearest the centroid) lies on the inner
  // equator, of length 2π·½ = π; the shortest loop through it the other way is a meridian, 2π.
  const PolygonMesh mesh = testing::quad_grid(96, 64, true, true);
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  const HomologyBasis basis = homology_basis(he, mesh.positions);
  std::vector<double> lengths;
  for (const auto& loop : basis.loops) {
    double l = 0;
    for (int h : loop) l += (mesh.positions[he.head(h)] - mesh.positions[he.tail(h)]).norm();
    lengths.push_back(l);
  }
  std::sort(lengths.begin(), lengths.end());
  ASSERT_EQ(lengths.size(), 2u);
  EXPECT_NEAR(lengths[0], M_PI, 0.01);
  EXPECT_NEAR(lengths[1], 2 * M_PI, 0.02);
  EXPECT_NEAR(basis.total_length, lengths[0] + lengths[1], 1e-9);
}

TEST(HomologyBasis, RejectsSurfacesWithBoundary) {
  const PolygonMesh mesh = testing::quad_grid(4, 4, false, false);
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  EXPECT_THROW(homology_basis(he, mesh.positions), InputError);
  EXPECT_THROW(homology_loops(he, mesh.positions), InputError);
}

// homology_loops is homology_basis without the cocycles: the same loops, generators, base and
// length, for every base (canonical_schema's base search relies on that).
TEST(HomologyBasis, LoopsWithoutCocyclesAreTheSameLoops) {
  for (int n = 1; n <= 4; ++n) {
    const PolygonMesh mesh =
        n == 1 ? testing::quad_grid(12, 7, true, true) : testing::holed_slab(n);
    const Topology topo = analyze(mesh);
    const HalfedgeMesh he(mesh, topo.flipped);
    for (int base : {-1, 0, mesh.vertex_count() / 2}) {
      const HomologyBasis full = homology_basis(he, mesh.positions, base);
      const HomologyBasis loops = homology_loops(he, mesh.positions, base);
      EXPECT_EQ(loops.base_vertex, full.base_vertex);
      EXPECT_EQ(loops.loops, full.loops);
      EXPECT_EQ(loops.generators, full.generators);
      EXPECT_EQ(loops.total_length, full.total_length);
      EXPECT_EQ(loops.loops.size(), static_cast<std::size_t>(2 * n));
      EXPECT_TRUE(loops.cocycles.empty());
      EXPECT_EQ(full.cocycles.size(), full.loops.size());
    }
  }
}

}  // namespace
}  // namespace manifold_uv
