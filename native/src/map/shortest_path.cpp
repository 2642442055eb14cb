#include "manifold_uv/map/shortest_path.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <string>
#include <utility>

#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

void check_vertex(const HalfedgeMesh& mesh, const std::vector<char>& blocked, int v,
                  const char* role) {
  if (v < 0 || v >= mesh.vertex_count())
    throw InputError(std::string("the path's ") + role + " vertex " + std::to_string(v) +
                     " is out of range, expected 0 to " + std::to_string(mesh.vertex_count() - 1));
  if (!blocked.empty() && blocked[v])
    throw InputError(std::string("the path's ") + role + " vertex " + std::to_string(v) +
                     " is blocked");
}

}  // namespace

VertexDistances vertex_distances(const HalfedgeMesh& mesh,
                                 const std::vector<Eigen::Vector3d>& positions,
                                 const std::vector<int>& sources, const std::vector<char>& blocked,
                                 int max_settled) {
  const int nv = mesh.vertex_count();
  if (static_cast<int>(positions.size()) != nv)
    throw InputError("the path search has " + std::to_string(positions.size()) +
                     " positions for a mesh of " + std::to_string(nv) + " vertices");
  if (!blocked.empty() && static_cast<int>(blocked.size()) != nv)
    throw InputError("the path search has " + std::to_string(blocked.size()) +
                     " blocked flags for a mesh of " + std::to_string(nv) + " vertices");
  for (int s : sources) check_vertex(mesh, blocked, s, "source");
  VertexDistances out;
  out.distance.assign(nv, std::numeric_limits<double>::infinity());
  out.previous.assign(nv, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  for (int s : sources)
    if (out.distance[s] > 0) out.distance[s] = 0, heap.push({0.0, s});
  std::vector<char> done(nv, 0);
  int settled = 0;
  while (!heap.empty() && (max_settled <= 0 || settled < max_settled)) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (done[v]) continue;
    done[v] = 1;
    ++settled;
    const int first = mesh.vertex_halfedge(v);
    if (first < 0) continue;
    // Round v: rotate() visits every outgoing halfedge, the boundary one included.
    int h = first;
    do {
      const int w = mesh.head(h);
      if (blocked.empty() || !blocked[w]) {
        const double nd = d + (positions[w] - positions[v]).norm();
        // Equal lengths: the smaller predecessor wins, for a result free of heap order.
        if (nd < out.distance[w] || (nd == out.distance[w] && !done[w] && v < out.previous[w])) {
          out.distance[w] = nd;
          out.previous[w] = v;
          heap.push({nd, w});
        }
      }
      h = mesh.rotate(h);
    } while (h != first);
  }
  return out;
}

std::vector<int> shortest_path(const HalfedgeMesh& mesh,
                               const std::vector<Eigen::Vector3d>& positions, int from, int to,
                               const std::vector<char>& blocked) {
  check_vertex(mesh, blocked, to, "target");
  const VertexDistances d = vertex_distances(mesh, positions, {from}, blocked);
  if (d.distance[to] == std::numeric_limits<double>::infinity()) return {};
  std::vector<int> path;
  for (int v = to; v >= 0; v = d.previous[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace manifold_uv
