#include "manifold_uv/topology/one_vertex_system.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "manifold_uv/error.h"
#include "manifold_uv/mesh/halfedge_mesh.h"
#include "manifold_uv/topology/homology_basis.h"

namespace manifold_uv {
namespace {

// The step of rotate the other way round tail(h).
int rotate_back(const HalfedgeMesh& m, int h) { return m.twin(m.next(m.next(h))); }

// One end of a generator edge: where its loop leaves the tree's neighbourhood.
struct Exit {
  int slot = -1;             // halfedge along the generator, leaving the tree vertex at this end
  int loop = -1;             // generator index
  int pos = -1;              // position in the depth-first tour of the tree
  int subtree = -1;          // the base's child whose subtree holds tail(slot); -1 at the base
  bool right = true;         // sweeps round its path's vertices in rotate order
  std::vector<int> path;     // tree vertices from the base's child to tail(slot)
  std::vector<int> crossed;  // halfedges crossed, each near its tail, in order
  std::vector<std::pair<int, int>> points;  // (phantom, loop) vertex per crossing, then the exit
};

// Splits the convex polygon `poly` (vertices in boundary order) into triangles, never one of
// zero area (its points lie in runs along the input triangle's edges).
void ear_clip(std::vector<int> poly, const std::vector<Eigen::Vector3d>& x,
              std::vector<std::array<int, 3>>& out) {
  auto flat = [&](int a, int b, int c) {
    const Eigen::Vector3d u = x[b] - x[a], v = x[c] - x[a];
    return u.cross(v).norm() <= 1e-10 * u.norm() * v.norm();
  };
  auto proper = [&](const std::vector<int>& p) {
    const std::size_t k = p.size();
    for (std::size_t i = 0; i < k; ++i)
      if (!flat(p[(i + k - 1) % k], p[i], p[(i + 1) % k])) return true;
    return false;
  };
  while (poly.size() > 3) {
    const std::size_t k = poly.size();
    std::size_t best = k;
    double best_length = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < k; ++i) {
      const int a = poly[(i + k - 1) % k], b = poly[i], c = poly[(i + 1) % k];
      if (flat(a, b, c)) continue;
      const double l = (x[c] - x[a]).norm();
      if (l >= best_length) continue;
      std::vector<int> rest = poly;
      rest.erase(rest.begin() + static_cast<long>(i));
      if (!proper(rest)) continue;
      best = i, best_length = l;
    }
    if (best == k) throw std::logic_error("one_vertex_loops: a strand piece has no proper ear");
    out.push_back({poly[(best + k - 1) % k], poly[best], poly[(best + 1) % k]});
    poly.erase(poly.begin() + static_cast<long>(best));
  }
  if (poly.size() == 3) {
    if (flat(poly[0], poly[1], poly[2]))
      throw std::logic_error("one_vertex_loops: a strand piece of zero area");
    out.push_back({poly[0], poly[1], poly[2]});
  }
}

}  // namespace

