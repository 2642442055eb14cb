#include "manifold_uv/map/periodic_strip_map.h"

#include <cmath>
#include <limits>
#include <queue>

#include "manifold_uv/error.h"
#include "manifold_uv/map/centroid_system.h"

namespace manifold_uv {
namespace {

// Boundary loop of every vertex (-1 inside), loops numbered by their first halfedge.
std::vector<int> rim_of_vertex(const HalfedgeMesh& m, std::vector<std::vector<int>>& loops) {
  std::vector<int> rim(m.vertex_count(), -1);
  std::vector<char> seen(m.halfedge_count(), 0);
  for (int h = 0; h < m.halfedge_count(); ++h) {
    if (!m.is_boundary(h) || seen[h]) continue;
    loops.emplace_back();
    for (int g = h; !seen[g]; g = m.next(g)) {
      seen[g] = 1;
      loops.back().push_back(g);
      rim[m.tail(g)] = static_cast<int>(loops.size()) - 1;
    }
  }
  return rim;
}

}  // namespace

std::vector<int> same_rim_edges(const HalfedgeMesh& m) {
  std::vector<std::vector<int>> loops;
  const std::vector<int> rim = rim_of_vertex(m, loops);
  std::vector<int> out;
  for (int h = 0; h < m.halfedge_count(); ++h)
    if (h < m.twin(h) && !m.is_boundary(h) && !m.is_boundary(m.twin(h)) && rim[m.tail(h)] >= 0 &&
        rim[m.tail(h)] == rim[m.head(h)])
      out.push_back(h);
  return out;
}

std::unique_ptr<CentroidSystem> periodic_strip_system(const HalfedgeMesh& m) {
  std::vector<std::vector<int>> loops;
  const std::vector<int> rim = rim_of_vertex(m, loops);
  std::vector<char> free(m.vertex_count());
  for (int v = 0; v < m.vertex_count(); ++v) free[v] = rim[v] < 0;
  return std::make_unique<CentroidSystem>(m, free);
}

PeriodicMap periodic_strip_map(const HalfedgeMesh& m, const std::vector<Eigen::Vector3d>& positions,
                               const std::vector<double>& weights, CentroidSystem* system) {
  std::vector<std::vector<int>> loops;
  const std::vector<int> rim = rim_of_vertex(m, loops);
  if (loops.size() != 2)
    throw InputError("a cylinder map needs exactly two boundary loops, found " + std::to_string(loops.size()));
  const int nv = m.vertex_count(), nh = m.halfedge_count();
  auto length = [&](int h) { return (positions[m.head(h)] - positions[m.tail(h)]).norm(); };

  // Shortest path from rim 0 to rim 1 (Dijkstra from every vertex of rim 0).
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<int> parent(nv, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int h : loops[0]) dist[m.tail(h)] = 0, queue.push({0, m.tail(h)});
  int end = -1;
  while (!queue.empty() && end < 0) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    if (rim[v] == 1) {
      end = v;
      break;
    }
    const int h0 = m.vertex_halfedge(v);
    int h = h0;
    do {
      if (d + length(h) < dist[m.head(h)]) dist[m.head(h)] = d + length(h), parent[m.head(h)] = h, queue.push({dist[m.head(h)], m.head(h)});
      h = m.rotate(h);
    } while (h != h0);
  }
  std::vector<int> path;  // halfedges from rim 0 to rim 1
  for (int v = end; parent[v] >= 0; v = m.tail(parent[v])) path.insert(path.begin(), parent[v]);

  // The cocycle dual to the path: an edge leaving a path vertex to the path's right crosses
  // a copy of the path shifted to the right.
  std::vector<int> theta(nh, 0);
  auto mark = [&](int h) { theta[h] += 1, theta[m.twin(h)] -= 1; };
  const int k = static_cast<int>(path.size());
  for (int i = 0; i <= k; ++i) {
    const int v = i < k ? m.tail(path[i]) : m.head(path[k - 1]);
    const int forward = i < k ? path[i] : -1, backward = i > 0 ? m.twin(path[i - 1]) : -1;
    if (i == 0) {
      for (int h = m.rotate(forward); h != m.vertex_halfedge(v); h = m.rotate(h)) mark(h);
    } else if (i == k) {
      for (int h = m.vertex_halfedge(v); h != backward; h = m.rotate(h)) mark(h);
    } else {
      for (int h = m.rotate(forward); h != backward; h = m.rotate(h)) mark(h);
    }
  }

  // Rims by arc length, s increasing along the rim so that the edge carrying the cocycle
  // closes the period.
  Eigen::MatrixX2d x = Eigen::MatrixX2d::Zero(nv, 2);
  for (int r = 0; r < 2; ++r) {
    const std::vector<int>& loop = loops[r];
    const int n = static_cast<int>(loop.size());
    int cut = -1;
    for (int i = 0; i < n; ++i)
      if (theta[loop[i]] != 0) cut = i;
    if (cut < 0) throw std::logic_error("periodic_strip_map: the path does not cross rim " + std::to_string(r));
    const int dir = theta[loop[cut]] > 0 ? 1 : -1;  // +1: walk with the boundary halfedges
    double total = 0;
    for (int h : loop) total += std::max(length(h), 1e-12);
    double s = 0;
    // Start at the cut edge's far end in the walking direction.
    for (int step = 0; step < n; ++step) {
      const int i = dir > 0 ? (cut + 1 + step) % n : ((cut - step) % n + n) % n;
      const int v = m.tail(loop[i]);
      x(v, 0) = s / total;
      x(v, 1) = r;
      s += std::max(length(loop[dir > 0 ? i : (i + n - 1) % n]), 1e-12);
    }
  }

  std::vector<Eigen::Vector2d> offsets(nh);
  for (int h = 0; h < nh; ++h) offsets[h] = {theta[h], 0};
  bool symmetric = true;
  for (int h = 0; h < nh && symmetric; ++h) symmetric = weights[h] == weights[m.twin(h)];
  std::unique_ptr<CentroidSystem> own;
  if (!system) own = periodic_strip_system(m), system = own.get();
  system->solve(weights, &offsets, symmetric, x);

  PeriodicMap map;
  map.position.resize(nv);
  map.shift.resize(nh);
  for (int h = 0; h < nh; ++h) map.shift[h] = {theta[h], 0};
  std::vector<int> cell(nv);
  for (int v = 0; v < nv; ++v) {
    double s = x(v, 0);
    cell[v] = static_cast<int>(std::floor(s));
    s -= cell[v];
    if (s >= 1) s -= 1, cell[v] += 1;
    map.position[v] = {s, x(v, 1)};
  }
  for (int h = 0; h < nh; ++h) map.shift[h].x() += cell[m.head(h)] - cell[m.tail(h)];
  return map;
}

}  // namespace manifold_uv
