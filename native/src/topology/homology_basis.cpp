#include "manifold_uv/topology/homology_basis.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <queue>

#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

int edge_of(const HalfedgeMesh& m, int h) { return std::min(h, m.twin(h)); }

// The loops, and the cotree (marked on halfedges) when `in_cotree` is given.
HomologyBasis greedy_loops(const HalfedgeMesh& m, const std::vector<Eigen::Vector3d>& positions,
                           int base_vertex, std::vector<char>* in_cotree_out) {
  const int nh = m.halfedge_count(), nv = m.vertex_count(), nf = m.face_count();
  for (int h = 0; h < nh; ++h)
    if (m.is_boundary(h))
      throw InputError("homology_basis needs a closed surface: halfedge " + std::to_string(h) +
                       " lies on a boundary (cap the holes first)");
  HomologyBasis basis;
  if (base_vertex < 0) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    int used = 0;
    for (int v = 0; v < nv; ++v)
      if (m.vertex_halfedge(v) >= 0) centroid += positions[v], ++used;
    centroid /= std::max(used, 1);
    double best = std::numeric_limits<double>::infinity();
    for (int v = 0; v < nv; ++v)
      if (m.vertex_halfedge(v) >= 0 && (positions[v] - centroid).squaredNorm() < best)
        best = (positions[v] - centroid).squaredNorm(), base_vertex = v;
  }
  basis.base_vertex = base_vertex;

  auto length = [&](int h) { return (positions[m.head(h)] - positions[m.tail(h)]).norm(); };

  // Primal tree: shortest paths from the base vertex (ties by vertex index: deterministic).
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<int> parent(nv, -1);  // halfedge arriving at v along the tree
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[base_vertex] = 0;
  queue.push({0, base_vertex});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    const int h0 = m.vertex_halfedge(v);
    int h = h0;
    do {
      const int w = m.head(h);
      const double nd = d + length(h);
      if (nd < dist[w]) {
        dist[w] = nd;
        parent[w] = h;
        queue.push({nd, w});
      }
      h = m.rotate(h);
    } while (h != h0);
  }
  std::vector<char> in_tree(nh, 0);
  for (int v = 0; v < nv; ++v)
    if (parent[v] >= 0) in_tree[parent[v]] = in_tree[m.twin(parent[v])] = 1;

  // Dual cotree: maximum spanning tree of the faces over non-tree edges, weighted by the
  // length of the loop the edge closes; Kruskal with ties broken by edge index.
  std::vector<int> candidates;
  std::vector<double> loop_length(nh, 0);
  for (int h = 0; h < nh; ++h)
    if (!in_tree[h] && h == edge_of(m, h)) {
      loop_length[h] = dist[m.tail(h)] + dist[m.head(h)] + length(h);
      candidates.push_back(h);
    }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](int a, int b) { return loop_length[a] > loop_length[b]; });
  std::vector<int> face_root(nf);
  std::iota(face_root.begin(), face_root.end(), 0);
  auto find = [&](int f) {
    while (face_root[f] != f) f = face_root[f] = face_root[face_root[f]];
    return f;
  };
  std::vector<char> in_cotree(nh, 0);
  for (int h : candidates) {
    const int a = find(m.face(h)), b = find(m.face(m.twin(h)));
    if (a == b) {
      basis.generators.push_back(h);
    } else {
      face_root[std::max(a, b)] = std::min(a, b);
      in_cotree[h] = in_cotree[m.twin(h)] = 1;
    }
  }

  // Loops: tree path to the generator's tail, the generator, tree path back from its head.
  auto path_from_base = [&](int v) {
    std::vector<int> path;
    for (; v != base_vertex; v = m.tail(parent[v])) path.push_back(parent[v]);
    std::reverse(path.begin(), path.end());
    return path;
  };
  for (int g : basis.generators) {
    std::vector<int> loop = path_from_base(m.tail(g));
    loop.push_back(g);
    std::vector<int> back = path_from_base(m.head(g));
    for (auto it = back.rbegin(); it != back.rend(); ++it) loop.push_back(m.twin(*it));
    for (int h : loop) basis.total_length += length(h);
    basis.loops.push_back(std::move(loop));
  }
  if (in_cotree_out) *in_cotree_out = std::move(in_cotree);
  return basis;
}

}  // namespace

HomologyBasis homology_loops(const HalfedgeMesh& m, const std::vector<Eigen::Vector3d>& positions,
                             int base_vertex) {
  return greedy_loops(m, positions, base_vertex, nullptr);
}

HomologyBasis homology_basis(const HalfedgeMesh& m, const std::vector<Eigen::Vector3d>& positions,
                             int base_vertex) {
  std::vector<char> in_cotree;
  HomologyBasis basis = greedy_loops(m, positions, base_vertex, &in_cotree);
  const int nh = m.halfedge_count(), nf = m.face_count();

  // Cocycles: zero on the tree, delta on the generators, cotree edges fixed by peeling the
  // cotree from its leaves so that every face sums to zero. The peeling order is the same for
  // every cocycle, so it is computed once.
  std::vector<int> unknown(nf, 0);
  for (int h = 0; h < nh; ++h)
    if (in_cotree[h]) ++unknown[m.face(h)];
  std::vector<std::pair<int, int>> order;  // (face, its last unknown halfedge)
  std::vector<char> solved(nh, 0);
  std::vector<int> leaves;
  for (int f = 0; f < nf; ++f)
    if (unknown[f] == 1) leaves.push_back(f);
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const int f = leaves[i];
    if (unknown[f] != 1) continue;
    int h = m.face_halfedge(f);
    while (!(in_cotree[h] && !solved[h])) h = m.next(h);
    order.push_back({f, h});
    solved[h] = solved[m.twin(h)] = 1;
    unknown[f] = 0;
    const int g = m.face(m.twin(h));
    if (--unknown[g] == 1) leaves.push_back(g);
  }
  for (std::size_t k = 0; k < basis.generators.size(); ++k) {
    std::vector<int> theta(nh, 0);
    theta[basis.generators[k]] = 1;
    theta[m.twin(basis.generators[k])] = -1;
    for (const auto& [f, h] : order) {
      int sum = 0;
      for (int e = m.next(h); e != h; e = m.next(e)) sum += theta[e];
      theta[h] = -sum;
      theta[m.twin(h)] = sum;
    }
    basis.cocycles.push_back(std::move(theta));
  }
  return basis;
}

}  // namespace manifold_uv
