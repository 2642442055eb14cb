// The strand route to a one-vertex system (one_vertex_system.h), on generated genus 2–8
// surfaces where it is forced (canonical_schema takes it from genus 17 up): the loops straight
// from the strands (simple, disjoint but at the base, one disk, a homology basis; every
// refined triangle inside its input triangle, every input edge's chain along it), and the
// canonical system the word moves make from them.
#include "manifold_uv/topology/one_vertex_system.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numeric>
#include <set>
#include <string>
#include <utility>

#include "canonical_checks.h"
#include "generated_meshes.h"
#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/mesh/halfedge_mesh.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/hole_capping.h"
#include "manifold_uv/topology/homology_basis.h"
#include "manifold_uv/topology/topology.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

CanonicalSchema input_surface(int genus, int levels) {
  const PolygonMesh mesh = testing::subdivided_slab(genus, levels);
  CanonicalSchema s;
  s.genus = genus;
  s.positions = mesh.positions;
  s.triangles = testing::triangle_list(mesh);
  s.triangle_origin.resize(s.triangles.size());
  std::iota(s.triangle_origin.begin(), s.triangle_origin.end(), 0);
  s.base_vertex = homology_loops(testing::refined_halfedges(s), s.positions).base_vertex;
  return s;
}

double area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

// Everything one_vertex_loops promises, read back from the refined surface `s` and the input
// `input` (its state before): 2n simple loops meeting only at the base, along refined edges,
// cutting one disk, a basis of H1; every refined triangle inside its input triangle, the
// pieces adding up to it, every input edge's chain running along it.
void expect_one_vertex_system(const CanonicalSchema& input, const CanonicalSchema& s,
                              const std::vector<std::vector<int>>& loops) {
  const int genus = input.genus;
  ASSERT_EQ(loops.size(), static_cast<std::size_t>(2 * genus));
  const HalfedgeMesh m = testing::refined_halfedges(s);
  for (int h = 0; h < m.halfedge_count(); ++h) ASSERT_FALSE(m.is_boundary(h));
  // Simple, meeting only at the base, along refined edges.
  std::set<int> seen;
  std::vector<char> cut(m.halfedge_count(), 0);
  for (const auto& loop : loops) {
    ASSERT_GE(loop.size(), 3u);
    EXPECT_EQ(loop.front(), s.base_vertex);
    EXPECT_EQ(loop.back(), s.base_vertex);
    for (std::size_t k = 1; k + 1 < loop.size(); ++k)
      ASSERT_TRUE(seen.insert(loop[k]).second) << "vertex " << loop[k] << " twice";
    for (std::size_t k = 0; k + 1 < loop.size(); ++k) {
      const int h = m.find_halfedge(loop[k], loop[k + 1]);
      ASSERT_GE(h, 0) << "a loop step is no edge";
      cut[h] = cut[m.twin(h)] = 1;
    }
  }
  // Cut open: the faces joined across uncut edges are one piece; with a one-vertex graph
  // of 2n loops cut out (Euler characteristic 1 - 2n) it has characteristic 1: a disk.
  std::vector<int> root(m.face_count());
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int f) {
    while (root[f] != f) f = root[f] = root[root[f]];
    return f;
  };
  int pieces = m.face_count();
  for (int h = 0; h < m.halfedge_count(); ++h) {
    if (cut[h]) continue;
    const int a = find(m.face(h)), b = find(m.face(m.twin(h)));
    if (a != b) root[std::max(a, b)] = std::min(a, b), --pieces;
  }
  EXPECT_EQ(pieces, 1) << "genus " << genus;

  // A basis of H1: periods against an independent cohomology basis, unimodular.
  const HomologyBasis basis = homology_basis(m, s.positions, s.base_vertex);
  std::vector<std::vector<long long>> periods(loops.size(),
                                              std::vector<long long>(loops.size(), 0));
  for (std::size_t i = 0; i < loops.size(); ++i)
    for (std::size_t k = 0; k + 1 < loops[i].size(); ++k) {
      const int h = m.find_halfedge(loops[i][k], loops[i][k + 1]);
      for (std::size_t j = 0; j < loops.size(); ++j) periods[i][j] += basis.cocycles[j][h];
    }
  EXPECT_TRUE(testing::unimodular(periods)) << "genus " << genus;

  // Provenance: each refined triangle inside its input triangle, wound like it, of positive
  // area, and the pieces of each input triangle adding up to it.
  std::vector<double> covered(input.triangles.size(), 0);
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& o = input.triangles[s.triangle_origin[t]];
    const Eigen::Vector3d a = input.positions[o[0]], b = input.positions[o[1]],
                          c = input.positions[o[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const auto& r = s.triangles[t];
    const Eigen::Vector3d p = s.positions[r[0]], q = s.positions[r[1]], w = s.positions[r[2]];
    EXPECT_GT((q - p).cross(w - p).dot(n), 0) << "refined triangle " << t;
    for (int v : r) {
      const Eigen::Vector3d x = s.positions[v];
      const double total = n.squaredNorm();
      const double beta = (x - a).cross(c - a).dot(n) / total;
      const double gamma = (b - a).cross(x - a).dot(n) / total;
      EXPECT_GE(beta, -1e-9);
      EXPECT_GE(gamma, -1e-9);
      EXPECT_LE(beta + gamma, 1 + 1e-9);
      EXPECT_LT(std::abs((x - a).dot(n)) / n.norm(), 1e-9);
    }
    covered[s.triangle_origin[t]] += area(p, q, w);
  }
  for (std::size_t t = 0; t < input.triangles.size(); ++t) {
    const auto& o = input.triangles[t];
    const double want = area(input.positions[o[0]], input.positions[o[1]], input.positions[o[2]]);
    EXPECT_NEAR(covered[t], want, 1e-9 * want) << "input triangle " << t;
  }
  // Every input edge's chain runs along it, monotonically, over refined edges.
  std::size_t longest = 0;
  for (const auto& o : input.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = o[k], b = o[(k + 1) % 3];
      const std::vector<int> chain = edge_chain(s, a, b);
      ASSERT_EQ(chain.front(), a);
      ASSERT_EQ(chain.back(), b);
      longest = std::max(longest, chain.size());
      const Eigen::Vector3d d = input.positions[b] - input.positions[a];
      double last = -1;
      for (std::size_t j = 0; j + 1 < chain.size(); ++j) {
        ASSERT_GE(m.find_halfedge(chain[j], chain[j + 1]), 0);
        const Eigen::Vector3d x = s.positions[chain[j + 1]] - input.positions[a];
        const double t = x.dot(d) / d.squaredNorm();
        EXPECT_GT(t, last);
        EXPECT_LT((x - t * d).norm(), 1e-9 * d.norm());
        last = t;
      }
    }
  std::printf("genus %d: %zu -> %zu triangles, %zu loop vertices, longest edge chain %zu\n", genus,
              input.triangles.size(), s.triangles.size(), seen.size(), longest);
}

