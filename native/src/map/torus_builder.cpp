#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>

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

Eigen::Vector3d canonical_point(const Eigen::Vector2d& p) { return torus_point(p.x(), p.y()); }

// Crowded maps start again from the mean-value weights with the caps' spokes (edges between
// two virtual faces) this much softer. On b9_mesh's component 0 the patient relax ends at
// area_max 3e9 from the plain weights and at 4e4 from these; stiffer spokes fold in doubles.
constexpr double kCapSpokeScale = 0.1;
// Faces in no chart: their cover edges longer than this get kStiffening times the weight,
// up to kChartFitRounds times (b9_mesh: 2 faces, 0 after 3 rounds).
constexpr double kLongCoverEdge = 0.25, kStiffening = 4;
constexpr int kChartFitRounds = 30;

// Corners, canonical points and charts of map, as build_torus reports them.
void fill_image(const LocalSurface& s, const HalfedgeMesh& he, const PeriodicMap& map,
                const Atlas& atlas, ComponentImage& b) {
  b.vertex.resize(s.mesh.vertex_count());
  for (int v = 0; v < s.mesh.vertex_count(); ++v) b.vertex[v] = canonical_point(map.position[v]);
  b.corners.clear();
  for (int f = 0; f < he.face_count(); ++f) {
    // The face's corners in its own order (face f of s.mesh starts at corner 3f).
    const auto cover = cover_triangle(he, map, f);
    const int first = he.face_halfedge(f) - s.mesh.face_start[f];
    std::array<Eigen::Vector3d, 3> corners;
    for (int k = 0; k < 3; ++k) corners[(first + k) % 3] = {cover[k].x(), cover[k].y(), 0};
    b.corners.push_back(corners);
  }
  assign_periodic_charts(atlas, true, b);
}

// Input faces (caps aside) that no chart holds.
std::vector<int> faces_in_no_chart(const LocalSurface& s, const HalfedgeMesh& he,
                                   const PeriodicMap& map, const Atlas& atlas) {
  ComponentImage b;
  fill_image(s, he, map, atlas, b);
  std::vector<int> faces;
  for (int f = 0; f < he.face_count(); ++f)
    if (s.capped.triangle_face[f] >= 0 && b.triangle_chart[f] < 0) faces.push_back(f);
  return faces;
}

// Stiffens the long cover edges of faces in no chart until every face has one (a round is
// kept while the map stays valid and the count does not grow). Any positive symmetric
// weights keep the bijection. Returns the count left.
int stiffen_faces_into_charts(const LocalSurface& s, const HalfedgeMesh& he, const Atlas& atlas,
                              const std::function<PeriodicMap(const std::vector<double>&)>& solve,
                              std::vector<double>& weights, PeriodicMap& map) {
  std::vector<int> missed = faces_in_no_chart(s, he, map, atlas);
  for (int round = 0; round < kChartFitRounds && !missed.empty(); ++round) {
    std::vector<double> trial = weights;
    for (int f : missed) {
      int h = he.face_halfedge(f);
      for (int k = 0; k < 3; ++k, h = he.next(h)) {
        const int e = std::min(h, he.twin(h));  // one value per edge keeps the symmetry
        const Eigen::Vector2d d =
            map.position[he.head(e)] + map.shift[e].cast<double>() - map.position[he.tail(e)];
        if (d.norm() > kLongCoverEdge) trial[e] = trial[he.twin(e)] = weights[e] * kStiffening;
      }
    }
    PeriodicMap next = solve(trial);
    if (!periodic_map_valid(he, next)) break;
    std::vector<int> left = faces_in_no_chart(s, he, next, atlas);
    if (left.size() > missed.size()) break;
    map = std::move(next);
    weights = std::move(trial);
    missed = std::move(left);
  }
  return static_cast<int>(missed.size());
}

// The crowded map's second chance: softer cap spokes, the patient relax measured on the
// input faces, then the chart fit. Replaces map where it has fewer faces in no chart, or as
// many and a lower area_max over the input faces.
void relax_crowded(const LocalSurface& s, const HalfedgeMesh& he, const Atlas& atlas,
                   double zero_area,
                   const std::function<PeriodicMap(const std::vector<double>&)>& solve,
                   PeriodicMap& map) {
  std::vector<char> input(he.face_count());
  for (int f = 0; f < he.face_count(); ++f) input[f] = s.capped.triangle_face[f] >= 0;
  std::vector<double> weights = symmetric_mean_value_weights(he, s.mesh.positions);
  for (int h = 0; h < he.halfedge_count(); ++h)
    if (!input[he.face(h)] && !input[he.face(he.twin(h))]) weights[h] *= kCapSpokeScale;
  PeriodicMap trial = solve(weights);
  if (!periodic_map_valid(he, trial)) return;
  relax_crowded_periodic_map(he, s.mesh.positions, zero_area, solve, CrowdedRelaxOptions(), input,
                             weights, trial, canonical_point);
  const int missed = stiffen_faces_into_charts(s, he, atlas, solve, weights, trial);
  const int missed_before = static_cast<int>(faces_in_no_chart(s, he, map, atlas).size());
  const auto area_max = [&](const PeriodicMap& m) {
    return periodic_distortion(he, s.mesh.positions, m, zero_area, input, canonical_point).area_max;
  };
  if (missed < missed_before || (missed == missed_before && area_max(trial) < area_max(map)))
    map = std::move(trial);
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
  const auto solve = [&](const std::vector<double>& w) {
    return periodic_harmonic_map(he, basis, w, system.get());
  };
  const double zero_area = kZeroAreaTolerance * diagonal * diagonal;
  // Any positive symmetric weights keep the guarantee, so the area re-weighting is safe.
  if (options.periodic_relax_rounds > 0 && periodic_map_valid(he, map)) {
    PeriodicRelaxOptions relax;
    const bool large = he.face_count() > kPeriodicRelaxMaxTriangles;
    relax.rounds =
        large ? std::min(1, options.periodic_relax_rounds) : options.periodic_relax_rounds;
    const PeriodicRelaxStats stats = relax_periodic_map(he, s.mesh.positions, zero_area, solve,
                                                        relax, weights, map, canonical_point);
    if (!large && stats.after.area_max > kCrowdedAreaMax)
      relax_crowded(s, he, atlas, zero_area, solve, map);
  }
  // Valid by Gortler-Gotsman-Thurston; should doubles fold a face, repair it before checking.
  for (int f = 0; f < he.face_count(); ++f)
    b.repaired += !(signed_area(cover_triangle(he, map, f)) > 0);
  if (b.repaired > 0) repair_periodic_map(he, s.mesh.positions, map, true);
  b.loops_length = basis.total_length / diagonal;
  fill_image(s, he, map, atlas, b);
  double area = 0;
  for (int f = 0; f < he.face_count(); ++f) {
    const double a = signed_area(cover_triangle(he, map, f));
    if (!(a > 0)) ++b.flipped;
    area += a;
  }
  b.valid = b.flipped == 0 && std::abs(area - 1) < 1e-9;
  if (!b.valid)
    b.failure = std::to_string(b.flipped) + " faces not positive in the torus's cover, area " +
                std::to_string(area);
  return b;
}

}  // namespace manifold_uv::detail
