#include "manifold_uv/map/grow_disk.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <queue>
#include <string>
#include <utility>

#include "manifold_uv/error.h"
#include "manifold_uv/map/shortest_path.h"

namespace manifold_uv {
namespace {

// The region's state: faces in it, and per vertex how many of its faces hold it.
struct Region {
  const HalfedgeMesh& mesh;
  std::vector<char> in;
  std::vector<int> vertex_faces;

  bool inside(int f) const { return f >= 0 && in[f]; }
  // Halfedge h of a face lies on the region's boundary from the face's side when exactly one
  // of the two faces beside it is in the region.
  bool crosses(int h) const { return inside(mesh.face(h)) != inside(mesh.face(mesh.twin(h))); }

  std::array<int, 3> halfedges(int f) const {
    const int h = mesh.face_halfedge(f);
    return {h, mesh.next(h), mesh.next(mesh.next(h))};
  }
  int boundary_edges(int f) const {
    int n = 0;
    for (int h : halfedges(f)) n += crosses(h) && mesh.face(mesh.twin(h)) >= 0;
    return n;
  }

  // An outside face may join when the region's boundary meets it in one contiguous run:
  // one shared edge with its third vertex new to the region, or two shared edges (their
  // middle vertex then leaves the boundary). Three would close the surface.
  bool may_add(int f) const {
    const auto hs = halfedges(f);
    int shared = 0, lone = -1;
    for (int k = 0; k < 3; ++k)
      if (inside(mesh.face(mesh.twin(hs[k])))) ++shared, lone = k;
    if (shared == 1) return vertex_faces[mesh.tail(mesh.next(mesh.next(hs[lone])))] == 0;
    return shared == 2;
  }
  // A region face may leave when it has two edges on the boundary and the third inside:
  // their middle vertex belongs to it alone.
  bool may_remove(int f) const {
    const auto hs = halfedges(f);
    int shared = 0;
    for (int h : hs) shared += inside(mesh.face(mesh.twin(h)));
    return shared == 1;
  }
  void set(int f, bool value) {
    in[f] = value;
    for (int h : halfedges(f)) vertex_faces[mesh.tail(h)] += value ? 1 : -1;
  }
};

double face_area(const HalfedgeMesh& mesh, const std::vector<Eigen::Vector3d>& p, int f) {
  const int h = mesh.face_halfedge(f);
  const Eigen::Vector3d& a = p[mesh.tail(h)];
  const Eigen::Vector3d& b = p[mesh.head(h)];
  const Eigen::Vector3d& c = p[mesh.head(mesh.next(h))];
  return 0.5 * (b - a).cross(c - a).norm();
}

}  // namespace

GrownDisk grow_disk(const HalfedgeMesh& mesh, const std::vector<Eigen::Vector3d>& positions,
                    int seed, const GrowDiskOptions& options) {
  const int nf = mesh.face_count();
  if (seed < 0 || seed >= nf)
    throw InputError("the disk's seed face " + std::to_string(seed) +
                     " is out of range, expected 0 to " + std::to_string(nf - 1));
  if (static_cast<int>(positions.size()) != mesh.vertex_count())
    throw InputError("grow_disk has " + std::to_string(positions.size()) +
                     " positions for a mesh of " + std::to_string(mesh.vertex_count()) +
                     " vertices");
  for (int f = 0; f < nf; ++f) {
    const int h = mesh.face_halfedge(f);
    if (mesh.next(mesh.next(mesh.next(h))) != h)
      throw InputError("grow_disk needs triangles, face " + std::to_string(f) + " is not one");
  }
  Region region{mesh, std::vector<char>(nf, 0), std::vector<int>(mesh.vertex_count(), 0)};
  const auto seed_corners = region.halfedges(seed);
  std::vector<int> sources;
  for (int h : seed_corners) sources.push_back(mesh.tail(h));
  // A face target needs only the seed's neighbourhood (a disk of F faces has about F/2
  // vertices); unsettled vertices stay at infinity and their faces come last, by index.
  const int settle =
      options.target_area > 0 || options.target_faces <= 0 ? 0 : 2 * options.target_faces + 64;
  const VertexDistances d = vertex_distances(mesh, positions, sources, {}, settle);
  auto priority = [&](int f) {
    double p = 0;
    for (int h : region.halfedges(f)) p = std::max(p, d.distance[mesh.tail(h)]);
    return p;
  };

  GrownDisk out;
  int count = 0;
  auto reached = [&] {
    const bool area = options.target_area > 0 && out.area >= options.target_area;
    const bool faces = options.target_faces > 0 && count >= options.target_faces;
    return area || faces || count == nf - 1;
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  auto add = [&](int f) {
    region.set(f, true);
    out.area += face_area(mesh, positions, f);
    ++count;
    for (int h : region.halfedges(f)) {
      const int g = mesh.face(mesh.twin(h));
      if (g >= 0 && !region.in[g]) heap.push({priority(g), g});
    }
  };
  add(seed);
  while (!heap.empty() && !reached()) {
    const int f = heap.top().second;
    heap.pop();
    // A face refused now may be offered again when a neighbour joins.
    if (!region.in[f] && region.may_add(f)) add(f);
  }

  if (options.clean_up) {
    // Each round removes a fin or fills a chink; a fin's removal can expose the next one
    // along a strip, so go until none is left (at most one round per face).
    for (bool changed = true; changed;) {
      changed = false;
      for (int f = 0; f < nf; ++f) {
        if (!region.in[f] && region.boundary_edges(f) == 2 && count < nf - 1 && region.may_add(f)) {
          region.set(f, true);
          out.area += face_area(mesh, positions, f);
          ++count, ++out.chinks_filled, changed = true;
        }
      }
      for (int f = 0; f < nf; ++f) {
        if (region.in[f] && f != seed && region.boundary_edges(f) == 2 && region.may_remove(f)) {
          region.set(f, false);
          out.area -= face_area(mesh, positions, f);
          --count, ++out.fins_removed, changed = true;
        }
      }
    }
  }
  out.in_disk = std::move(region.in);
  for (int f = 0; f < nf; ++f)
    if (out.in_disk[f]) out.faces.push_back(f);
  return out;
}

RegionTopology region_topology(const HalfedgeMesh& mesh, const std::vector<char>& in_region) {
  if (static_cast<int>(in_region.size()) != mesh.face_count())
    throw InputError("the region has " + std::to_string(in_region.size()) +
                     " face flags for a mesh of " + std::to_string(mesh.face_count()) + " faces");
  auto inside = [&](int f) { return f >= 0 && in_region[f]; };
  RegionTopology out;
  std::vector<char> vertex_used(mesh.vertex_count(), 0);
  std::vector<int> boundary_out(mesh.vertex_count(), 0);
  long long faces = 0, edges = 0, vertices = 0;
  std::vector<int> next_on_boundary(mesh.halfedge_count(), -1);
  for (int h = 0; h < mesh.halfedge_count(); ++h) {
    const bool here = inside(mesh.face(h)), there = inside(mesh.face(mesh.twin(h)));
    if (here && (there ? h < mesh.twin(h) : true)) ++edges;
    if (here) vertex_used[mesh.tail(h)] = 1;
    if (here && !there) ++boundary_out[mesh.tail(h)];
  }
  for (int f = 0; f < mesh.face_count(); ++f) faces += in_region[f] != 0;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    vertices += vertex_used[v];
    out.pinched_vertices += boundary_out[v] > 1;
  }
  out.euler_characteristic = vertices - edges + faces;
  // Loops: follow boundary halfedges (region side) head to tail; at a pinch any order is a loop
  // count of the same parity, and the pinch is reported on its own.
  std::vector<char> seen(mesh.halfedge_count(), 0);
  std::vector<std::vector<int>> leaving(mesh.vertex_count());
  for (int h = 0; h < mesh.halfedge_count(); ++h)
    if (inside(mesh.face(h)) && !inside(mesh.face(mesh.twin(h))))
      leaving[mesh.tail(h)].push_back(h);
  for (int h = 0; h < mesh.halfedge_count(); ++h) {
    if (seen[h] || !inside(mesh.face(h)) || inside(mesh.face(mesh.twin(h)))) continue;
    ++out.boundary_loops;
    for (int g = h; !seen[g];) {
      seen[g] = 1;
      int nxt = -1;
      for (int c : leaving[mesh.head(g)])
        if (!seen[c]) nxt = c;
      if (nxt < 0) break;
      g = nxt;
    }
  }
  return out;
}

}  // namespace manifold_uv
