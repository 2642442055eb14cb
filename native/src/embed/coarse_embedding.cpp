#include "manifold_uv/embed/coarse_embedding.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/embed/mesh_refinement.h"
#include "manifold_uv/embed/surface_area.h"
#include "manifold_uv/error.h"

namespace manifold_uv {

namespace {

// The farthest the surface gets from the refined flat triangles (in the mesh's units), at
// their centroids and a point near each corner.
double refined_face_gap(const Embedding& surface, const MeshRefinement& refinement) {
  double gap = 0;
  const Eigen::Vector3d probes[4] = {
      {1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.2, 0.2}, {0.2, 0.6, 0.2}, {0.2, 0.2, 0.6}};
  const ComponentMap& rm = refinement.map;
  for (std::size_t t = 0; t < rm.triangles.size(); ++t)
    for (const Eigen::Vector3d& b : probes) {
      Eigen::Vector3d flat = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) flat += b[k] * refinement.mesh.positions[rm.triangles[t][k]];
      const MeshPointChart q = mesh_point_chart(surface.atlas(), rm, static_cast<int>(t), b);
      gap = std::max(gap, (surface.point(q.chart, q.st).position - flat).norm());
    }
  return gap;
}

// The fits tried on each refined copy: the caller's, then (splines only) stiffer ones for
// sparse data.
std::vector<SplineOptions> refined_fits(const EmbedOptions& options) {
  // A refined copy keeps the spline's own grid on uneven charts (SplineOptions::uneven_grid).
  SplineOptions spline = options.spline;
  spline.uneven_grid = false;
  std::vector<SplineOptions> fits = {spline};
  if (options.method != EmbedMethod::spline) return fits;
  for (const double smoothness : kSparseSmoothness) {
    SplineOptions sparse = spline;
    sparse.smoothness = std::max(spline.smoothness, smoothness);
    sparse.samples_per_cell = std::max(spline.samples_per_cell, kSparseSamplesPerCell);
    fits.push_back(sparse);
  }
  // Last, the caller's fit with its uneven-chart grid (fit_embedding): a distorted map of a
  // few polygons whose ear clipping leaves needles (mpi.off's 10-gons) packs some of the
  // refined copy's charts and stretches others, which the spline's own grid cannot follow.
  if (options.spline.uneven_grid) fits.push_back(options.spline);
  return fits;
}

}  // namespace

double mesh_stray(const PolygonMesh& mesh, const ComponentEmbedding& e, double diagonal) {
  if (!e.surface) return INFINITY;
  double gap = 0;
  const Eigen::Vector3d probes[4] = {
      {1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.2, 0.2}, {0.2, 0.6, 0.2}, {0.2, 0.2, 0.6}};
  for (std::size_t t = 0; t < e.map.triangles.size(); ++t) {
    const auto& tri = e.map.triangles[t];
    for (const Eigen::Vector3d& b : probes) {
      const Eigen::Vector3d flat = b[0] * mesh.positions[tri[0]] + b[1] * mesh.positions[tri[1]] +
                                   b[2] * mesh.positions[tri[2]];
      try {
        gap = std::max(gap, (e.evaluate(static_cast<int>(t), b).position - flat).norm());
      } catch (const InputError&) {
        return INFINITY;
      }
    }
  }
  return std::max(e.vertex_error_max, gap / diagonal);
}

ComponentEmbedding embed_unstrayed(const PolygonMesh& mesh, ComponentEmbedding fitted,
                                   const EmbedOptions& options) {
  const long long T = static_cast<long long>(fitted.map.triangles.size());
  if (!fitted.surface || fitted.refinement || options.refine_max_levels <= 0 || T == 0 ||
      4 * T > options.refine_max_triangles)
    return fitted;
  const double diagonal = bounding_diagonal(mesh);
  const double stray = mesh_stray(mesh, fitted, diagonal);
  if (!(stray > kRefinedVertexErrorMax)) return fitted;
  ComponentEmbedding attempt = fitted;
  attempt.surface = nullptr;
  attempt.failure =
      "the surface strays from the mesh by " + std::to_string(stray) + " of the bounding diagonal";
  // The fit stands as it is; a refined copy whose map cannot be solved (oblong-shuffled.off's
  // first level: multigrid's coarse matrix loses its positive diagonal) is a refinement that
  // did not help.
  try {
    ComponentEmbedding refined = embed_refined(mesh, std::move(attempt), options);
    if (refined.surface && mesh_stray(mesh, refined, diagonal) < stray) return refined;
  } catch (const std::runtime_error&) {
  }
  return fitted;
}

