#include "manifold_uv/embed/component_embedding.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "manifold_uv/embed/coarse_embedding.h"
#include "manifold_uv/embed/corner_charts.h"
#include "manifold_uv/embed/flat_points.h"
#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/embed/mesh_refinement.h"
#include "manifold_uv/embed/rbf_embedding.h"
#include "manifold_uv/embed/sphere_map_smoothing.h"
#include "manifold_uv/embed/surface_area.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// +1 when the triangles keep the mesh's winding in their charts' (s, t), −1 when the charts
// reverse it (the atlas's charts all share one orientation; the vote only guards against a
// few degenerate triangles).
int chart_orientation(const ComponentMap& map) {
  long long positive = 0, negative = 0;
  for (std::size_t t = 0; t < map.triangles.size(); ++t) {
    if (map.triangle_chart[t] < 0) continue;
    const auto& c = map.corner_st[t];
    const double area =
        (c[1] - c[0]).x() * (c[2] - c[0]).y() - (c[1] - c[0]).y() * (c[2] - c[0]).x();
    positive += area > 0;
    negative += area < 0;
  }
  return positive >= negative ? 1 : -1;
}

std::unique_ptr<ChartEmbedding> fit_chart(const ChartSamples& samples, EmbedMethod method,
                                          const SplineOptions& spline, int rbf_centres) {
  switch (method) {
    case EmbedMethod::spline:
      if (samples.st.empty()) return nullptr;
      return fit_spline(samples, spline);
    case EmbedMethod::rbf:
      if (samples.st.size() < 3) return nullptr;
      return fit_rbf_reduced(samples, rbf_centres);
    case EmbedMethod::rbf_exact:
      if (samples.st.size() < 3) return nullptr;
      return fit_rbf_exact(samples);
  }
  return nullptr;
}

// What the user can do about faces larger than a chart (a 12-triangle cube on the sphere).
std::string too_coarse(ManifoldKind kind) {
  return "; the mesh is too coarse for the " + to_string(kind) +
         " atlas's charts: subdivide it (split every triangle into four until no face spans more "
         "than a chart, once for a 12-triangle cube) and embed again";
}

}  // namespace

std::string to_string(EmbedMethod method) {
  switch (method) {
    case EmbedMethod::spline:
      return "spline";
    case EmbedMethod::rbf:
      return "rbf";
    case EmbedMethod::rbf_exact:
      return "rbf-exact";
  }
  return "unknown";
}

EmbedMethod embed_method_from_string(const std::string& word) {
  for (EmbedMethod m : {EmbedMethod::spline, EmbedMethod::rbf, EmbedMethod::rbf_exact})
    if (word == to_string(m)) return m;
  throw InputError("unknown embedding method \"" + word +
                   "\": expected one of spline, rbf, rbf-exact");
}

