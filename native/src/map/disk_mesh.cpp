#include "manifold_uv/map/disk_mesh.h"

#include <algorithm>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/topology/hole_capping.h"

namespace manifold_uv {
namespace {

std::string edge_name(const DiskMesh& disk, int a, int b) {
  auto name = [&](int v) {
    const int input = disk.vertex_input[v];
    return input >= 0 ? std::to_string(input) : "split vertex " + std::to_string(v);
  };
  return "(" + name(a) + ", " + name(b) + ")";
}

}  // namespace

VertexStars vertex_stars(const DiskMesh& disk) {
  const int nv = disk.vertex_count();
  VertexStars stars;
  // Each triangle corner (v, a, b) becomes the wedge (a, b) of v's star.
  std::vector<int> count(nv + 1, 0);
  for (const auto& t : disk.triangles)
    for (int v : t) ++count[v + 1];
  for (int v = 0; v < nv; ++v) count[v + 1] += count[v];
  std::vector<std::pair<int, int>> wedge(count[nv]);
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (const auto& t : disk.triangles)
    for (int k = 0; k < 3; ++k) wedge[fill[t[k]]++] = {t[(k + 1) % 3], t[(k + 2) % 3]};

  stars.start.assign(nv + 1, 0);
  stars.on_boundary.assign(nv, 0);
  stars.ring.reserve(count[nv] + nv);
  std::vector<int> seconds;
  for (int v = 0; v < nv; ++v) {
    auto first = wedge.begin() + count[v], last = wedge.begin() + count[v + 1];
    std::sort(first, last);
    for (auto it = first; it + 1 < last; ++it)
      if (it->first == (it + 1)->first)
        throw InputError("edge " + edge_name(disk, v, it->first) +
                         " is used twice in the same direction: the faces are wound "
                         "inconsistently or the edge is not manifold");
    const int d = static_cast<int>(last - first);
    if (d == 0)
      throw InputError("vertex " + std::to_string(disk.vertex_input[v]) + " is in no triangle");
    seconds.clear();
    for (auto it = first; it != last; ++it) seconds.push_back(it->second);
    std::sort(seconds.begin(), seconds.end());
    // A fan starts at the wedge whose first side is no wedge's second side: the boundary.
    auto start = first;
    for (auto it = first; it != last; ++it)
      if (!std::binary_search(seconds.begin(), seconds.end(), it->first)) {
        start = it;
        stars.on_boundary[v] = 1;
        break;
      }
    int visited = 0;
    auto cur = start;
    stars.ring.push_back(cur->first);
    while (true) {
      ++visited;
      const int b = cur->second;
      auto next = std::lower_bound(first, last, std::make_pair(b, -1));
      if (next == last || next->first != b) {
        stars.ring.push_back(b);  // the open end of a boundary fan
        break;
      }
      if (next == start || visited > d) break;
      stars.ring.push_back(b);
      cur = next;
    }
    if (visited != d)
      throw InputError("vertex " + std::to_string(disk.vertex_input[v]) +
                       " is not manifold: its triangles form more than one fan");
    stars.start[v + 1] = static_cast<int>(stars.ring.size());
  }
  return stars;
}

DiskMesh make_disk(const std::vector<Eigen::Vector3d>& positions,
                   const std::vector<std::array<int, 3>>& triangles) {
  if (triangles.empty()) throw InputError("the disk has no triangles");
  const int n_input = static_cast<int>(positions.size());
  DiskMesh disk;
  std::vector<int> local(n_input, -1);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    for (int v : tri)
      if (v < 0 || v >= n_input)
        throw InputError("triangle " + std::to_string(t) + " has vertex index " +
                         std::to_string(v) + ", expected 0 to " + std::to_string(n_input - 1));
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
      throw InputError("triangle " + std::to_string(t) + " repeats a vertex (" +
                       std::to_string(tri[0]) + ", " + std::to_string(tri[1]) + ", " +
                       std::to_string(tri[2]) + ")");
    for (int v : tri) {
      if (!positions[v].allFinite())
        throw InputError("vertex " + std::to_string(v) + " has a NaN or infinite coordinate");
      local[v] = 0;
    }
  }
  // Local numbers follow the input numbers, so an all-referenced input keeps its numbering.
  const auto referenced = static_cast<std::size_t>(std::count(local.begin(), local.end(), 0));
  disk.positions.reserve(referenced), disk.vertex_input.reserve(referenced);
  disk.vertex_parents.reserve(referenced);
  for (int v = 0; v < n_input; ++v) {
    if (local[v] < 0) continue;
    local[v] = disk.vertex_count();
    disk.positions.push_back(positions[v]);
    disk.vertex_input.push_back(v);
    disk.vertex_parents.push_back({-1, -1});
  }
  disk.triangles.reserve(triangles.size());
  disk.triangle_input.reserve(triangles.size());
  disk.triangle_bary.reserve(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    disk.triangles.push_back({local[tri[0]], local[tri[1]], local[tri[2]]});
    disk.triangle_input.push_back(static_cast<int>(t));
    disk.triangle_bary.push_back(
        {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()});
  }