TEST(OneVertexSystem, StrandsAreSimpleDisjointLoopsCuttingOneDisk) {
  for (int genus = 2; genus <= 8; ++genus) {
    const CanonicalSchema input = input_surface(genus, genus == 8 ? 2 : 1);
    CanonicalSchema s = input;
    const std::vector<std::vector<int>> loops = one_vertex_loops(s);
    expect_one_vertex_system(input, s, loops);
  }
}

CanonicalSchema cgal_surface(const std::string& file, int genus) {
  const PolygonMesh mesh = read_mesh(testing::cgal_meshes_dir() + "/" + file);
  const Topology topo = analyze(mesh);
  const CappedComponent cap = cap_holes(mesh, topo, 0, triangulate(mesh));
  CanonicalSchema s;
  s.genus = genus;
  s.positions = capped_positions(mesh, cap);
  s.triangles = cap.triangles;
  s.triangle_origin.resize(s.triangles.size());
  std::iota(s.triangle_origin.begin(), s.triangle_origin.end(), 0);
  s.base_vertex = homology_loops(testing::refined_halfedges(s), s.positions).base_vertex;
  return s;
}

// The strands on real meshes (coarse 3torus, needles on helmet, a capped hole): the same
// checks, no subdivision first.
TEST(OneVertexSystem, StrandsOnCgalMeshes) {
  const std::pair<const char*, int> meshes[] = {
      {"eight.off", 2},  {"joint.off", 2},  {"double-torus-3-holes.off", 2},
      {"femur.off", 2},  {"3torus.off", 3}, {"elephant.off", 3},
      {"helmet.off", 3}, {"anchor.off", 4}, {"anchor_dense.off", 4}};
  for (const auto& [file, genus] : meshes) {
    const CanonicalSchema input = cgal_surface(file, genus);
    CanonicalSchema s = input;
    const std::vector<std::vector<int>> loops = one_vertex_loops(s);
    std::printf("%s: ", file);
    expect_one_vertex_system(input, s, loops);
  }
}