std::shared_ptr<const Embedding> fit_embedding(const ComponentMap& map,
                                               const std::vector<Eigen::Vector3d>& positions,
                                               EmbedMethod method, const SplineOptions& spline,
                                               int rbf_centres) {
  if (map.vertex_ids.size() != map.vertex_canonical.size())
    throw InputError("the component map has " + std::to_string(map.vertex_ids.size()) +
                     " vertex ids but " + std::to_string(map.vertex_canonical.size()) +
                     " canonical points");
  std::shared_ptr<const Atlas> atlas = make_atlas(map.manifold, map.genus);
  const int charts = atlas->chart_count();
  std::vector<ChartSamples> samples(charts);
  std::vector<std::vector<int>> sample_of(charts, std::vector<int>(positions.size(), -1));
  for (std::size_t i = 0; i < map.vertex_ids.size(); ++i) {
    const int v = map.vertex_ids[i];
    if (v < 0 || v >= static_cast<int>(positions.size()))
      throw InputError("vertex id " + std::to_string(v) + " of the component map is outside the " +
                       std::to_string(positions.size()) + " mesh positions");
    for (int c = 0; c < charts; ++c)
      if (const auto jet = atlas->canonical_to_chart(c, map.vertex_canonical[i])) {
        sample_of[c][v] = static_cast<int>(samples[c].st.size());
        samples[c].st.push_back(jet->value);
        samples[c].position.push_back(positions[v]);
      }
  }
  for (auto& s : samples) {
    s.spacing.assign(s.st.size(), INFINITY);
    s.area.assign(s.st.size(), 0.0);
  }
  // Each sample's shortest edge and its share of the triangles' areas in the chart: the
  // spline's local density.
  for (const auto& tri : map.triangles)
    for (int c = 0; c < charts; ++c) {
      int id[3];
      for (int k = 0; k < 3; ++k) id[k] = sample_of[c][tri[k]];
      for (int k = 0; k < 3; ++k) {
        const int a = id[k], b = id[(k + 1) % 3];
        if (a < 0 || b < 0) continue;
        const double d = (samples[c].st[a] - samples[c].st[b]).norm();
        samples[c].spacing[a] = std::min(samples[c].spacing[a], d);
        samples[c].spacing[b] = std::min(samples[c].spacing[b], d);
      }
      if (id[0] < 0 || id[1] < 0 || id[2] < 0) continue;
      samples[c].triangles.push_back({id[0], id[1], id[2]});
      const Eigen::Vector2d e1 = samples[c].st[id[1]] - samples[c].st[id[0]],
                            e2 = samples[c].st[id[2]] - samples[c].st[id[0]];
      const double third = std::abs(e1.x() * e2.y() - e1.y() * e2.x()) / 6;
      for (int k = 0; k < 3; ++k) samples[c].area[id[k]] += third;
    }
  // Uneven charts (flat_points.h) get a finer grid, flat points and refinement levels: real
  // meshes' maps pack some regions and stretch others, which a uniform grid of the spline's
  // own size can neither follow nor hold up between the vertices; on the even maps of
  // analytic and coarse meshes flat points and levels cost curvature.
  std::vector<ChartSpacing> spacing(charts);
  std::vector<int> intervals(charts, 0);
  std::vector<double> cell(charts, 0.0);
  for (int c = 0; c < charts; ++c) {
    spacing[c] = chart_spacing(samples[c]);
    if (method != EmbedMethod::spline || spline.intervals > 0 || !spline.uneven_grid) continue;
    intervals[c] = uneven_chart_intervals(samples[c], spacing[c], spline.samples_per_cell);
    if (intervals[c] > 0) {
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
      for (const Eigen::Vector2d& st : samples[c].st) lo = lo.cwiseMin(st), hi = hi.cwiseMax(st);
      cell[c] = (hi - lo).maxCoeff() / intervals[c];
    }
  }
  add_flat_points(*atlas, map, positions, sample_of, spacing, spline.flat_far, cell, samples);
  // The refinement's tolerance is relative to the component's size, as vertex_error_max is.
  // The flat points are all given: the spline's own (linear in the chart) stay off.
  SplineOptions options = spline;
  options.flat_far = INFINITY;
  if (options.reference_length <= 0) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (int v : map.vertex_ids) lo = lo.cwiseMin(positions[v]), hi = hi.cwiseMax(positions[v]);
    if (!map.vertex_ids.empty()) options.reference_length = (hi - lo).norm();
  }
  // One chart after another: CHOLMOD's BLAS threads inside each fit, and no two fits sharing
  // the BLAS at once, whose thread split would then depend on timing and change the rounding.
  std::vector<std::unique_ptr<ChartEmbedding>> fitted(charts);
  for (int c = 0; c < charts; ++c) {
    SplineOptions chart_options = options;
    if (!is_uneven(spacing[c])) chart_options.tolerance = 0;
    if (intervals[c] > 0) chart_options.intervals = intervals[c];
    fitted[c] = fit_chart(samples[c], method, chart_options, rbf_centres);
  }
  // The square is singular at corners where the disk's boundary is smooth: corner charts there.
  if (method == EmbedMethod::spline && atlas->kind() == ManifoldKind::plane && fitted[0])
    fitted[0] =
        fit_corner_charts(std::move(fitted[0]), samples[0], corner_powers(map, positions), spline);
  return std::make_shared<Embedding>(atlas, std::move(fitted), chart_orientation(map));
}

ChartPoint ComponentEmbedding::chart_point(int triangle, const Eigen::Vector3d& bary) const {
  if (!surface) throw InputError("the component has no smooth surface: " + failure);
  const MeshPointChart p = refinement ? refinement->chart_point(surface->atlas(), triangle, bary)
                                      : mesh_point_chart(surface->atlas(), map, triangle, bary);
  return {p.chart, p.st};
}

