#include "manifold_uv/embed/coarse_embedding.h"

#include <chrono>
#include <cmath>

#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/embed/mesh_refinement.h"
#include "manifold_uv/embed/surface_area.h"
#include "manifold_uv/error.h"

namespace manifold_uv {

ComponentEmbedding embed_refined(const PolygonMesh& mesh, ComponentEmbedding unrefined,
                                 const EmbedOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const long long T = static_cast<long long>(unrefined.map.triangles.size());
  std::string last;
  int tried = 0;
  for (int levels = 1; levels <= options.refine_max_levels && T > 0; ++levels) {
    if ((T << (2 * levels)) > options.refine_max_triangles) break;
    tried = levels;
    std::optional<MeshRefinement> r;
    try {
      r = refine_component(mesh, unrefined.map, levels, options.map, &last);
    } catch (const InputError& error) {
      last = error.what();
    }
    if (!r) continue;
    auto refinement = std::make_shared<const MeshRefinement>(std::move(*r));
    ComponentEmbedding e;
    e.method = options.method;
    try {
      e.surface = fit_embedding(refinement->map, refinement->mesh.positions, options.method,
                                options.spline, options.rbf_centres);
      e.map = induced_map(unrefined.map, *refinement, e.surface->atlas());
      e.refinement = refinement;
      const double diagonal = bounding_diagonal(mesh);
      measure_vertex_error(mesh, diagonal, e);
      e.area = surface_area(*e.surface, refinement->map);
      if (!std::isfinite(e.area) || !std::isfinite(e.vertex_error_max))
        throw InputError("the refined surface is not finite");
      // A refinement only helps when the fit follows the mesh: a surface that misses the
      // input's own vertices is not reported as one.
      if (e.vertex_error_max > kRefinedVertexErrorMax)
        throw InputError("the surface fitted to the refined copy misses the input's vertices by " +
                         std::to_string(e.vertex_error_max) + " of the bounding diagonal");
      // Nor one that leaves the polyhedron between the vertices: the refined triangles'
      // centroids and a point near each corner, against the flat triangles.
      double gap = 0;
      const Eigen::Vector3d probes[4] = {
          {1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.2, 0.2}, {0.2, 0.6, 0.2}, {0.2, 0.2, 0.6}};
      const ComponentMap& rm = refinement->map;
      for (std::size_t t = 0; t < rm.triangles.size(); ++t)
        for (const Eigen::Vector3d& b : probes) {
          Eigen::Vector3d flat = Eigen::Vector3d::Zero();
          for (int k = 0; k < 3; ++k) flat += b[k] * refinement->mesh.positions[rm.triangles[t][k]];
          const MeshPointChart q = mesh_point_chart(e.surface->atlas(), rm, static_cast<int>(t), b);
          gap = std::max(gap, (e.surface->point(q.chart, q.st).position - flat).norm() / diagonal);
        }
      if (gap > kRefinedVertexErrorMax)
        throw InputError("the surface fitted to the refined copy leaves the mesh by " +
                         std::to_string(gap) + " of the bounding diagonal between its vertices");
    } catch (const InputError& error) {
      last = error.what();
      continue;
    }
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() +
                unrefined.seconds;
    return e;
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
