#include "manifold_uv/topology/canonical_schema.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "canonical_checks.h"
#include "generated_meshes.h"
#include "manifold_uv/error.h"
#include "manifold_uv/mesh/halfedge_mesh.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {
namespace {

// A closed genus-n triangle surface, subdivided `levels` times (midpoints, 1 -> 4).
std::pair<std::vector<Eigen::Vector3d>, std::vector<std::array<int, 3>>> surface(int genus,
                                                                                 int levels) {
  const PolygonMesh m = testing::subdivided_slab(genus, levels);
  return {m.positions, testing::triangle_list(m)};
}

TEST(CanonicalSchema, GeneratedGenus2To6) {
  for (int genus = 2; genus <= 6; ++genus) {
    const auto [p, t] = surface(genus, 1);
    const CanonicalSchema s = canonical_schema(p, t);
    testing::expect_canonical(s, genus, static_cast<int>(t.size()));
    EXPECT_GT(s.loops_length, 0);
    std::printf("genus %d: %zu -> %zu triangles, %d + %d moves, loops %.3f\n", genus, t.size(),
                s.triangles.size(), s.vertex_moves, s.word_moves, s.loops_length);
  }
}

// Genus 8 (the slab subdivided twice): the vertex moves, each taking the shortest side into a
// corner vertex afresh, handed corners back and forth between two vertices (five corner
// vertices left for 50+ moves while the refined surface grew past 200k triangles, no end);
// stalled moves now keep to one vertex until it is gone (measured: 64 + 9 moves, 121,148
// triangles, 4 s CPU).
TEST(CanonicalSchema, GeneratedGenus8MovesTerminate) {
  const auto [p, t] = surface(8, 2);
  const CanonicalSchema s = canonical_schema(p, t);
  testing::expect_canonical(s, 8, static_cast<int>(t.size()));
  EXPECT_LT(s.triangles.size(), 200000u);
  std::printf("genus 8: %zu -> %zu triangles, %d + %d moves, loops %.3f\n", t.size(),
              s.triangles.size(), s.vertex_moves, s.word_moves, s.loops_length);
}

TEST(CanonicalSchema, Torus) {
  const PolygonMesh torus = testing::triangulated(testing::quad_grid(8, 6, true, true));
  std::vector<std::array<int, 3>> t;
  for (int f = 0; f < torus.face_count(); ++f)
    t.push_back({torus.corner_vertex[3 * f], torus.corner_vertex[3 * f + 1],
                 torus.corner_vertex[3 * f + 2]});
  const CanonicalSchema s = canonical_schema(torus.positions, t);
  testing::expect_canonical(s, 1, torus.face_count());
}

TEST(CanonicalSchema, RejectsBadInput) {
  const PolygonMesh sphere = testing::icosphere(1);
  std::vector<std::array<int, 3>> t;
  for (int f = 0; f < sphere.face_count(); ++f)
    t.push_back({sphere.corner_vertex[3 * f], sphere.corner_vertex[3 * f + 1],
                 sphere.corner_vertex[3 * f + 2]});
  EXPECT_THROW(canonical_schema(sphere.positions, t), InputError);  // genus 0
  auto open = t;
  open.pop_back();
  EXPECT_THROW(canonical_schema(sphere.positions, open), InputError);  // a boundary
  auto bad = t;
  bad[0][0] = 1000;
  EXPECT_THROW(canonical_schema(sphere.positions, bad), InputError);  // index out of range
  EXPECT_THROW(canonical_schema(sphere.positions, {}), InputError);
}

TEST(CanonicalSchema, SplitEdgesKeepsLoops) {
  const auto [p, t] = surface(2, 1);
  CanonicalSchema s = canonical_schema(p, t);
  EXPECT_THROW(split_edges(s, {{s.sides[0][0], s.sides[0][1]}}), InputError);  // on a loop
  EXPECT_THROW(split_edges(s, {{0, 0}}), InputError);                          // not an edge
  // Split an edge off the loops: the chain of that edge runs through the midpoint.
  std::set<std::pair<int, int>> loop;
  for (const auto& side : s.sides)
    for (std::size_t k = 0; k + 1 < side.size(); ++k)
      loop.insert(std::minmax(side[k], side[k + 1]));
  std::array<int, 2> e{-1, -1};
  for (const auto& tri : s.triangles)
    if (!loop.count(std::minmax(tri[0], tri[1]))) {
      e = {tri[0], tri[1]};
      break;
    }
  const std::size_t before = s.triangles.size();
  split_edges(s, {e});
  EXPECT_EQ(s.triangles.size(), before + 2);
  const auto chain = edge_chain(s, e[0], e[1]);
  ASSERT_EQ(chain.size(), 3u);
  EXPECT_EQ(chain.front(), e[0]);
  EXPECT_EQ(chain.back(), e[1]);
  EXPECT_NEAR((s.positions[chain[1]] - 0.5 * (s.positions[e[0]] + s.positions[e[1]])).norm(), 0,
              1e-15);
  testing::expect_canonical(s, 2, static_cast<int>(t.size()));
}

}  // namespace
}  // namespace manifold_uv