SurfacePoint ComponentEmbedding::evaluate(int triangle, const Eigen::Vector3d& bary) const {
  const ChartPoint p = chart_point(triangle, bary);
  return surface->point(p.chart, p.st);
}

// The report's budget: 8 cells per triangle, or 16384 in all on small meshes (the refined
// tetrahedra's 256 triangles need up to 64 each).
std::optional<GaussBonnet> gauss_bonnet(const ComponentEmbedding& e) {
  const std::optional<int> chi = closed_euler_characteristic(e.map);
  if (!e.surface || !chi) return std::nullopt;
  const ComponentMap& map = e.refinement ? e.refinement->map : e.map;
  TotalCurvatureOptions options;
  const std::size_t triangles = std::max<std::size_t>(map.triangles.size(), 1);
  options.max_cells_per_triangle = static_cast<int>(std::max<std::size_t>(8, 16384 / triangles));
  return GaussBonnet{*chi, total_curvature(*e.surface, map, options)};
}

void measure_vertex_error(const PolygonMesh& mesh, double diagonal, ComponentEmbedding& e) {
  std::vector<char> seen(mesh.vertex_count(), 0);
  double sum = 0;
  long long count = 0;
  e.vertex_error_max = 0;
  for (std::size_t t = 0; t < e.map.triangles.size(); ++t) {
    if (!e.refinement && e.map.triangle_chart[t] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      const int v = e.map.triangles[t][k];
      if (seen[v]) continue;
      seen[v] = 1;
      const Eigen::Vector3d p = e.evaluate(static_cast<int>(t), Eigen::Vector3d::Unit(k)).position;
      const double d = (p - mesh.positions[v]).norm() / diagonal;
      e.vertex_error_max = std::max(e.vertex_error_max, d);
      sum += d * d;
      ++count;
    }
  }
  e.vertex_error_rms = count ? std::sqrt(sum / count) : 0.0;
}

ComponentEmbedding embed_component(const PolygonMesh& mesh, ComponentMap map,
                                   const EmbedOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ComponentEmbedding e;
  e.method = options.method;
  e.map = std::move(map);
  if (!e.map.bijective) {
    e.failure = e.map.failure.empty() ? "the map is not bijective" : e.map.failure;
    return e;
  }
  if (e.map.faces_without_chart > 0) {
    e.failure = std::to_string(e.map.faces_without_chart) +
                " faces lie in no single chart: the smooth surface cannot be evaluated on them" +
                too_coarse(e.map.manifold);
    return e;
  }
  e.surface =
      fit_embedding(e.map, mesh.positions, options.method, options.spline, options.rbf_centres);
  // A mesh of a few huge triangles can have triangles whose image leaves every chart that
  // holds their corners (a 12-triangle cube on the sphere): the component is then reported
  // without a surface, like an unverified map.
  try {
    const double diagonal = bounding_diagonal(mesh);
    measure_vertex_error(mesh, diagonal, e);
    e.area = surface_area(*e.surface, e.map);
  } catch (const InputError& error) {
    e.surface = nullptr;
    e.failure = error.what() + too_coarse(e.map.manifold);
  }
  e.fit_seconds = seconds_since(start);
  e.seconds = e.fit_seconds + e.map.seconds;
  return e;
}

LimitComparison compare_component(const ComponentEmbedding& e, const LimitSurface& limit,
                                  double diagonal) {
  std::vector<Eigen::Vector3d> samples;
  std::vector<double> gaussian;
  const Eigen::Vector3d centroid = Eigen::Vector3d::Constant(1.0 / 3);
  for (std::size_t t = 0; t < e.map.triangles.size(); ++t) {
    if (e.map.triangle_chart[t] < 0) continue;
    const SurfacePoint p = e.evaluate(static_cast<int>(t), centroid);
    if (!std::isfinite(p.gaussian) || !p.position.allFinite()) continue;
    samples.push_back(p.position);
    gaussian.push_back(p.gaussian);
  }
  return compare_with_limit(limit, diagonal, samples, gaussian);
}