  // The stars find repeated directed edges and non-manifold vertices; a boundary vertex's
  // ring starts at its successor along the loop.
  const VertexStars stars = vertex_stars(disk);
  const int nv = disk.vertex_count();
  std::vector<int> boundary_next(nv, -1);
  int boundary_edges = 0;
  for (int v = 0; v < nv; ++v)
    if (stars.on_boundary[v]) {
      boundary_next[v] = stars.ring[stars.start[v]];
      ++boundary_edges;
    }

  if (boundary_edges == 0)
    throw InputError("the surface is closed, expected a disk with one boundary loop");
  const int first = static_cast<int>(
      std::find_if(boundary_next.begin(), boundary_next.end(), [](int b) { return b >= 0; }) -
      boundary_next.begin());
  for (int v = first;;) {
    disk.boundary.push_back(v);
    v = boundary_next[v];
    if (v == first || static_cast<int>(disk.boundary.size()) > boundary_edges) break;
  }
  if (static_cast<int>(disk.boundary.size()) != boundary_edges)
    throw InputError("expected a disk with one boundary loop, found a loop of " +
                     std::to_string(disk.boundary.size()) + " of the " +
                     std::to_string(boundary_edges) + " boundary edges");
  const long long edges = (3LL * disk.triangle_count() + boundary_edges) / 2;
  const long long euler = nv - edges + disk.triangle_count();
  if (euler != 1)
    throw InputError("expected a disk (Euler characteristic 1), found Euler characteristic " +
                     std::to_string(euler) + " (genus " + std::to_string((1 - euler) / 2) +
                     " with one boundary loop)");
  return disk;
}

DiskMesh make_disk(const PolygonMesh& mesh, const Topology& topology, int component,
                   const Triangulation& triangulation) {
  if (component < 0 || component >= static_cast<int>(topology.components.size()))
    throw InputError("component " + std::to_string(component) + " does not exist (the mesh has " +
                     std::to_string(topology.components.size()) + ")");
  const ComponentTopology& comp = topology.components[component];
  if (!comp.orientable || comp.genus != 0 || comp.boundary_loops != 1 || comp.holes_capped != 0)
    throw InputError("component " + std::to_string(component) +
                     " is not a disk: expected genus 0 and one uncapped boundary loop");
  const CappedComponent capped = cap_holes(mesh, topology, component, triangulation);
  return make_disk(mesh.positions, capped.triangles);
}

std::vector<std::pair<int, double>> input_combination(const DiskMesh& disk, int v) {
  std::vector<std::pair<int, double>> out;
  std::vector<std::pair<int, double>> todo{{v, 1.0}};
  while (!todo.empty()) {
    auto [u, w] = todo.back();
    todo.pop_back();
    if (disk.vertex_input[u] >= 0) {
      out.push_back({disk.vertex_input[u], w});
    } else {
      todo.push_back({disk.vertex_parents[u][0], w / 2});
      todo.push_back({disk.vertex_parents[u][1], w / 2});
    }
  }
  std::sort(out.begin(), out.end());
  std::vector<std::pair<int, double>> merged;
  for (const auto& e : out) {
    if (!merged.empty() && merged.back().first == e.first)
      merged.back().second += e.second;
    else
      merged.push_back(e);
  }
  return merged;
}

std::vector<std::array<int, 3>> input_corner_vertices(const DiskMesh& disk,
                                                      int input_triangle_count) {
  std::vector<std::array<int, 3>> out(std::max(input_triangle_count, 0), {-1, -1, -1});
  for (int t = 0; t < disk.triangle_count(); ++t) {
    const int input = disk.triangle_input[t];
    if (input < 0 || input >= input_triangle_count)
      throw InputError("triangle " + std::to_string(t) + " comes from input triangle " +
                       std::to_string(input) + ", expected 0 to " +
                       std::to_string(input_triangle_count - 1));
    // A piece's corner is input corner k exactly where its barycentric coordinates are e_k.
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        if (disk.triangle_bary[t][c][k] == 1) out[input][k] = disk.triangles[t][c];
  }
  return out;
}

}  // namespace manifold_uv
