#include <algorithm>
#include <cmath>

#include "component_builders.h"
#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/map/edge_split.h"
#include "manifold_uv/map/periodic_relax.h"
#include "manifold_uv/map/periodic_strip_map.h"
#include "manifold_uv/map/repair.h"
#include "manifold_uv/map/symmetric_weights.h"

namespace manifold_uv::detail {
namespace {

// s -> -s, so that the map keeps the orientation, then wrapped into [0,1).
void mirror_strip_map(const HalfedgeMesh& he, PeriodicMap& map) {
  std::vector<int> cell(map.position.size(), 0);
  for (std::size_t v = 0; v < map.position.size(); ++v) {
    double& x = map.position[v].x();
    x = -x;
    if (x < 0) x += 1, cell[v] = -1;
  }
  for (int h = 0; h < he.halfedge_count(); ++h)
    map.shift[h].x() = -map.shift[h].x() + cell[he.head(h)] - cell[he.tail(h)];
}

Eigen::Vector3d cylinder_point(const Eigen::Vector2d& p) {
  return {std::cos(2 * M_PI * p.x()), p.y() - 0.5, std::sin(2 * M_PI * p.x())};
}

}  // namespace

// The annulus onto the flat cylinder; same-rim edges are split first (their midpoints become
// interior vertices of the solve only: outputs stay on the input triangles).
ComponentImage build_cylinder(const LocalSurface& s, const Atlas& atlas, double diagonal,
                              const MapOptions& options) {
  ComponentImage b;
  DiskMesh annulus;
  annulus.positions = s.mesh.positions;
  for (int f = 0; f < s.mesh.face_count(); ++f)
    annulus.triangles.push_back({s.mesh.corner_vertex[3 * f], s.mesh.corner_vertex[3 * f + 1], s.mesh.corner_vertex[3 * f + 2]});
  for (int v = 0; v < annulus.vertex_count(); ++v) annulus.vertex_input.push_back(v), annulus.vertex_parents.push_back({-1, -1});
  for (int t = 0; t < annulus.triangle_count(); ++t) {
    annulus.triangle_input.push_back(t);
    annulus.triangle_bary.push_back({Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()});
  }
  {
    const HalfedgeMesh he = oriented_halfedges(s.mesh);
    std::vector<std::array<int, 2>> split;
    for (int h : same_rim_edges(he)) split.push_back({he.tail(h), he.head(h)});
    if (!split.empty()) annulus = split_edges(annulus, split);
  }
  PolygonMesh solve_mesh;
  solve_mesh.positions = annulus.positions;
  for (const auto& t : annulus.triangles) solve_mesh.add_face({t[0], t[1], t[2]});
  const HalfedgeMesh he = oriented_halfedges(solve_mesh);
  const std::unique_ptr<CentroidSystem> system = periodic_strip_system(he);
  std::vector<double> weights = symmetric_mean_value_weights(he, solve_mesh.positions);
  PeriodicMap map = periodic_strip_map(he, solve_mesh.positions, weights, system.get());
  double area = 0;
  for (int f = 0; f < he.face_count(); ++f) area += signed_area(cover_triangle(he, map, f));
  // The sign of the area is the map's degree, the same for every choice of weights.
  const bool mirror = area < 0;
  if (mirror) mirror_strip_map(he, map), area = -area;
  // Tutte's theorem in the strip holds for any positive weights: re-weighting is safe.
  if (options.periodic_relax_rounds > 0 && periodic_map_valid(he, map)) {
    PeriodicRelaxOptions relax;
    relax.rounds = he.face_count() > kPeriodicRelaxMaxTriangles ? std::min(1, options.periodic_relax_rounds)
                                                                : options.periodic_relax_rounds;
    relax_periodic_map(
        he, solve_mesh.positions, kZeroAreaTolerance * diagonal * diagonal,
        [&](const std::vector<double>& w) {
          PeriodicMap m = periodic_strip_map(he, solve_mesh.positions, w, system.get());
          if (mirror) mirror_strip_map(he, m);
          return m;
        },
        relax, weights, map, cylinder_point);
  }
  // Valid by Tutte's theorem in the strip; should doubles fold a face, repair it first.
  for (int f = 0; f < he.face_count(); ++f) b.repaired += !(signed_area(cover_triangle(he, map, f)) > 0);
  if (b.repaired > 0) repair_periodic_map(he, solve_mesh.positions, map, false);
  area = 0;
  for (int f = 0; f < he.face_count(); ++f) area += signed_area(cover_triangle(he, map, f));
  for (int f = 0; f < he.face_count(); ++f)
    if (!(signed_area(cover_triangle(he, map, f)) > 0)) ++b.flipped;
  // Outputs on the input triangles: the corners' nearest copies in the cover.
  b.vertex.resize(s.mesh.vertex_count());
  for (int v = 0; v < s.mesh.vertex_count(); ++v) {
    b.vertex[v] = cylinder_point(map.position[v]);
  }
  for (int f = 0; f < s.mesh.face_count(); ++f) {
    std::array<Eigen::Vector3d, 3> c;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d& p = map.position[s.mesh.corner_vertex[3 * f + k]];
      c[k] = {p.x(), p.y(), 0};
      if (k > 0) c[k].x() -= std::round(c[k].x() - c[0].x());
    }
    b.corners.push_back(c);
  }
  assign_periodic_charts(atlas, false, b);
  b.valid = b.flipped == 0 && std::abs(area - 1) < 1e-9;
  if (!b.valid)
    b.failure = std::to_string(b.flipped) + " faces not positive in the cylinder's cover, area " + std::to_string(area);
  return b;
}

}  // namespace manifold_uv::detail
