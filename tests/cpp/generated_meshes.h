#pragma once
// Meshes generated for the tests, with known topology.
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "manifold_uv/mesh/polygon_mesh.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv::testing {

/// Grid of nu x nv quads over [0,1]^2 whose sides may be glued: wrap_u glues u = 0 to u = 1,
/// twist reverses v while doing so (a Möbius band), wrap_v glues v = 0 to v = 1.
inline PolygonMesh quad_grid(int nu, int nv, bool wrap_u, bool wrap_v, bool twist = false) {
  PolygonMesh m;
  const int cu = wrap_u ? nu : nu + 1, cv = wrap_v ? nv : nv + 1;
  for (int j = 0; j < cv; ++j)
    for (int i = 0; i < cu; ++i) {
      const double u = double(i) / nu, v = double(j) / nv;
      if (wrap_u && wrap_v) {  // the torus of radii 3/2 and 1
        const double th = 2 * M_PI * v, ph = 2 * M_PI * u;
        m.positions.push_back({(1.5 + std::cos(th)) * std::cos(ph), (1.5 + std::cos(th)) * std::sin(ph), std::sin(th)});
      } else if (wrap_u && twist) {
        const double a = 2 * M_PI * u, w = v - 0.5;
        m.positions.push_back({(1 + w * std::cos(a / 2)) * std::cos(a), (1 + w * std::cos(a / 2)) * std::sin(a), w * std::sin(a / 2)});
      } else if (wrap_u) {
        m.positions.push_back({std::cos(2 * M_PI * u), v - 0.5, std::sin(2 * M_PI * u)});
      } else {
        m.positions.push_back({u, v, 0});
      }
    }
  auto id = [&](int i, int j) {
    if (wrap_v) j %= nv;
    if (wrap_u && i == nu) {
      i = 0;
      if (twist) j = nv - j;
    }
    return j * cu + i;
  };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) m.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return m;
}

/// The cube [-1,1]^3 as six quads, wound outward.
inline PolygonMesh quad_cube() {
  PolygonMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  for (const auto& f : std::vector<std::vector<int>>{
           {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}})
    m.add_face(f);
  return m;
}

/// Subdivided icosahedron on the unit sphere, counter-clockwise seen from outside.
inline PolygonMesh icosphere(int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  PolygonMesh m;
  for (auto p : {Eigen::Vector3d(-1, t, 0), {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}})
    m.positions.push_back(p.normalized());
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.positions.push_back((m.positions[a] + m.positions[b]).normalized());
      return mid[key] = m.vertex_count() - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (auto [a, b, c] : f) {
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      g.insert(g.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    f = g;
  }
  for (auto [a, b, c] : f) m.add_face({a, b, c});
  return m;
}

/// A closed surface of genus n: a (2n+1) x 3 grid of unit cells with the cells (2i+1, 1)
/// removed, doubled into a top and a bottom sheet joined by walls along every boundary loop.
inline PolygonMesh holed_slab(int n) {
  const int W = 2 * n + 1, H = 3;
  auto hole = [&](int i, int j) { return j == 1 && i % 2 == 1; };
  PolygonMesh m;
  const int per = (W + 1) * (H + 1);
  for (int z = 0; z < 2; ++z)
    for (int j = 0; j <= H; ++j)
      for (int i = 0; i <= W; ++i) m.positions.push_back({double(i), double(j), double(z)});
  auto id = [&](int i, int j, int z) { return z * per + j * (W + 1) + i; };
  // Sides of the sheet's boundary: a cell side with a cell on one side and none on the other.
  auto cell = [&](int i, int j) { return i >= 0 && j >= 0 && i < W && j < H && !hole(i, j); };
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      if (!cell(i, j)) continue;
      m.add_face({id(i, j, 1), id(i + 1, j, 1), id(i + 1, j + 1, 1), id(i, j + 1, 1)});
      m.add_face({id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0)});
      // Walls: each side of this cell that faces no cell, wound to agree with the top face.
      const int a[4][4] = {{i, j, i + 1, j}, {i + 1, j, i + 1, j + 1}, {i + 1, j + 1, i, j + 1}, {i, j + 1, i, j}};
      const int nb[4][2] = {{i, j - 1}, {i + 1, j}, {i, j + 1}, {i - 1, j}};
      for (int s = 0; s < 4; ++s)
        if (!cell(nb[s][0], nb[s][1]))
          m.add_face({id(a[s][2], a[s][3], 1), id(a[s][0], a[s][1], 1), id(a[s][0], a[s][1], 0), id(a[s][2], a[s][3], 0)});
    }
  return m;
}

/// The same mesh with every polygon split into triangles.
inline PolygonMesh triangulated(const PolygonMesh& m) {
  const Triangulation t = triangulate(m);
  PolygonMesh out;
  out.positions = m.positions;
  for (const auto& tri : t.triangles) out.add_face({tri[0], tri[1], tri[2]});
  return out;
}

/// The triangles of an all-triangle mesh, as index triples.
inline std::vector<std::array<int, 3>> triangle_list(const PolygonMesh& m) {
  std::vector<std::array<int, 3>> t;
  for (int f = 0; f < m.face_count(); ++f)
    t.push_back({m.corner_vertex[3 * f], m.corner_vertex[3 * f + 1], m.corner_vertex[3 * f + 2]});
  return t;
}

/// holed_slab(genus) as consistently oriented triangles, subdivided `levels` times
/// (midpoints, 1 -> 4).
inline PolygonMesh subdivided_slab(int genus, int levels) {
  const PolygonMesh quads = holed_slab(genus);
  const Topology topo = analyze(quads);
  const Triangulation tri = triangulate(quads);
  PolygonMesh m;
  m.positions = quads.positions;
  std::vector<std::array<int, 3>> t;
  for (std::size_t i = 0; i < tri.triangles.size(); ++i) {
    auto x = tri.triangles[i];
    if (topo.flipped[tri.triangle_face[i]]) std::swap(x[1], x[2]);
    t.push_back(x);
  }
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto k = std::minmax(a, b);
      const auto it = mid.find(k);
      if (it != mid.end()) return it->second;
      m.positions.push_back(0.5 * (m.positions[a] + m.positions[b]));
      return mid[k] = m.vertex_count() - 1;
    };
    std::vector<std::array<int, 3>> u;
    for (const auto& [a, b, c] : t) {
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      u.insert(u.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    t = u;
  }
  for (const auto& x : t) m.add_face({x[0], x[1], x[2]});
  return m;
}

}  // namespace manifold_uv::testing