ComponentEmbedding embed_refined(const PolygonMesh& mesh, ComponentEmbedding unrefined,
                                 const EmbedOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const long long T = static_cast<long long>(unrefined.map.triangles.size());
  const double diagonal = bounding_diagonal(mesh);
  std::string last;
  int tried = 0;
  // Each level is mapped once, when first needed; its fits are tried from the caller's to the
  // stiffest, all levels with one fit before the next fit, so a mesh the caller's fit embeds
  // keeps it.
  int levels = 0;
  while (levels < options.refine_max_levels && T > 0 &&
         (T << (2 * (levels + 1))) <= options.refine_max_triangles)
    ++levels;
  std::vector<std::optional<std::shared_ptr<const MeshRefinement>>> refined(levels + 1);
  auto refinement_at = [&](int level) {
    if (!refined[level]) {
      tried = std::max(tried, level);
      std::optional<MeshRefinement> r;
      try {
        r = refine_component(mesh, unrefined.map, level, options.map, &last);
      } catch (const InputError& error) {
        last = error.what();
      }
      refined[level] = r ? std::make_shared<const MeshRefinement>(std::move(*r)) : nullptr;
    }
    return *refined[level];
  };
  // The peer for the fit's distance from the mesh: the input's own Loop or Catmull–Clark
  // limit surface over the component's faces (built only when a fit misses by more than
  // kRefinedVertexErrorMax).
  std::optional<double> limit_miss;
  const auto limit_distance = [&]() {
    if (!limit_miss) {
      std::vector<int> faces(unrefined.map.triangle_face.begin(),
                             unrefined.map.triangle_face.end());
      limit_miss = LimitSurface(mesh).mesh_distance(faces) / diagonal;
    }
    return *limit_miss;
  };
  std::optional<ComponentEmbedding> within_limit;
  for (const SplineOptions& spline : refined_fits(options))
    for (int level = 1; level <= levels; ++level) {
      // The uneven-grid fit comes after every fit the coarse meshes embed by and never
      // replaces one within the limit surface's distance, so their results stay as they were.
      if (spline.uneven_grid && within_limit) break;
      const std::shared_ptr<const MeshRefinement> refinement = refinement_at(level);
      if (!refinement) continue;
      ComponentEmbedding e;
      e.method = options.method;
      try {
        e.surface = fit_embedding(refinement->map, refinement->mesh.positions, options.method,
                                  spline, options.rbf_centres);
        // Every point of the refined triangles must lie in a chart holding its triangle, as
        // the unrefined fit's are checked (embed): 8 steps per refined edge.
        const std::string uncovered = chart_coverage_gap(e.surface->atlas(), refinement->map, 8);
        if (!uncovered.empty()) throw InputError(uncovered);
        e.map = induced_map(unrefined.map, *refinement, e.surface->atlas());
        e.refinement = refinement;
        measure_vertex_error(mesh, diagonal, e);
        e.area = surface_area(*e.surface, refinement->map);
        if (!std::isfinite(e.area) || !std::isfinite(e.vertex_error_max))
          throw InputError("the refined surface is not finite");
        // A refinement only helps when the fit follows the mesh: a surface that misses the
        // input's own vertices, or leaves its faces, by more than kRefinedVertexErrorMax and
        // more than OpenSubdiv's limit surface does is not reported as one.
        const double gap = refined_face_gap(*e.surface, *refinement) / diagonal;
        if (std::max(e.vertex_error_max, gap) > kRefinedVertexErrorMax &&
            std::max(e.vertex_error_max, gap) > limit_distance()) {
          const std::string peer = ", farther than " + std::to_string(kRefinedVertexErrorMax) +
                                   " and than OpenSubdiv's limit surface (" +
                                   std::to_string(limit_distance()) + ")";
          if (e.vertex_error_max >= gap)
            throw InputError(
                "the surface fitted to the refined copy misses the input's vertices by " +
                std::to_string(e.vertex_error_max) + " of the bounding diagonal" + peer);
          throw InputError("the surface fitted to the refined copy leaves the mesh by " +
                           std::to_string(gap) + " of the bounding diagonal between its vertices" +
                           peer);
        }
        // Within the limit surface's distance but not within kRefinedVertexErrorMax: kept
        // only if no fit at any level passes kRefinedVertexErrorMax (the first such, in the
        // same order), so meshes the fixed bound embeds keep their fit (beam.off's 2-level
        // fit within its limit's distance is wavier: its tessellation area 9% off).
        if (std::max(e.vertex_error_max, gap) > kRefinedVertexErrorMax) {
          if (!within_limit) within_limit = e;
          last = "the surface fitted to the refined copy leaves the mesh by " +
                 std::to_string(std::max(e.vertex_error_max, gap)) + " of the bounding diagonal";
          continue;
        }
      } catch (const InputError& error) {
        last = error.what();
        continue;
      }
      e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() +
                  unrefined.seconds;
      return e;
    }
  if (within_limit) {
    within_limit->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() +
        unrefined.seconds;
    return std::move(*within_limit);
  }
  std::string why = unrefined.failure;
  for (std::size_t t = 0; t < unrefined.map.triangle_chart.size(); ++t)
    if (unrefined.map.triangle_chart[t] < 0) {
      why += " (the first: triangle " + std::to_string(t) + ", face " +
             std::to_string(unrefined.map.triangle_face[t]) + ")";
      break;
    }
  if (tried > 0)
    why += "; refined up to " + std::to_string(1 << (2 * tried)) +
           " pieces per triangle it still fails (" + last + ")";
  else
    why += "; too many triangles (" + std::to_string(T) + ") to refine within " +
           std::to_string(options.refine_max_triangles);
  why += ": subdivide or remesh the mesh into smaller triangles and embed it again";
  unrefined.failure = why;
  return unrefined;
}

}  // namespace manifold_uv