// cheese (genus 133, 17,786 triangles): 266 loops from the strands, where the vertex moves
// grew the surface quadratically (644k triangles at the 1000th move, no end). Measured: 181k
// refined triangles, 40.6k loop vertices, 0.2 s of CPU. Slow for the checks' 266 cocycles.
TEST(OneVertexSystem, CheeseGetsDisjointLoops) {
  if (std::getenv("MANIFOLD_UV_SLOW") == nullptr) GTEST_SKIP() << "set MANIFOLD_UV_SLOW=1";
  const CanonicalSchema input = cgal_surface("cheese.off", 133);
  CanonicalSchema s = input;
  const std::clock_t start = std::clock();
  const std::vector<std::vector<int>> loops = one_vertex_loops(s);
  const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  EXPECT_LT(s.triangles.size(), 20 * input.triangles.size());
  expect_one_vertex_system(input, s, loops);
  std::printf("cheese: strands in %.2f s of CPU\n", cpu);
}

// The whole loops stage with the strands forced: no vertex moves, only the word's, and every
// canonical check.
TEST(OneVertexSystem, ForcedStrandsGiveACanonicalSystem) {
  CanonicalSchemaOptions strands;
  strands.one_vertex_min_genus = 1;
  for (int genus = 2; genus <= 8; ++genus) {
    const CanonicalSchema input = input_surface(genus, genus == 8 ? 2 : 1);
    const std::clock_t start = std::clock();
    const CanonicalSchema s = canonical_schema(input.positions, input.triangles, strands);
    const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    testing::expect_canonical(s, genus, static_cast<int>(input.triangles.size()));
    EXPECT_EQ(s.vertex_moves, 0);
    EXPECT_LE(s.word_moves, 2 * genus);
    std::printf("genus %d: %zu -> %zu triangles, %d word moves, loops %.3f, %.2f s\n", genus,
                input.triangles.size(), s.triangles.size(), s.word_moves, s.loops_length, cpu);
  }
}

TEST(OneVertexSystem, RejectsBadInput) {
  CanonicalSchema s = input_surface(2, 1);
  s.base_vertex = static_cast<int>(s.positions.size());
  EXPECT_THROW(one_vertex_loops(s), InputError);
  s.base_vertex = -1;
  EXPECT_THROW(one_vertex_loops(s), InputError);
  CanonicalSchema open = input_surface(2, 1);
  open.triangles.pop_back();
  open.triangle_origin.pop_back();
  EXPECT_THROW(one_vertex_loops(open), InputError);  // a boundary
  CanonicalSchemaOptions bad;
  bad.one_vertex_min_genus = 0;
  const CanonicalSchema input = input_surface(2, 1);
  EXPECT_THROW(canonical_schema(input.positions, input.triangles, bad), InputError);
}

}  // namespace
}  // namespace manifold_uv
