#pragma once
// The properties of a canonical system of loops, read back from the refined surface alone
// (not from the moves that made it): the word, the cut disk, the loops' intersection form at
// the base and their homology classes through an independent tree–cotree cohomology basis.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include "manifold_uv/mesh/halfedge_mesh.h"
#include "manifold_uv/topology/canonical_schema.h"
#include "manifold_uv/topology/homology_basis.h"

namespace manifold_uv::testing {

/// Determinant of a small integer matrix (Bareiss, exact).
inline long long integer_determinant(std::vector<std::vector<long long>> a) {
  const int n = static_cast<int>(a.size());
  long long sign = 1, prev = 1;
  for (int k = 0; k + 1 < n; ++k) {
    if (a[k][k] == 0) {
      int r = k + 1;
      while (r < n && a[r][k] == 0) ++r;
      if (r == n) return 0;
      std::swap(a[k], a[r]);
      sign = -sign;
    }
    for (int i = k + 1; i < n; ++i)
      for (int j = k + 1; j < n; ++j) a[i][j] = (a[i][j] * a[k][k] - a[i][k] * a[k][j]) / prev;
    prev = a[k][k];
  }
  return n == 0 ? 1 : sign * a[n - 1][n - 1];
}

/// Determinant of a square integer matrix modulo the prime p (< 2^31), in [0, p).
inline long long determinant_modulo(std::vector<std::vector<long long>> a, long long p) {
  const int n = static_cast<int>(a.size());
  auto power = [p](long long b, long long e) {
    long long r = 1;
    for (b %= p; e > 0; e >>= 1, b = b * b % p)
      if (e & 1) r = r * b % p;
    return r;
  };
  for (auto& row : a)
    for (auto& x : row) x = ((x % p) + p) % p;
  long long det = 1;
  for (int k = 0; k < n; ++k) {
    int r = k;
    while (r < n && a[r][k] == 0) ++r;
    if (r == n) return 0;
    if (r != k) std::swap(a[k], a[r]), det = (p - det) % p;
    det = det * a[k][k] % p;
    const long long inverse = power(a[k][k], p - 2);
    for (int i = k + 1; i < n; ++i) {
      const long long f = a[i][k] * inverse % p;
      if (f == 0) continue;
      for (int j = k; j < n; ++j) a[i][j] = ((a[i][j] - f * a[k][j]) % p + p) % p;
    }
  }
  return det;
}

/// Whether an integer matrix has determinant ±1: exactly (Bareiss) while its minors fit in 64
/// bits (up to 24 rows here), beyond that modulo two primes (a 266-row period matrix,
/// cheese's, overflows Bareiss' minors).
inline bool unimodular(const std::vector<std::vector<long long>>& a) {
  if (a.size() <= 24) {
    const long long det = integer_determinant(a);
    return det == 1 || det == -1;
  }
  for (long long p : {2147483647LL, 998244353LL}) {
    const long long det = determinant_modulo(a, p);
    if (det != 1 && det != p - 1) return false;
  }
  return true;
}

inline HalfedgeMesh refined_halfedges(const CanonicalSchema& s) {
  PolygonMesh pm;
  pm.positions = s.positions;
  for (const auto& t : s.triangles) pm.add_face({t[0], t[1], t[2]});
  return HalfedgeMesh(pm, std::vector<char>(pm.face_count(), 0));
}

/// Checks everything the n-torus map relies on; `input_triangles` bounds triangle_origin.
inline void expect_canonical(const CanonicalSchema& s, int genus, int input_triangles) {
  ASSERT_EQ(s.genus, genus);
  const int n = 2 * genus;
  ASSERT_EQ(s.sides.size(), static_cast<std::size_t>(4 * genus));
  ASSERT_EQ(s.triangles.size(), s.triangle_origin.size());
  for (int o : s.triangle_origin) ASSERT_TRUE(o >= 0 && o < input_triangles);
  // Word a b ā b̄ per handle: side 4k+2 is side 4k reversed, 4k+3 is 4k+1 reversed.
  for (int i = 0; i < 4 * genus; ++i) {
    const auto& side = s.sides[i];
    ASSERT_GE(side.size(), 2u);
    EXPECT_EQ(side.front(), s.base_vertex);
    EXPECT_EQ(side.back(), s.base_vertex);
    if (i % 4 < 2) {
      std::vector<int> rev(s.sides[i + 2].rbegin(), s.sides[i + 2].rend());
      ASSERT_EQ(side, rev) << "side " << i;
    }
  }
  // The 2n loops (sides 4k, 4k+1) are simple and meet only at the base.
  std::vector<const std::vector<int>*> loops;
  for (int i = 0; i < 4 * genus; ++i)
    if (i % 4 < 2) loops.push_back(&s.sides[i]);
  std::set<int> seen;
  std::set<std::pair<int, int>> loop_edges;
  for (const auto* loop : loops) {
    for (std::size_t k = 1; k + 1 < loop->size(); ++k)
      ASSERT_TRUE(seen.insert((*loop)[k]).second)
          << "vertex " << (*loop)[k] << " on two loops or twice";
    for (std::size_t k = 0; k + 1 < loop->size(); ++k)
      loop_edges.insert(std::minmax((*loop)[k], (*loop)[k + 1]));
  }
  const HalfedgeMesh m = refined_halfedges(s);
  for (const auto* loop : loops)
    for (std::size_t k = 0; k + 1 < loop->size(); ++k)
      ASSERT_GE(m.find_halfedge((*loop)[k], (*loop)[k + 1]), 0) << "a loop step is no edge";

  // Cut open along them: one disk, V − E + F = 1, and its boundary edges (those of one
  // triangle) close into one loop through every boundary copy.
  const CutDisk d = cut_disk(s);
  std::map<std::pair<int, int>, int> edge_use;
  for (const auto& t : d.triangles)
    for (int k = 0; k < 3; ++k) ++edge_use[std::minmax(t[k], t[(k + 1) % 3])];
  EXPECT_EQ(static_cast<long>(d.vertex_of.size()) - static_cast<long>(edge_use.size()) +
                static_cast<long>(d.triangles.size()),
            1);
  std::map<int, std::vector<int>> boundary_next;
  std::size_t boundary_edges = 0;
  for (const auto& [e, uses] : edge_use) {
    ASSERT_LE(uses, 2);
    if (uses == 1) {
      ++boundary_edges;
      boundary_next[e.first].push_back(e.second);
      boundary_next[e.second].push_back(e.first);
    }
  }
  EXPECT_EQ(boundary_edges, 2 * loop_edges.size());
  EXPECT_EQ(d.boundary.size(), boundary_edges);
  {
    std::size_t steps = 0;
    int prev = -1, at = d.boundary[0];
    do {
      const auto& nb = boundary_next.at(at);
      ASSERT_EQ(nb.size(), 2u) << "boundary copy " << at << " is not on a simple loop";
      const int next = nb[0] != prev ? nb[0] : nb[1];
      prev = at, at = next, ++steps;
    } while (at != d.boundary[0] && steps <= boundary_edges);
    EXPECT_EQ(steps, boundary_edges) << "the disk's boundary is more than one loop";
  }

  // Intersection form at the base, where the loops meet: loop y crosses loop x there when its
  // two ends lie on the two sides of x in the rotation; crossing from x's right to its left
  // counts +1. Symplectic: a_k · b_k = ±1 (one sign for all k), every other pair 0.
  std::vector<int> order;  // neighbours of the base in rotation order
  {
    const int h0 = m.vertex_halfedge(s.base_vertex);
    int h = h0;
    do order.push_back(m.head(h)), h = m.rotate(h);
    while (h != h0);
  }
  auto slot = [&](int v) {
    return static_cast<int>(std::find(order.begin(), order.end(), v) - order.begin());
  };
  const int R = static_cast<int>(order.size());
  std::vector<std::array<int, 2>> ends(n);  // (out, in) slots
  for (int i = 0; i < n; ++i)
    ends[i] = {slot((*loops[i])[1]), slot((*loops[i])[loops[i]->size() - 2])};
  auto left_of = [&](int x, int t) {  // slot t strictly after out, before in, in rotation
    const int a = ends[x][0], b = ends[x][1];
    return (t - a + R) % R < (b - a + R) % R && t != a;
  };
  std::vector<std::vector<int>> form(n, std::vector<int>(n, 0));
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y) {
      if (x == y) continue;
      const bool out_left = left_of(x, ends[y][0]), in_left = left_of(x, ends[y][1]);
      form[x][y] = out_left == in_left ? 0 : out_left ? 1 : -1;
    }
  const int sign = form[0][1];
  EXPECT_NE(sign, 0);
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y) {
      EXPECT_EQ(form[x][y], -form[y][x]) << "loops " << x << ", " << y;
      const int want = x / 2 != y / 2 || x == y ? 0 : x % 2 == 0 ? sign : -sign;
      EXPECT_EQ(form[x][y], want) << "loops " << x << ", " << y;
    }

  // Homology: the loops' periods against the cocycles of an independent tree–cotree basis
  // (through the same base) form a unimodular matrix, so the 2n loops generate H1 and none
  // is contractible.
  const HomologyBasis basis = homology_basis(m, s.positions, s.base_vertex);
  ASSERT_EQ(basis.cocycles.size(), static_cast<std::size_t>(n));
  std::vector<std::vector<long long>> periods(n, std::vector<long long>(n, 0));
  for (int i = 0; i < n; ++i)
    for (std::size_t k = 0; k + 1 < loops[i]->size(); ++k) {
      const int h = m.find_halfedge((*loops[i])[k], (*loops[i])[k + 1]);
      for (int j = 0; j < n; ++j) periods[i][j] += basis.cocycles[j][h];
    }
  for (int i = 0; i < n; ++i)
    EXPECT_TRUE(std::any_of(periods[i].begin(), periods[i].end(), [](long long p) { return p; }))
        << "loop " << i << " is null-homologous";
  EXPECT_TRUE(unimodular(periods)) << "the period matrix's determinant is not ±1";
}

}  // namespace manifold_uv::testing
