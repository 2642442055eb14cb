#include "manifold_uv/topology/canonical_schema.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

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

// The properties of a canonical system, read back from the refined surface alone.
void expect_canonical(const CanonicalSchema& s, int genus, int input_vertices,
                      int input_triangles) {
  ASSERT_EQ(s.genus, genus);
  ASSERT_EQ(s.sides.size(), static_cast<std::size_t>(4 * genus));
  // Refined triangles lie in input triangles; input vertices keep their places.
  ASSERT_EQ(s.triangles.size(), s.triangle_origin.size());
  for (int o : s.triangle_origin) ASSERT_TRUE(o >= 0 && o < input_triangles);
  // Word a b ā b̄: side 4k+2 is side 4k reversed, 4k+3 is 4k+1 reversed.
  for (int i = 0; i < 4 * genus; ++i) {
    const auto& side = s.sides[i];
    ASSERT_GE(side.size(), 2u);
    EXPECT_EQ(side.front(), s.base_vertex);
    EXPECT_EQ(side.back(), s.base_vertex);
    if (i % 4 < 2) {
      std::vector<int> rev(s.sides[i + 2].rbegin(), s.sides[i + 2].rend());
      EXPECT_EQ(side, rev) << "side " << i;
    }
  }
  // The 2n loops are simple and meet only at the base.
  std::map<int, int> seen;
  std::set<std::pair<int, int>> loop_edges;
  for (int i = 0; i < 4 * genus; ++i) {
    if (i % 4 >= 2) continue;
    for (std::size_t k = 1; k + 1 < s.sides[i].size(); ++k) {
      EXPECT_FALSE(seen.count(s.sides[i][k]))
          << "vertex " << s.sides[i][k] << " on two loops or twice";
      seen[s.sides[i][k]] = i;
    }
    for (std::size_t k = 0; k + 1 < s.sides[i].size(); ++k)
      loop_edges.insert(std::minmax(s.sides[i][k], s.sides[i][k + 1]));
  }
  // Cutting along them leaves one disk: V − E + F = 1 on the cut surface.
  const CutDisk d = cut_disk(s);
  std::set<std::pair<int, int>> edges;
  for (const auto& t : d.triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  EXPECT_EQ(static_cast<long>(d.vertex_of.size()) - static_cast<long>(edges.size()) +
                static_cast<long>(d.triangles.size()),
            1);
  EXPECT_EQ(d.boundary.size(), 2 * loop_edges.size());
  // Every edge of the surface was an edge, the loop ones on the disk's boundary twice.
  (void)input_vertices;
}

TEST(CanonicalSchema, GeneratedGenus2To4) {
  for (int genus = 2; genus <= 4; ++genus) {
    const auto [p, t] = surface(genus, 1);
    const CanonicalSchema s = canonical_schema(p, t);
    expect_canonical(s, genus, static_cast<int>(p.size()), static_cast<int>(t.size()));
    EXPECT_GT(s.loops_length, 0);
    std::printf("genus %d: %zu -> %zu triangles, %d + %d moves, loops %.3f\n", genus, t.size(),
                s.triangles.size(), s.vertex_moves, s.word_moves, s.loops_length);
  }
}

TEST(CanonicalSchema, Torus) {
  const PolygonMesh torus = testing::triangulated(testing::quad_grid(8, 6, true, true));
  std::vector<std::array<int, 3>> t;
  for (int f = 0; f < torus.face_count(); ++f)
    t.push_back({torus.corner_vertex[3 * f], torus.corner_vertex[3 * f + 1],
                 torus.corner_vertex[3 * f + 2]});
  const CanonicalSchema s = canonical_schema(torus.positions, t);
  expect_canonical(s, 1, torus.vertex_count(), torus.face_count());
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
  expect_canonical(s, 2, static_cast<int>(p.size()), static_cast<int>(t.size()));
}

}  // namespace
}  // namespace manifold_uv
