#include "manifold_uv/topology/canonical_schema.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "canonical_checks.h"
#include "generated_meshes.h"
#include "manifold_uv/error.h"
#include "manifold_uv/map/shortest_path.h"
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

double path_length(const CanonicalSchema& s, const std::vector<int>& path) {
  double l = 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    l += (s.positions[path[k + 1]] - s.positions[path[k]]).norm();
  return l;
}

// Each loop of `loops` (an earlier state of `surface`: its steps are walked through the
// splits since) against the cocycles of the tree–cotree basis of `surface` through the base:
// the loops' homology classes.
std::vector<std::vector<int>> loop_periods(const CanonicalSchema& surface,
                                           const CanonicalSchema& loops) {
  const HalfedgeMesh m = testing::refined_halfedges(surface);
  const HomologyBasis basis = homology_basis(m, surface.positions, surface.base_vertex);
  std::vector<std::vector<int>> periods;
  for (std::size_t i = 0; i < loops.sides.size(); ++i) {
    if (i % 4 > 1) continue;
    std::vector<int> row(basis.cocycles.size(), 0);
    const auto& side = loops.sides[i];
    for (std::size_t k = 0; k + 1 < side.size(); ++k) {
      const std::vector<int> chain = edge_chain(surface, side[k], side[k + 1]);
      for (std::size_t j = 0; j + 1 < chain.size(); ++j) {
        const int h = m.find_halfedge(chain[j], chain[j + 1]);
        EXPECT_GE(h, 0);
        if (h < 0) return periods;
        for (std::size_t c = 0; c < row.size(); ++c) row[c] += basis.cocycles[c][h];
      }
    }
    periods.push_back(row);
  }
  return periods;
}