namespace {

// One mapped component through the fit, the refined fallback and the Gauss–Bonnet check.
ComponentEmbedding embed_checked(const PolygonMesh& mesh, ComponentMap map,
                                 const EmbedOptions& options) {
  ComponentEmbedding e = embed_component(mesh, std::move(map), options);
  if (!e.surface && options.refine_max_levels > 0) e = embed_refined(mesh, std::move(e), options);
  // Some points of a coarse component's triangles may leave its charts between the points
  // checked: a refinement then replaces the surface where one succeeds.
  if (e.surface && !e.refinement && options.refine_max_levels > 0) {
    std::string gap = chart_coverage_gap(e.surface->atlas(), e.map, 16);
    if (!gap.empty()) {
      ComponentEmbedding attempt = e;
      attempt.surface = nullptr;
      attempt.failure = std::move(gap);
      ComponentEmbedding refined = embed_refined(mesh, std::move(attempt), options);
      if (refined.surface) e = std::move(refined);
    }
  }
  e.gauss_bonnet = gauss_bonnet(e);
  return e;
}

}  // namespace

bool folds(const ComponentEmbedding& e) {
  return e.gauss_bonnet && e.gauss_bonnet->total.fold &&
         e.gauss_bonnet->total.fold->area_ratio < kFoldAreaRatio;
}

ComponentEmbedding embed_unfolded(const PolygonMesh& mesh, const ComponentMap& map,
                                  ComponentEmbedding folded, const EmbedOptions& options) {
  if (options.method != EmbedMethod::spline || !folds(folded) ||
      map.manifold != ManifoldKind::sphere ||
      map.triangles.size() > static_cast<std::size_t>(kUnfoldMaxTriangles))
    return folded;
  const double tolerated =
      std::max(kUnfoldVertexErrorGrowth * folded.vertex_error_max, kRefinedVertexErrorMax);
  for (const double smoothness : kUnfoldSmoothness) {
    if (!(smoothness > options.spline.smoothness)) continue;
    EmbedOptions stiffer = options;
    stiffer.spline.smoothness = smoothness;
    ComponentEmbedding e = embed_checked(mesh, map, stiffer);
    if (e.surface && e.gauss_bonnet && gauss_bonnet_holds(*e.gauss_bonnet) &&
        e.vertex_error_max <= tolerated) {
      e.smoothness = smoothness;
      return e;
    }
  }
  return folded;
}

MeshEmbedding embed(const PolygonMesh& mesh, const EmbedOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Parameterization p = parameterize(mesh, options.map);
  MeshEmbedding result;
  for (ComponentMap& map : p.components) {
    // A coarse sphere's map is smoothed for the fit (sphere_map_smoothing.h).
    if (options.method == EmbedMethod::spline && map.manifold == ManifoldKind::sphere &&
        map.vertex_ids.size() <= static_cast<std::size_t>(kSmoothSphereMaxVertices))
      if (std::optional<ComponentMap> smooth = smooth_sphere_map(mesh, map))
        map = std::move(*smooth);
    const auto fit_start = std::chrono::steady_clock::now();
    ComponentEmbedding e = embed_checked(mesh, map, options);
    if (options.unfold && folds(e)) e = embed_unfolded(mesh, map, std::move(e), options);
    // A fit that strays from its mesh goes through the refinement (coarse_embedding.h), unless
    // it is a fold's stiffer refit; the refined fit must not fold where this one did not.
    if (e.smoothness == 0) {
      ComponentEmbedding refined = embed_unstrayed(mesh, e, options);
      if (refined.surface != e.surface) {
        refined.gauss_bonnet = gauss_bonnet(refined);
        if (!folds(refined) || folds(e)) e = std::move(refined);
      }
    }
    // A refined copy's own map counts as part of its fit, and the whole holds the map and the
    // fit with its checks and refits.
    e.fit_seconds = seconds_since(fit_start);
    e.seconds = map.seconds + e.fit_seconds;
    result.components.push_back(std::move(e));
  }
  if (options.compare_limit) {
    const auto limit_start = std::chrono::steady_clock::now();
    const LimitSurface limit(mesh);
    const double diagonal = bounding_diagonal(mesh);
    const double share =
        seconds_since(limit_start) / std::max<std::size_t>(result.components.size(), 1);
    for (ComponentEmbedding& e : result.components) {
      if (!e.surface) continue;
      const auto component_start = std::chrono::steady_clock::now();
      e.opensubdiv = compare_component(e, limit, diagonal);
      e.opensubdiv->mesh_distance_max = limit.mesh_distance(e.map.triangle_face) / diagonal;
      e.seconds += share + seconds_since(component_start);
    }
  }
  result.seconds = seconds_since(start);
  return result;
}

}  // namespace manifold_uv
