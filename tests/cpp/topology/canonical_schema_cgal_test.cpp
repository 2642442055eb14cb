// Canonical loop systems on CGAL's closed orientable meshes of genus 2 to 11 (issue #5, item
// 4): every property of canonical_checks.h, the loops found without a user. The three
// largest (couplingdown, turbine, refined_elephant: 1–23 s of CPU each) run with
// MANIFOLD_UV_SLOW=1. cheese (genus 133) is not here: a run that does not end cannot be a
// test. Its vertex moves are gone (strands: one_vertex_system_test.cpp checks its 266
// disjoint loops), but its word moves grow the cut past bound (320k cut edges, 1.23M
// triangles at the 81st of 266; docs/n_torus_map.md §1, item 7).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "canonical_checks.h"
#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/hole_capping.h"
#include "manifold_uv/topology/topology.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

struct Case {
  const char* file;
  int genus;
  bool slow;
  // Ceiling on the loops' length in bounding diagonals (0: none). couplingdown's loops from
  // its best greedy system were 58.6 (its map folded); from the best of three bases 29.4.
  double max_loops = 0;
};

class CanonicalSchemaCgal : public ::testing::TestWithParam<Case> {};

TEST_P(CanonicalSchemaCgal, LoopsAreACanonicalSystem) {
  const Case c = GetParam();
  if (c.slow && std::getenv("MANIFOLD_UV_SLOW") == nullptr)
    GTEST_SKIP() << "set MANIFOLD_UV_SLOW=1";
  static const std::string dir = testing::cgal_meshes_dir();
  const PolygonMesh mesh = read_mesh(dir + "/" + c.file);
  const Topology topo = analyze(mesh);
  ASSERT_EQ(topo.components.size(), 1u);
  // The surface the map sees: holes capped by a virtual fan (double-torus-3-holes).
  const CappedComponent cap = cap_holes(mesh, topo, 0, triangulate(mesh));
  const std::vector<Eigen::Vector3d> positions = capped_positions(mesh, cap);
  Eigen::Vector3d lo = positions[0], hi = positions[0];
  for (const auto& p : positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const std::clock_t start = std::clock();
  const CanonicalSchema s = canonical_schema(positions, cap.triangles);
  const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  testing::expect_canonical(s, c.genus, static_cast<int>(cap.triangles.size()));
  if (c.max_loops > 0) EXPECT_LT(s.loops_length / (hi - lo).norm(), c.max_loops);
  std::printf("%s: genus %d, %zu -> %zu triangles, %d + %d moves, loops %.2f diagonals, %.2f s\n",
              c.file, s.genus, cap.triangles.size(), s.triangles.size(), s.vertex_moves,
              s.word_moves, s.loops_length / (hi - lo).norm(), cpu);
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, CanonicalSchemaCgal,
    ::testing::Values(Case{"eight.off", 2, false}, Case{"joint.off", 2, false},
                      Case{"double-torus-example.off", 2, false},
                      Case{"double-torus-3-holes.off", 2, false}, Case{"femur.off", 2, false},
                      Case{"3torus.off", 3, false}, Case{"elephant.off", 3, false},
                      Case{"helmet.off", 3, false}, Case{"anchor.off", 4, false},
                      Case{"anchor_dense.off", 4, false}, Case{"couplingdown.off", 9, true, 32},
                      Case{"turbine.off", 11, true}, Case{"refined_elephant.off", 3, true}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string name = info.param.file;
      name = name.substr(0, name.find('.'));
      for (char& ch : name)
        if (ch == '-') ch = '_';
      return name;
    });

}  // namespace
}  // namespace manifold_uv