std::vector<std::vector<int>> one_vertex_loops(CanonicalSchema& s) {
  const int nv0 = static_cast<int>(s.positions.size());
  if (s.base_vertex < 0 || s.base_vertex >= nv0)
    throw InputError("one_vertex_loops: the base vertex " + std::to_string(s.base_vertex) +
                     " is outside 0.." + std::to_string(nv0 - 1));
  const int base = s.base_vertex;
  // The greedy system: its tree (parent of each vertex on a loop) and generator edges.
  std::vector<int> parent(nv0, -1);
  std::vector<std::pair<int, int>> generators;
  {
    const HalfedgeMesh m = surface_halfedges(s);
    const HomologyBasis basis = homology_loops(m, s.positions, base);
    for (std::size_t k = 0; k < basis.loops.size(); ++k) {
      const std::vector<int>& loop = basis.loops[k];
      const int g = basis.generators[k];
      const auto at = std::find(loop.begin(), loop.end(), g);
      for (auto it = loop.begin(); it != at; ++it) parent[m.head(*it)] = m.tail(*it);
      for (auto it = at + 1; it != loop.end(); ++it) parent[m.tail(*it)] = m.head(*it);
      generators.push_back({m.tail(g), m.head(g)});
    }
  }
  auto tree_edge = [&](int a, int b) { return parent[a] == b || parent[b] == a; };
  // A triangle with two tree edges would make the strands round their common vertex enter
  // and leave it through its third edge: split that edge (never a generator: its loop would
  // bound the triangle).
  for (;;) {
    std::vector<std::array<int, 2>> third;
    for (const auto& t : s.triangles) {
      int trees = 0, other = -1;
      for (int k = 0; k < 3; ++k)
        if (tree_edge(t[k], t[(k + 1) % 3]))
          ++trees;
        else
          other = k;
      if (trees == 2) third.push_back({t[other], t[(other + 1) % 3]});
    }
    if (third.empty()) break;
    std::sort(third.begin(), third.end(), [](const auto& a, const auto& b) {
      return std::minmax(a[0], a[1]) < std::minmax(b[0], b[1]);
    });
    third.erase(std::unique(third.begin(), third.end(),
                            [](const auto& a, const auto& b) {
                              return std::minmax(a[0], a[1]) == std::minmax(b[0], b[1]);
                            }),
                third.end());
    split_edges(s, third);
    parent.resize(s.positions.size(), -1);
  }

  const HalfedgeMesh m = surface_halfedges(s);
  const int nv = m.vertex_count(), nh = m.halfedge_count(), nf = m.face_count();
  std::vector<int> up(nv, -1);  // halfedge from a tree vertex to its parent
  for (int v = 0; v < nv; ++v)
    if (parent[v] >= 0) up[v] = m.find_halfedge(v, parent[v]);
  std::vector<int> rot_index(nh, 0), degree(nv, 0);
  for (int v = 0; v < nv; ++v) {
    const int h0 = m.vertex_halfedge(v);
    if (h0 < 0) continue;
    int h = h0;
    do rot_index[h] = degree[v]++, h = m.rotate(h);
    while (h != h0);
  }
  auto child = [&](int h) { return up[m.head(h)] == m.twin(h); };

  std::vector<Exit> exits;
  std::vector<int> exit_of(nh, -1);
  for (std::size_t k = 0; k < generators.size(); ++k) {
    const int g = m.find_halfedge(generators[k].first, generators[k].second);
    if (g < 0) throw std::logic_error("one_vertex_loops: a generator edge was split");
    for (int slot : {g, m.twin(g)}) {
      Exit e;
      e.slot = slot, e.loop = static_cast<int>(k);
      exit_of[slot] = static_cast<int>(exits.size());
      exits.push_back(std::move(e));
    }
  }
  // The depth-first tour of the tree in rotate order, each vertex's rotation from just after
  // its parent: the order the strands keep.
  {
    struct Frame {
      int h, stop;
      bool started;
    };
    std::vector<Frame> stack{{m.vertex_halfedge(base), m.vertex_halfedge(base), false}};
    std::vector<int> at{base};
    int counter = 0;
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.started && f.h == f.stop) {
        stack.pop_back(), at.pop_back();
        continue;
      }
      f.started = true;
      const int h = f.h;
      f.h = m.rotate(h);
      if (exit_of[h] >= 0) {
        Exit& e = exits[exit_of[h]];
        e.pos = counter++;
        e.subtree = at.size() > 1 ? at[1] : -1;
      }
      if (child(h)) {
        const int c = m.head(h);
        stack.push_back({m.rotate(up[c]), up[c], false});
        at.push_back(c);
      }
    }
    for (const Exit& e : exits)
      if (e.pos < 0) throw std::logic_error("one_vertex_loops: a generator off the tree");
  }
  // Each strand sweeps round the vertices of its path, on the right (rotate order) or on the
  // left; per subtree of the base the first exits in tour order go right, the rest left, at
  // the split with the fewest crossings.
  auto sweep = [&](const Exit& e, bool right, std::vector<int>* crossed) {
    int count = 0;
    for (std::size_t i = 0; i < e.path.size(); ++i) {
      const int v = e.path[i];
      const int in = up[v];
      const int out = i + 1 < e.path.size() ? m.twin(up[e.path[i + 1]]) : e.slot;
      const int r = (rot_index[out] - rot_index[in] + degree[v]) % degree[v];
      count += right ? r - 1 : degree[v] - r - 1;
      if (crossed)
        for (int h = right ? m.rotate(in) : rotate_back(m, in); h != out;
             h = right ? m.rotate(h) : rotate_back(m, h))
          crossed->push_back(h);
    }
    return count;
  };
  std::vector<std::vector<int>> by_subtree(nv);
  for (int i = 0; i < static_cast<int>(exits.size()); ++i) {
    Exit& e = exits[i];
    if (m.tail(e.slot) == base) continue;
    for (int v = m.tail(e.slot); v != base; v = parent[v]) e.path.push_back(v);
    std::reverse(e.path.begin(), e.path.end());
    by_subtree[e.subtree].push_back(i);
  }
  for (std::vector<int>& group : by_subtree) {
    if (group.empty()) continue;
    std::sort(group.begin(), group.end(),
              [&](int a, int b) { return exits[a].pos < exits[b].pos; });
    const std::size_t n = group.size();
    std::vector<long long> right_cost(n + 1, 0), left_cost(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      right_cost[i + 1] = right_cost[i] + sweep(exits[group[i]], true, nullptr);
    for (std::size_t i = n; i-- > 0;)
      left_cost[i] = left_cost[i + 1] + sweep(exits[group[i]], false, nullptr);
    std::size_t split = 0;
    for (std::size_t k = 1; k <= n; ++k)
      if (right_cost[k] + left_cost[k] < right_cost[split] + left_cost[split]) split = k;
    for (std::size_t i = 0; i < n; ++i) {
      Exit& e = exits[group[i]];
      e.right = i < split;
      sweep(e, e.right, &e.crossed);
    }
  }

  // Crossings near each halfedge's tail, innermost (nearest the tail) first: the strand
  // going farthest round is innermost, so right strands by decreasing tour position, left
  // ones by increasing; the exit of a generator edge outermost. Each strand puts its phantom
  // just inside itself.
  std::vector<std::vector<std::pair<int, int>>> near(nh);  // (exit, crossing index)
  for (int i = 0; i < static_cast<int>(exits.size()); ++i)
    for (std::size_t k = 0; k < exits[i].crossed.size(); ++k)
      near[exits[i].crossed[k]].push_back({i, static_cast<int>(k)});
  for (int h = 0; h < nh; ++h) {
    auto& list = near[h];
    std::sort(list.begin(), list.end(), [&](const auto& a, const auto& b) {
      const Exit &x = exits[a.first], &y = exits[b.first];
      if (x.right != y.right)
        throw std::logic_error("one_vertex_loops: strands from both sides cross one edge");
      return x.right ? x.pos > y.pos : x.pos < y.pos;
    });
    if (exit_of[h] >= 0 && m.tail(h) != base) list.push_back({exit_of[h], -1});
  }
  for (Exit& e : exits) e.points.assign(e.crossed.size() + (e.path.empty() ? 0 : 1), {-1, -1});
  // Points spaced evenly along each edge, tail's crossings then head's; the split record is
  // a chain from the lower vertex, so edge_chain walks it.
  std::vector<std::vector<int>> edge_points(nh);  // from tail(h) to head(h)
  for (int h = 0; h < nh; ++h) {
    const int t = m.twin(h);
    if (h > t || (near[h].empty() && near[t].empty())) continue;
    std::vector<std::pair<int, int>*> slots;  // (exit, index) of each point pair in order
    for (auto& p : near[h]) slots.push_back(&p);
    for (auto it = near[t].rbegin(); it != near[t].rend(); ++it) slots.push_back(&*it);
    const int n = 2 * static_cast<int>(slots.size());
    const Eigen::Vector3d a = s.positions[m.tail(h)], b = s.positions[m.head(h)];
    std::vector<int> ids;
    for (int i = 0; i < n; ++i) {
      ids.push_back(static_cast<int>(s.positions.size()));
      s.positions.push_back(a + (b - a) * (static_cast<double>(i + 1) / (n + 1)));
    }
    const std::size_t from_tail = near[h].size();
    for (std::size_t j = 0; j < slots.size(); ++j) {
      // Phantom inside: nearer the tail on the tail's side, nearer the head on the head's.
      const int inner = j < from_tail ? ids[2 * j] : ids[2 * j + 1];
      const int outer = j < from_tail ? ids[2 * j + 1] : ids[2 * j];
      Exit& e = exits[slots[j]->first];
      const int k = slots[j]->second;
      e.points[k < 0 ? e.crossed.size() : static_cast<std::size_t>(k)] = {inner, outer};
    }
    edge_points[h] = ids;
    edge_points[t].assign(ids.rbegin(), ids.rend());
    int lo = m.tail(h), hi = m.head(h);
    std::vector<int> chain = ids;
    if (lo > hi) std::swap(lo, hi), std::reverse(chain.begin(), chain.end());
    int x = lo;
    for (int p : chain) {
      s.midpoints[std::minmax(x, hi)] = p;
      x = p;
    }
  }

  // Segments per face: consecutive points of a strand (and of its phantom) share a face.
  std::vector<std::vector<std::pair<int, int>>> chords(nf);
  auto face_with = [&](int ha, int hb) {  // ha < 0: the base vertex
    for (int g : {hb, m.twin(hb)}) {
      const int f = m.face(g);
      if (ha < 0) {
        for (int x = 0; x < 3; ++x)
          if (s.triangles[f][x] == base) return f;
      } else if (m.face(ha) == f || m.face(m.twin(ha)) == f) {
        return f;
      }
    }
    throw std::logic_error("one_vertex_loops: two strand points share no triangle");
  };
  for (const Exit& e : exits) {
    if (e.path.empty()) continue;
    int prev_h = -1;
    std::pair<int, int> prev{base, base};
    for (std::size_t k = 0; k <= e.crossed.size(); ++k) {
      const int h = k < e.crossed.size() ? e.crossed[k] : e.slot;
      const int f = face_with(prev_h, h);
      chords[f].push_back({prev.first, e.points[k].first});
      chords[f].push_back({prev.second, e.points[k].second});
      prev_h = h, prev = e.points[k];
    }
  }

  // Each touched triangle: its boundary with the points, cut along its chords (straight,
  // between points of a convex polygon, so every piece is convex), each piece ear-clipped.
  std::vector<std::array<int, 3>> tris;
  std::vector<int> origin;
  for (int f = 0; f < nf; ++f) {
    const auto& t = s.triangles[f];
    std::vector<int> ring;
    bool touched = !chords[f].empty();
    for (int k = 0; k < 3; ++k) {
      ring.push_back(t[k]);
      const int h = m.find_halfedge(t[k], t[(k + 1) % 3]);
      touched = touched || !edge_points[h].empty();
      ring.insert(ring.end(), edge_points[h].begin(), edge_points[h].end());
    }
    if (!touched) {
      tris.push_back(t);
      origin.push_back(s.triangle_origin[f]);
      continue;
    }
    const int n = static_cast<int>(ring.size());
    int start = 0;
    for (int k = 0; k < n; ++k)
      if (ring[k] == base) start = k;
    std::vector<std::pair<int, int>> order;  // (vertex, place in the walk from start)
    for (int k = 0; k < n; ++k) order.push_back({ring[(start + k) % n], k});
    std::sort(order.begin(), order.end());
    auto place = [&](int v) {
      const auto it = std::lower_bound(order.begin(), order.end(), std::make_pair(v, -1));
      if (it == order.end() || it->first != v)
        throw std::logic_error("one_vertex_loops: a strand segment ends off its triangle");
      return it->second;
    };
    std::vector<std::vector<int>> partner(n);  // by place
    for (const auto& [a, b] : chords[f]) {
      const int pa = place(a), pb = place(b);
      partner[std::max(pa, pb)].push_back(std::min(pa, pb));
    }
    std::vector<int> stack;  // places
    std::vector<std::array<int, 3>> pieces;
    auto emit = [&](std::vector<int> piece_places) {
      std::vector<int> poly;
      for (int p : piece_places) poly.push_back(ring[(start + p) % n]);
      if (poly.size() >= 3) ear_clip(poly, s.positions, pieces);
    };
    for (int k = 0; k < n; ++k) {
      stack.push_back(k);
      std::sort(partner[k].rbegin(), partner[k].rend());
      for (int j : partner[k]) {
        const auto at = std::find(stack.begin(), stack.end(), j);
        if (at == stack.end()) throw std::logic_error("one_vertex_loops: strand segments cross");
        emit(std::vector<int>(at, stack.end()));
        stack.erase(at + 1, stack.end() - 1);
      }
    }
    emit(stack);
    for (const auto& p : pieces) {
      tris.push_back(p);
      origin.push_back(s.triangle_origin[f]);
    }
  }
  s.triangles = std::move(tris);
  s.triangle_origin = std::move(origin);

  // Loop k: the strand to its generator's first end, the generator's middle, the strand from
  // its second end back.
  std::vector<std::vector<int>> loops(generators.size());
  auto strand = [&](const Exit& e) {
    std::vector<int> out{base};
    for (const auto& p : e.points) out.push_back(p.second);
    return out;
  };
  for (std::size_t k = 0; k < generators.size(); ++k) {
    std::vector<int> loop = strand(exits[2 * k]);
    const std::vector<int> back = strand(exits[2 * k + 1]);
    loop.insert(loop.end(), back.rbegin(), back.rend());
    loops[k] = std::move(loop);
  }
  return loops;
}

}  // namespace manifold_uv
