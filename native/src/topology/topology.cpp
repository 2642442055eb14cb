#include "manifold_uv/topology/topology.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/mesh/edge_table.h"
#include "manifold_uv/mesh/triangulation.h"

namespace manifold_uv {
namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  // The smaller root wins, so roots do not depend on the order of unions.
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a < b) parent[b] = a;
    else if (b < a) parent[a] = b;
  }
};

void reject_non_manifold_edges(const EdgeTable& edges) {
  std::vector<long long> bad;
  int example = -1;
  for (int e = 0; e < edges.edge_count(); ++e)
    if (edges.edge_use[e] > 2) {
      bad.push_back(e);
      if (example < 0) example = e;
    }
  if (bad.empty()) return;
  const auto& v = edges.edge_vertices[example];
  throw InputError("non-manifold mesh: " + std::to_string(bad.size()) +
                   " edges are shared by more than two faces (first: the edge between vertices " +
                   std::to_string(v[0]) + " and " + std::to_string(v[1]) + ", shared by " +
                   std::to_string(edges.edge_use[example]) + " faces)");
}

// The faces around each vertex must form one fan. Corners at a vertex are joined across each
// interior edge; a vertex whose corners fall into two or more groups is non-manifold.
void reject_non_manifold_vertices(const PolygonMesh& mesh, const EdgeTable& edges) {
  UnionFind fans(mesh.corner_count());
  for (int e = 0; e < edges.edge_count(); ++e) {
    if (edges.edge_use[e] != 2) continue;
    const int c0 = edges.edge_corners[e][0], c1 = edges.edge_corners[e][1];
    const int n0 = edges.next_corner(mesh, c0), n1 = edges.next_corner(mesh, c1);
    if (mesh.corner_vertex[c0] == mesh.corner_vertex[c1]) {
      fans.unite(c0, c1);
      fans.unite(n0, n1);
    } else {
      fans.unite(c0, n1);
      fans.unite(n0, c1);
    }
  }
  std::vector<int> fan_count(mesh.vertex_count(), 0);
  for (int k = 0; k < mesh.corner_count(); ++k)
    if (fans.find(k) == k) ++fan_count[mesh.corner_vertex[k]];
  std::vector<long long> bad;
  for (int v = 0; v < mesh.vertex_count(); ++v)
    if (fan_count[v] > 1) bad.push_back(v);
  if (!bad.empty())
    throw InputError("non-manifold mesh: " +
                     describe_offenders(bad, "vertices whose faces form more than one fan") +
                     "; vertex " + std::to_string(bad.front()) + " joins " +
                     std::to_string(fan_count[bad.front()]) + " separate fans");
}

}  // namespace

CapHoles cap_holes_from_string(const std::string& word) {
  if (word == "auto") return CapHoles::automatic;
  if (word == "all") return CapHoles::all;
  throw InputError("cap_holes should be \"auto\" or \"all\", got \"" + word + "\"");
}

Topology analyze(const PolygonMesh& mesh, CapHoles cap_holes) {
  validate(mesh);
  return analyze(mesh, build_edge_table(mesh), cap_holes);
}

