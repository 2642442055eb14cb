#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "component_builders.h"
#include "manifold_uv/map/periodic_harmonic_map.h"
#include "manifold_uv/map/periodic_relax.h"
#include "manifold_uv/map/repair.h"
#include "manifold_uv/map/symmetric_weights.h"
#include "manifold_uv/topology/homology_basis.h"

namespace manifold_uv::detail {
namespace {

Eigen::Vector3d torus_point(double u, double v) {
  const double th = 2 * M_PI * u, ph = 2 * M_PI * v;
  return {(1.5 + std::cos(th)) * std::cos(ph), (1.5 + std::cos(th)) * std::sin(ph), std::sin(th)};
}

}  // namespace

// The torus without a cut: the periodic harmonic map over a tree-cotree homology basis.
ComponentImage build_torus(const LocalSurface& s, const Atlas& atlas, double diagonal,
                           const MapOptions& options) {
  ComponentImage b;
  const HalfedgeMesh he = oriented_halfedges(s.mesh);
  const HomologyBasis basis = homology_basis(he, s.mesh.positions);
  const std::unique_ptr<CentroidSystem> system = periodic_harmonic_system(he, basis);
  std::vector<double> weights = symmetric_mean_value_weights(he, s.mesh.positions);
  PeriodicMap map = periodic_harmonic_map(he, basis, weights, system.get());
  // Any positive symmetric weights keep the guarantee, so the area re-weighting is safe.
  if (options.periodic_relax_rounds > 0 && periodic_map_valid(he, map)) {
    PeriodicRelaxOptions relax;
    relax.rounds = he.face_count() > kPeriodicRelaxMaxTriangles ? std::min(1, options.periodic_relax_rounds)
                                                                : options.periodic_relax_rounds;
    relax_periodic_map(
        he, s.mesh.positions, kZeroAreaTolerance * diagonal * diagonal,
        [&](const std::vector<double>& w) { return periodic_harmonic_map(he, basis, w, system.get()); },
        relax, weights, map, [](const Eigen::Vector2d& p) { return torus_point(p.x(), p.y()); });
  }
  // Valid by Gortler-Gotsman-Thurston; should doubles fold a face, repair it before checking.
  for (int f = 0; f < he.face_count(); ++f) b.repaired += !(signed_area(cover_triangle(he, map, f)) > 0);
  if (b.repaired > 0) repair_periodic_map(he, s.mesh.positions, map, true);
  b.loops_length = basis.total_length / diagonal;
  b.vertex.resize(s.mesh.vertex_count());
  for (int v = 0; v < s.mesh.vertex_count(); ++v) b.vertex[v] = torus_point(map.position[v].x(), map.position[v].y());
  double area = 0;
  for (int f = 0; f < he.face_count(); ++f) {
    // The face's corners in its own order (face f of s.mesh starts at corner 3f).
    const auto cover = cover_triangle(he, map, f);
    const int first = he.face_halfedge(f) - s.mesh.face_start[f];
    std::array<Eigen::Vector3d, 3> corners;
    for (int k = 0; k < 3; ++k) corners[(first + k) % 3] = {cover[k].x(), cover[k].y(), 0};
    b.corners.push_back(corners);
    const double a = signed_area(cover);
    if (!(a > 0)) ++b.flipped;
    area += a;
  }
  assign_periodic_charts(atlas, true, b);
  b.valid = b.flipped == 0 && std::abs(area - 1) < 1e-9;
  if (!b.valid)
    b.failure = std::to_string(b.flipped) + " faces not positive in the torus's cover, area " + std::to_string(area);
  return b;
}

}  // namespace manifold_uv::detail