// Side i replaced by a deliberately long path through the disk between the same two corners
// (to an interior vertex far from the base and back by another way): a cut-and-paste move
// that keeps the word, so the schema stays canonical with one long loop. No sides where the
// two corners' interior vertices are not connected.
CanonicalSchema detoured(CanonicalSchema s, int i) {
  const HalfedgeMesh m = testing::refined_halfedges(s);
  const int nv = static_cast<int>(s.positions.size()), L = static_cast<int>(s.sides.size());
  std::set<std::pair<int, int>> cut;
  std::vector<char> blocked(nv, 0);
  for (const auto& side : s.sides)
    for (std::size_t k = 0; k + 1 < side.size(); ++k) {
      cut.insert(std::minmax(side[k], side[k + 1]));
      blocked[side[k]] = 1;
    }
  // Interior neighbours of the base in the disk's corner after the walk step a -> base.
  auto corner = [&](int a) {
    std::vector<int> out;
    int g = m.next(m.find_halfedge(a, s.base_vertex));
    for (; !cut.count(std::minmax(m.tail(g), m.head(g))); g = m.rotate(g)) out.push_back(m.head(g));
    return out;
  };
  const auto& before = s.sides[(i + L - 1) % L];
  const std::vector<int> start = corner(before[before.size() - 2]);
  const std::vector<int> end = corner(s.sides[i][s.sides[i].size() - 2]);
  // Shortest paths over unblocked vertices from the unblocked ones of `sources`.
  auto reach = [&](std::vector<int> sources, const std::vector<char>& blocked) {
    sources.erase(std::remove_if(sources.begin(), sources.end(), [&](int v) { return blocked[v]; }),
                  sources.end());
    return vertex_distances(m, s.positions, sources, blocked);
  };
  auto reached = [](const VertexDistances& d, int v) { return std::isfinite(d.distance[v]); };
  auto path_to = [](const VertexDistances& d, int v) {
    std::vector<int> path;
    for (; v >= 0; v = d.previous[v]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    return path;
  };
  // The far end: interior vertices reachable from both corners, farthest from the base first;
  // the first from which a second way back to the end corner avoids the way out.
  const VertexDistances from_start = reach(start, blocked), from_end = reach(end, blocked);
  std::vector<int> candidates;
  for (int v = 0; v < nv; ++v)
    if (reached(from_start, v) && reached(from_end, v)) candidates.push_back(v);
  auto away = [&](int v) { return (s.positions[v] - s.positions[s.base_vertex]).norm(); };
  std::sort(candidates.begin(), candidates.end(), [&](int x, int y) { return away(x) > away(y); });
  std::vector<int> out, back;
  for (std::size_t c = 0; c < candidates.size() && c < 50 && back.empty(); ++c) {
    const int far = candidates[c];
    out = path_to(from_start, far);
    std::vector<char> slit = blocked;
    for (int v : out) slit[v] = 1;
    std::vector<int> first_step;
    const int h0 = m.vertex_halfedge(far);
    int h = h0;
    do first_step.push_back(m.head(h)), h = m.rotate(h);
    while (h != h0);
    const VertexDistances parent = reach(first_step, slit);
    int best = -1;
    for (int v : end)
      if (reached(parent, v) && (best < 0 || away(v) < away(best))) best = v;
    if (best >= 0) back = path_to(parent, best);
  }
  if (back.empty()) {
    s.sides.clear();
    return s;
  }
  std::vector<int> side{s.base_vertex};
  side.insert(side.end(), out.begin(), out.end());
  side.insert(side.end(), back.begin(), back.end());
  side.push_back(s.base_vertex);
  s.sides[i ^ 2].assign(side.rbegin(), side.rend());
  s.sides[i] = side;
  return s;
}

// tighten_loops never lengthens a loop, keeps every loop's homology class, and the result
// passes every check of a canonical system; a deliberately long side gets short again.
TEST(CanonicalSchema, TighteningShortensLoopsAndKeepsTheWord) {
  for (int genus = 2; genus <= 4; ++genus) {
    const auto [p, t] = surface(genus, 1);
    CanonicalSchemaOptions untightened;
    untightened.tighten_passes = untightened.slide_moves = 0;
    const CanonicalSchema moves = canonical_schema(p, t, untightened);
    testing::expect_canonical(moves, genus, static_cast<int>(t.size()));
    EXPECT_EQ(moves.tighten_moves, 0);
    CanonicalSchema tight = moves;
    const int replaced = tighten_loops(tight);
    testing::expect_canonical(tight, genus, static_cast<int>(t.size()));
    EXPECT_EQ(tight.tighten_moves, replaced);
    EXPECT_EQ(loop_periods(tight, tight), loop_periods(tight, moves));
    for (int i = 0; i < 4 * genus; ++i)
      EXPECT_LE(path_length(tight, tight.sides[i]), path_length(moves, moves.sides[i]) + 1e-12)
          << "genus " << genus << ", side " << i;
    EXPECT_LE(tight.loops_length, moves.loops_length);
    // canonical_schema tightens when asked, to the same loops (from the same base).
    CanonicalSchemaOptions no_slides;
    no_slides.slide_moves = 0;
    no_slides.tighten_passes = 16;
    const CanonicalSchema direct = canonical_schema(p, t, no_slides);
    if (direct.base_vertex == tight.base_vertex) EXPECT_EQ(direct.sides, tight.sides);
    // Tight loops stay: a second call replaces nothing.
    CanonicalSchema again = tight;
    EXPECT_EQ(tighten_loops(again), 0);

    int detours = 0;
    for (int i = 0; i < 4 * genus && detours < 2; ++i) {
      const CanonicalSchema long_side = detoured(tight, i);
      const double before = path_length(tight, tight.sides[i]);
      if (long_side.sides.empty() || path_length(long_side, long_side.sides[i]) < 1.5 * before)
        continue;
      ++detours;
      testing::expect_canonical(long_side, genus, static_cast<int>(t.size()));
      const double detour = path_length(long_side, long_side.sides[i]);
      CanonicalSchema pulled = long_side;
      EXPECT_GT(tighten_loops(pulled), 0);
      testing::expect_canonical(pulled, genus, static_cast<int>(t.size()));
      EXPECT_EQ(loop_periods(pulled, pulled), loop_periods(pulled, tight));
      for (int j = 0; j < 4 * genus; ++j)
        EXPECT_LE(path_length(pulled, pulled.sides[j]),
                  path_length(long_side, long_side.sides[j]) + 1e-12);
      // Back to about the tight length (measured: 0.99 to 1.0 of it).
      const double pulled_length = path_length(pulled, pulled.sides[i]);
      EXPECT_LT(pulled_length, 1.1 * before);
      std::printf(
          "genus %d: loops %.3f -> %.3f (%d sides replaced); side %d %.3f, detoured %.3f -> "
          "%.3f\n",
          genus, moves.loops_length, tight.loops_length, replaced, i, before, detour,
          pulled_length);
    }
    EXPECT_GE(detours, 1) << "genus " << genus;
  }
}

// Handle slides keep every check of a canonical system (the word, simple disjoint loops,
// one disk, the intersection form, a unimodular period matrix), and each one shortens the
// loops: the total never grows, and on 3torus and anchor it falls (measured 6.25 -> 5.49 and
// 12.85 -> 10.58 diagonals, 4 slides each).
TEST(CanonicalSchema, HandleSlidesKeepTheSystemCanonical) {
  for (int genus = 2; genus <= 5; ++genus) {
    const auto [p, t] = surface(genus, 1);
    CanonicalSchemaOptions moves_only;
    moves_only.tighten_passes = moves_only.slide_moves = 0;
    const CanonicalSchema moves = canonical_schema(p, t, moves_only);
    CanonicalSchema slid = moves;
    const int made = slide_handles(slid, 8 * genus);
    testing::expect_canonical(slid, genus, static_cast<int>(t.size()));
    EXPECT_EQ(slid.slide_moves, made);
    EXPECT_LE(slid.loops_length, moves.loops_length + 1e-12);
    if (made > 0) EXPECT_LT(slid.loops_length, moves.loops_length);
    // canonical_schema slides when asked, to the same loops before its tightening (where it
    // keeps the same base: which bases it tries depends on the loops it ends with).
    CanonicalSchemaOptions slides_only;
    slides_only.tighten_passes = 0;
    slides_only.slide_moves = 8;
    const CanonicalSchema direct = canonical_schema(p, t, slides_only);
    if (direct.base_vertex == slid.base_vertex) EXPECT_EQ(direct.sides, slid.sides);
    // No slide left that gains: a second call makes none.
    CanonicalSchema again = slid;
    EXPECT_EQ(slide_handles(again, 8 * genus), 0);
    std::printf("genus %d: %d slides, loops %.3f -> %.3f\n", genus, made, moves.loops_length,
                slid.loops_length);
  }
}

TEST(CanonicalSchema, TighteningAndSlidesRejectBadInput) {
  const auto [p, t] = surface(2, 1);
  const CanonicalSchema s = canonical_schema(p, t);
  auto rejects = [](CanonicalSchema x, int passes = 16, double margin = 1e-3) {
    CanonicalSchema y = x;
    EXPECT_THROW(tighten_loops(x, passes, margin), InputError);
    EXPECT_THROW(slide_handles(y, passes, margin), InputError);
  };
  rejects(s, -1);
  rejects(s, 16, 1.0);
  rejects(s, 16, -0.5);
  CanonicalSchemaOptions bad;
  bad.tighten_passes = -2;
  EXPECT_THROW(canonical_schema(p, t, bad), InputError);
  bad = {};
  bad.slide_moves = -1;
  EXPECT_THROW(canonical_schema(p, t, bad), InputError);
  bad = {};
  bad.tighten_margin = 1.5;
  EXPECT_THROW(canonical_schema(p, t, bad), InputError);
  CanonicalSchema x = s;
  x.sides.pop_back();  // 7 sides for genus 2
  rejects(x);
  x = s;
  x.sides[1].front() = x.sides[1][1];  // does not start at the base
  rejects(x);
  x = s;
  {
    // A step from the base to the vertex farthest from it, which is no edge.
    int far = 0;
    for (int v = 0; v < static_cast<int>(x.positions.size()); ++v)
      if ((x.positions[v] - x.positions[x.base_vertex]).norm() >
          (x.positions[far] - x.positions[x.base_vertex]).norm())
        far = v;
    x.sides[0].insert(x.sides[0].begin() + 1, far);
    x.sides[2].assign(x.sides[0].rbegin(), x.sides[0].rend());
  }
  rejects(x);
  x = s;
  x.sides[2] = x.sides[0];  // not side 0 reversed
  rejects(x);
  x = s;
  std::swap(x.sides[0], x.sides[1]);  // out of the boundary's order
  std::swap(x.sides[2], x.sides[3]);
  rejects(x);
  x = s;
  x.base_vertex = -1;
  rejects(x);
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
  const int nv = static_cast<int>(s.positions.size());
  EXPECT_THROW(split_edges(s, {{-1, 0}}), InputError);  // outside the vertices
  EXPECT_THROW(split_edges(s, {{0, nv}}), InputError);
  // A bad pair anywhere in the list leaves the surface as it was.
  const std::size_t unsplit = s.triangles.size();
  EXPECT_THROW(split_edges(s, {{s.triangles[0][0], s.triangles[0][1]}, {0, nv}}), InputError);
  EXPECT_EQ(s.triangles.size(), unsplit);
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
