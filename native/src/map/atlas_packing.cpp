#include "manifold_uv/map/atlas_packing.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "manifold_uv/error.h"
#include "manifold_uv/mesh/edge_table.h"
#include "manifold_uv/mesh/triangulation.h"

namespace manifold_uv {
namespace {

struct Island {
  std::vector<int> faces;
  Eigen::AlignedBox2d box;
  double density = 1;  // island units per chart unit, before the global scale
  Eigen::Vector2d origin{0, 0};
};

double polygon_uv_area(const PolygonMesh& mesh, const std::vector<Eigen::Vector2d>& uv, int f) {
  double a = 0;
  const int b = mesh.face_start[f], e = mesh.face_start[f + 1];
  for (int k = b; k < e; ++k) {
    const Eigen::Vector2d& p = uv[k];
    const Eigen::Vector2d& q = uv[k + 1 < e ? k + 1 : b];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * std::abs(a);
}

// Shelf packing of the islands' padded boxes at a global scale; returns the height used
// (width is 1) and sets each island's origin.
double shelf_pack(std::vector<Island>& islands, const std::vector<int>& order, double scale, double pad) {
  double x = pad, y = pad, shelf = 0;
  for (int i : order) {
    Island& is = islands[i];
    const Eigen::Vector2d size = is.box.sizes() * is.density * scale;
    if (x + size.x() + pad > 1 && x > pad) {
      y += shelf + pad;
      x = pad;
      shelf = 0;
    }
    is.origin = {x, y};
    x += size.x() + pad;
    shelf = std::max(shelf, size.y());
    if (size.x() + 2 * pad > 1) return std::numeric_limits<double>::infinity();
  }
  return y + shelf + pad;
}

}  // namespace

std::vector<Eigen::Vector2d> lay_flat(const PolygonMesh& mesh, int f) {
  if (f < 0 || f >= mesh.face_count())
    throw InputError("lay_flat: face " + std::to_string(f) + " out of range; the mesh has " +
                     std::to_string(mesh.face_count()) + " faces");
  const int b = mesh.face_start[f], e = mesh.face_start[f + 1];
  std::vector<Eigen::Vector2d> uv(e - b, Eigen::Vector2d::Zero());
  const auto p = [&](int k) -> const Eigen::Vector3d& { return mesh.positions[mesh.corner_vertex[k]]; };
  Eigen::Vector3d normal = newell_normal(mesh, f);
  if (!(normal.norm() > 0)) return uv;
  normal.normalize();
  // The first edge with a length across the normal gives the u axis.
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  for (int k = b + 1; k < e && !(u.norm() > 0); ++k) u = p(k) - p(b) - (p(k) - p(b)).dot(normal) * normal;
  if (!(u.norm() > 0)) return uv;
  u.normalize();
  const Eigen::Vector3d v = normal.cross(u);
  for (int k = b; k < e; ++k) uv[k - b] = {(p(k) - p(b)).dot(u), (p(k) - p(b)).dot(v)};
  return uv;
}

PackedAtlas pack_atlas(const PolygonMesh& mesh, const std::vector<Eigen::Vector2d>& corner_uv,
                       const std::vector<int>& face_chart, const PackOptions& options) {
  if (options.texture_size < 1 || options.padding < 0 || 2 * options.padding >= options.texture_size)
    throw InputError("texture size " + std::to_string(options.texture_size) + " and padding " +
                     std::to_string(options.padding) +
                     " do not fit: expected texture_size >= 1 and 0 <= 2 * padding < texture_size");
  const int nf = mesh.face_count();
  const EdgeTable edges = build_edge_table(mesh);

  // Islands: union faces across edges whose ends agree in the shared chart.
  std::vector<int> root(nf);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int f) {
    while (root[f] != f) f = root[f] = root[root[f]];
    return f;
  };
  for (int e = 0; e < edges.edge_count(); ++e) {
    if (edges.edge_use[e] != 2) continue;
    const int c0 = edges.edge_corners[e][0], c1 = edges.edge_corners[e][1];
    const int f0 = edges.corner_face[c0], f1 = edges.corner_face[c1];
    if (face_chart[f0] < 0 || face_chart[f0] != face_chart[f1]) continue;
    const int n0 = edges.next_corner(mesh, c0), n1 = edges.next_corner(mesh, c1);
    const bool same = mesh.corner_vertex[c0] == mesh.corner_vertex[c1];
    const bool agree = same ? (corner_uv[c0] == corner_uv[c1] && corner_uv[n0] == corner_uv[n1])
                            : (corner_uv[c0] == corner_uv[n1] && corner_uv[n0] == corner_uv[c1]);
    if (!agree) continue;
    const int a = find(f0), b = find(f1);
    if (a != b) root[std::max(a, b)] = std::min(a, b);
  }
  PackedAtlas out;
  out.face_island.assign(nf, -1);
  std::vector<Island> islands;
  std::vector<int> island_of_root(nf, -1);
  for (int f = 0; f < nf; ++f) {
    if (face_chart[f] < 0) continue;
    const int r = find(f);
    if (island_of_root[r] < 0) {
      island_of_root[r] = static_cast<int>(islands.size());
      islands.emplace_back();
    }
    Island& is = islands[island_of_root[r]];
    is.faces.push_back(f);
    out.face_island[f] = island_of_root[r];
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k) is.box.extend(corner_uv[k]);
  }
  out.islands = static_cast<int>(islands.size());
  out.corner_uv.assign(mesh.corner_count(), Eigen::Vector2d::Zero());
  if (islands.empty()) return out;

  // One texel density: scale each island by sqrt(3D area / chart area).
  for (Island& is : islands) {
    double area3 = 0, area2 = 0;
    for (int f : is.faces) area3 += polygon_area(mesh, f), area2 += polygon_uv_area(mesh, corner_uv, f);
    is.density = area2 > 0 && area3 > 0 ? std::sqrt(area3 / area2) : 1.0;
    if (is.box.sizes().maxCoeff() * is.density == 0) is.density = 1;
  }
  std::vector<int> order(islands.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return islands[a].box.sizes().y() * islands[a].density > islands[b].box.sizes().y() * islands[b].density;
  });

  // The largest global scale whose shelves fit in the unit square, by bisection.
  const double pad = static_cast<double>(options.padding) / options.texture_size;
  double largest = 0;
  for (const Island& is : islands) largest = std::max(largest, is.box.sizes().maxCoeff() * is.density);
  double lo = 0, hi = (1 - 2 * pad) / largest;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (shelf_pack(islands, order, mid, pad) <= 1 ? lo : hi) = mid;
  }
  shelf_pack(islands, order, lo, pad);

  double covered = 0;
  for (const Island& is : islands) {
    const double s = is.density * lo;
    for (int f : is.faces) {
      for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k)
        out.corner_uv[k] = is.origin + (corner_uv[k] - is.box.min()) * s;
      covered += polygon_uv_area(mesh, out.corner_uv, f);
    }
  }
  out.utilisation = covered;
  return out;
}

}  // namespace manifold_uv
