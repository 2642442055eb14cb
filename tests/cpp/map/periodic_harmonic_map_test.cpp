#include "manifold_uv/map/periodic_harmonic_map.h"
#include "manifold_uv/map/symmetric_weights.h"

#include <gtest/gtest.h>

#include <random>

#include "generated_meshes.h"
#include "manifold_uv/error.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {
namespace {

double signed_area(const std::array<Eigen::Vector2d, 3>& t) {
  const Eigen::Vector2d a = t[1] - t[0], b = t[2] - t[0];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

using testing::triangulated;

// GGT's theorem: positive weights give a bijection onto the flat torus: every face positive
// in the cover, and the areas add up to the fundamental domain's, 1.
void expect_bijective(const PolygonMesh& mesh, const std::vector<double>& weights) {
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  const HomologyBasis basis = homology_basis(he, mesh.positions);
  const PeriodicMap map = periodic_harmonic_map(he, basis, weights.empty() ? std::vector<double>(he.halfedge_count(), 1.0) : weights);
  double total = 0, smallest = 1;
  for (int f = 0; f < he.face_count(); ++f) {
    const double a = signed_area(cover_triangle(he, map, f));
    smallest = std::min(smallest, a);
    total += a;
  }
  EXPECT_GT(smallest, 0);
  EXPECT_NEAR(total, 1.0, 1e-9);
  for (const auto& p : map.position) {
    EXPECT_GE(p.x(), 0);
    EXPECT_LT(p.x(), 1);
    EXPECT_GE(p.y(), 0);
    EXPECT_LT(p.y(), 1);
  }
}

TEST(PeriodicHarmonicMap, TorusGridWithUniformWeights) {
  expect_bijective(triangulated(testing::quad_grid(20, 11, true, true)), {});
}

TEST(PeriodicHarmonicMap, RandomPositiveSymmetricWeights) {
  const PolygonMesh mesh = triangulated(testing::quad_grid(17, 9, true, true));
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> w(0.05, 5.0);
  std::vector<double> weights(he.halfedge_count());
  for (int h = 0; h < he.halfedge_count(); ++h)
    if (h < he.twin(h)) weights[h] = weights[he.twin(h)] = w(rng);
  expect_bijective(mesh, weights);
}

TEST(PeriodicHarmonicMap, RejectsAsymmetricWeights) {
  const PolygonMesh mesh = triangulated(testing::quad_grid(6, 5, true, true));
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  const HomologyBasis basis = homology_basis(he, mesh.positions);
  std::vector<double> weights(he.halfedge_count(), 1.0);
  weights[0] = 2.0;
  EXPECT_THROW(periodic_harmonic_map(he, basis, weights), std::invalid_argument);
}

TEST(PeriodicHarmonicMap, ReversedWindingStillMapsWithPositiveOrientation) {
  PolygonMesh mesh = triangulated(testing::quad_grid(12, 8, true, true));
  for (int f = 0; f < mesh.face_count(); ++f)
    std::reverse(mesh.corner_vertex.begin() + mesh.face_start[f], mesh.corner_vertex.begin() + mesh.face_start[f + 1]);
  expect_bijective(mesh, {});
}

TEST(PeriodicHarmonicMap, SymmetricMeanValueWeightsOnAnIrregularTorus) {
  // Jitter the grid's vertices along the surface so that triangles are uneven.
  PolygonMesh mesh = triangulated(testing::quad_grid(31, 13, true, true));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> d(-0.02, 0.02);
  for (auto& p : mesh.positions) p += Eigen::Vector3d(d(rng), d(rng), d(rng));
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  const std::vector<double> w = symmetric_mean_value_weights(he, mesh.positions);
  for (int h = 0; h < he.halfedge_count(); ++h) {
    ASSERT_GT(w[h], 0);
    ASSERT_EQ(w[h], w[he.twin(h)]);
  }
  expect_bijective(mesh, w);
}

TEST(PeriodicHarmonicMap, LoopsKeepTheirHomologyClasses) {
  // The image of loop k runs once round the flat torus along axis k (the axes exchanged when
  // the map had to swap them to keep its orientation): the map preserves homology.
  const PolygonMesh mesh = triangulated(testing::quad_grid(26, 11, true, true));
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  const HomologyBasis basis = homology_basis(he, mesh.positions);
  const PeriodicMap map = periodic_harmonic_map(he, basis, symmetric_mean_value_weights(he, mesh.positions));
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector2d period = Eigen::Vector2d::Zero();
    for (int h : basis.loops[k]) period += map.position[he.head(h)] + map.shift[h].cast<double>() - map.position[he.tail(h)];
    const int axis = map.swapped ? 1 - k : k;
    EXPECT_NEAR(period[axis], 1, 1e-12);
    EXPECT_NEAR(period[1 - axis], 0, 1e-12);
  }
}

TEST(PeriodicHarmonicMap, RejectsOtherGenus) {
  const PolygonMesh mesh = triangulated(testing::holed_slab(2));
  const Topology topo = analyze(mesh);
  const HalfedgeMesh he(mesh, topo.flipped);
  const HomologyBasis basis = homology_basis(he, mesh.positions);
  EXPECT_THROW(periodic_harmonic_map(he, basis, std::vector<double>(he.halfedge_count(), 1.0)), InputError);
}

}  // namespace
}  // namespace manifold_uv