Topology analyze(const PolygonMesh& mesh, const EdgeTable& edges, CapHoles cap_holes) {
  reject_non_manifold_edges(edges);
  reject_non_manifold_vertices(mesh, edges);

  const int nf = mesh.face_count(), nv = mesh.vertex_count();
  Topology topo;
  topo.faces = nf;
  topo.edges = edges.edge_count();
  topo.triangles = mesh.corner_count() - 2 * nf;
  std::vector<char> referenced(nv, 0);
  for (int v : mesh.corner_vertex) referenced[v] = 1;
  topo.vertices = static_cast<int>(std::count(referenced.begin(), referenced.end(), 1));
  topo.unreferenced_vertices = nv - topo.vertices;
  const double diagonal = bounding_diagonal(mesh);
  const double zero_area = kZeroAreaTolerance * diagonal * diagonal;
  for (int f = 0; f < nf; ++f)
    if (polygon_area(mesh, f) <= zero_area) ++topo.zero_area_faces;

  // Components by breadth-first search over faces, in face order, propagating the winding:
  // two faces agree across an edge when they run it in opposite directions.
  topo.face_component.assign(nf, -1);
  std::vector<char> parity(nf, 0);
  std::vector<int> queue;
  queue.reserve(nf);
  for (int seed = 0; seed < nf; ++seed) {
    if (topo.face_component[seed] >= 0) continue;
    const int c = static_cast<int>(topo.components.size());
    topo.components.emplace_back();
    ComponentTopology& comp = topo.components.back();
    queue.clear();
    queue.push_back(seed);
    topo.face_component[seed] = c;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int f = queue[head];
      for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k) {
        const int e = edges.corner_edge[k];
        if (edges.edge_use[e] != 2) continue;
        const int other = edges.edge_corners[e][0] == k ? edges.edge_corners[e][1] : edges.edge_corners[e][0];
        const int g = edges.corner_face[other];
        const bool same_direction = mesh.corner_vertex[k] == mesh.corner_vertex[other];
        const char wanted = parity[f] ^ static_cast<char>(same_direction);
        if (topo.face_component[g] < 0) {
          topo.face_component[g] = c;
          parity[g] = wanted;
          queue.push_back(g);
        } else if (parity[g] != wanted) {
          comp.orientable = false;
        }
      }
    }
    std::sort(queue.begin(), queue.end());
    comp.face_ids = queue;
  }

  topo.flipped.assign(nf, 0);
  for (ComponentTopology& comp : topo.components) {
    if (!comp.orientable) continue;
    int ones = 0;
    for (int f : comp.face_ids) ones += parity[f];
    const bool invert = 2 * ones > static_cast<int>(comp.face_ids.size());
    for (int f : comp.face_ids) topo.flipped[f] = parity[f] ^ static_cast<char>(invert);
    topo.reoriented_faces += invert ? static_cast<int>(comp.face_ids.size()) - ones : ones;
  }

  // Per-component counts. Manifold vertices belong to exactly one component.
  std::vector<int> vertex_component(nv, -1);
  for (int f = 0; f < nf; ++f) {
    ComponentTopology& comp = topo.components[topo.face_component[f]];
    ++comp.faces;
    comp.triangles += mesh.face_size(f) - 2;
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k) {
      const int v = mesh.corner_vertex[k];
      if (vertex_component[v] < 0) {
        vertex_component[v] = topo.face_component[f];
        ++comp.vertices;
      }
    }
  }
  for (int e = 0; e < edges.edge_count(); ++e)
    ++topo.components[vertex_component[edges.edge_vertices[e][0]]].edges;

  // Boundary loops: on manifold vertices every boundary vertex has exactly two boundary
  // edges. Each loop runs the way its boundary halfedges do (against the oriented faces).
  std::vector<std::array<int, 2>> boundary_at(nv, {-1, -1});
  for (int e = 0; e < edges.edge_count(); ++e) {
    if (edges.edge_use[e] != 1) continue;
    for (int v : edges.edge_vertices[e]) (boundary_at[v][0] < 0 ? boundary_at[v][0] : boundary_at[v][1]) = e;
  }
  std::vector<char> traced(edges.edge_count(), 0);
  for (int e0 = 0; e0 < edges.edge_count(); ++e0) {
    if (edges.edge_use[e0] != 1 || traced[e0]) continue;
    // Direction of the boundary halfedge on e0: the reverse of its face's oriented side.
    const int k = edges.edge_corners[e0][0];
    const int f = edges.corner_face[k];
    int from = mesh.corner_vertex[edges.next_corner(mesh, k)], to = mesh.corner_vertex[k];
    if (topo.flipped[f]) std::swap(from, to);
    std::vector<int> loop{from};
    int e = e0;
    while (!traced[e]) {
      traced[e] = 1;
      if (to == loop.front()) break;
      loop.push_back(to);
      const auto& at = boundary_at[to];
      e = at[0] == e ? at[1] : at[0];
      const auto& ev = edges.edge_vertices[e];
      to = ev[0] == to ? ev[1] : ev[0];
    }
    ComponentTopology& comp = topo.components[topo.face_component[f]];
    comp.loops.push_back(std::move(loop));
  }

  for (ComponentTopology& comp : topo.components) {
    comp.boundary_loops = static_cast<int>(comp.loops.size());
    comp.euler_characteristic = comp.vertices - comp.edges + comp.faces;
    if (!comp.orientable) continue;
    const int g = (2 - comp.euler_characteristic - comp.boundary_loops) / 2;
    comp.genus = g;
    const bool cap_all = cap_holes == CapHoles::all || g >= 1 || comp.boundary_loops >= 3;
    comp.holes_capped = cap_all ? comp.boundary_loops : 0;
    const int open = comp.boundary_loops - comp.holes_capped;
    if (g == 0)
      comp.manifold = open == 0 ? ManifoldKind::sphere : open == 1 ? ManifoldKind::plane : ManifoldKind::cylinder;
    else
      comp.manifold = g == 1 ? ManifoldKind::torus : ManifoldKind::n_torus;
  }
  return topo;
}

}  // namespace manifold_uv
