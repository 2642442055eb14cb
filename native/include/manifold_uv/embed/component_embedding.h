#pragma once
/// \file The embedding of a whole mesh (`manifold-uv embed`, core.embed): per component its
/// map (§5), chart embeddings fitted to the vertices (§6), the blended surface evaluated at
/// mesh points (triangle, barycentric) through the map, its area, its distance from the
/// vertices and its comparison with OpenSubdiv's limit surface.
#include <memory>
#include <optional>
#include <string>

#include "manifold_uv/embed/embedding.h"
#include "manifold_uv/embed/limit_surface.h"
#include "manifold_uv/embed/rbf_embedding.h"
#include "manifold_uv/embed/spline_embedding.h"
#include "manifold_uv/embed/total_curvature.h"
#include "manifold_uv/map/parameterization.h"

namespace manifold_uv {

enum class EmbedMethod { spline, rbf, rbf_exact };

/// "spline", "rbf", "rbf-exact".
std::string to_string(EmbedMethod method);
/// Inverse of to_string; throws InputError naming the accepted words.
EmbedMethod embed_method_from_string(const std::string& word);

struct EmbedOptions {
  EmbedMethod method = EmbedMethod::spline;
  MapOptions map;
  SplineOptions spline;
  /// Centres per chart of the reduced RBF (`rbf`).
  int rbf_centres = kRbfReducedCentres;
  /// Compare with OpenSubdiv's limit surface (the `opensubdiv` fields).
  bool compare_limit = true;
  /// Components without a surface are embedded again through a midpoint refinement of up to
  /// this many levels (coarse_embedding.h; 0: never) and this many refined triangles.
  int refine_max_levels = 3;
  int refine_max_triangles = 20000;
  /// Folded spline fits are refitted stiffer (embed_unfolded); off, embed() keeps the first
  /// fit as it is (to measure a fold, or where its cost does not pay).
  bool unfold = true;
};

struct MeshRefinement;

struct ComponentEmbedding {
  ComponentMap map;
  /// Null when the map is not bijective (`failure` says why).
  std::shared_ptr<const Embedding> surface;
  std::string failure;
  EmbedMethod method = EmbedMethod::spline;
  /// |E(v) − v| over the component's vertices, relative to the bounding diagonal.
  double vertex_error_max = 0, vertex_error_rms = 0;
  /// Total area of the smooth surface (quadrature over the triangles' manifold images).
  double area = 0;
  std::optional<LimitComparison> opensubdiv;
  /// Set by embed() for a closed component with a surface: ∫K dA over the triangles the
  /// surface was fitted to (the refined copy's for a coarse component), with a budget of 8
  /// quadrature cells per triangle (16384 in all on small meshes), about 35 to 300 surface
  /// evaluations per triangle.
  std::optional<GaussBonnet> gauss_bonnet;
  /// The spline's thin-plate weight where embed_unfolded replaced a folded fit with a stiffer
  /// one, 0 for the caller's own (EmbedOptions::spline.smoothness).
  double smoothness = 0;
  /// Wall seconds of the map (map.seconds), fit and measures together, and of the fit and
  /// measures alone (set by embed(): for a component embedded through a refined copy, every
  /// attempt and the refined copies' maps; the OpenSubdiv comparison is not part of it).
  double seconds = 0, fit_seconds = 0;
  /// Set when the component was too coarse for its charts and is embedded through a refined
  /// copy (coarse_embedding.h): map is then the induced map, and mesh points go through this.
  std::shared_ptr<const MeshRefinement> refinement;

  /// The surface at barycentric coordinates `bary` of the component's triangle t (an index
  /// into map.triangles), evaluated in map.triangle_chart[t]. Throws InputError for a triangle
  /// out of range, a triangle no chart holds, or a component without a surface.
  SurfacePoint evaluate(int triangle, const Eigen::Vector3d& bary) const;
  /// The same point's chart and chart coordinates.
  ChartPoint chart_point(int triangle, const Eigen::Vector3d& bary) const;
};

struct MeshEmbedding {
  std::vector<ComponentEmbedding> components;
  double seconds = 0;
};

/// Fits the chart embeddings of one mapped component. positions: the input mesh's #V
/// positions. Throws InputError for rbf-exact above kRbfExactMaxCentres vertices in a chart.
std::shared_ptr<const Embedding> fit_embedding(const ComponentMap& map,
                                               const std::vector<Eigen::Vector3d>& positions,
                                               EmbedMethod method, const SplineOptions& spline = {},
                                               int rbf_centres = kRbfReducedCentres);

/// Sets e.vertex_error_max and e.vertex_error_rms: |E(v) − v| / diagonal over the vertices of
/// e.map's triangles, each once, through the first triangle that has it (triangles without a
/// chart are skipped unless e.refinement evaluates them). Cost: one evaluation per vertex.
void measure_vertex_error(const PolygonMesh& mesh, double diagonal, ComponentEmbedding& e);

/// Embeds one mapped component of `mesh`: fit, vertex errors, area (no OpenSubdiv comparison,
/// which needs the whole mesh). A map that is not bijective gives no surface and its failure.
ComponentEmbedding embed_component(const PolygonMesh& mesh, ComponentMap map,
                                   const EmbedOptions& options);

/// The `opensubdiv` fields of one embedded component: its surface at every triangle's centroid
/// against the limit surface of the whole input mesh.
LimitComparison compare_component(const ComponentEmbedding& e, const LimitSurface& limit,
                                  double diagonal);

/// Whether e's Gauss–Bonnet check found a fold: a normal flip where the area element is below
/// kFoldAreaRatio of the median (total_curvature.h; the report's "immersion": false).
bool folds(const ComponentEmbedding& e);

/// A spline fit that folds is not a smooth surface (issue #6). Measured causes: on coarse
/// meshes with creases (CGAL's tetrahedra, cross_quad.off: 10 to 25 samples per chart) the
/// weakly smoothed least squares rings across the creases, its normal turning past π/2 from
/// the mesh's in every chart; on distorted maps of real meshes (elk, 3torus, anchor) the
/// packed and stretched regions of a chart do the same between their data. A stronger
/// thin-plate term rounds the creases instead: the component is embedded again (fit, refined
/// fallback, Gauss–Bonnet) with each of these smoothness weights above the caller's in turn,
/// and the first on which the theorem holds (gauss_bonnet_holds: no fold at all, the bound
/// resolved, ∫K dA within it of 2πχ) and that misses the vertices by at most
/// kUnfoldVertexErrorGrowth times the folded fit's vertex_error_max, or by the refined
/// fallback's kRefinedVertexErrorMax, is kept. The weight is not monotone in its effect
/// (tetrahedron.off holds at 1e-2 and folds again at 1e-1; reference_tetrahedron.off holds
/// at 3e-2 only; cross_quad.off is an immersion at 3e-2 with an unresolved bound and holds at
/// 1e-1), hence the ladder. Only sphere components of at most kUnfoldMaxTriangles triangles:
/// a coarse sphere's map is smoothed before the fit (sphere_map_smoothing.h), so what is left
/// to fold it is the ringing the weight damps; the other builders' maps keep their crowding,
/// which it does not (every weight of the ladder folds 3torus.off, refined: area ratios 3.7e-4
/// to 1.3e-3, 13 s of refits for nothing; mpi.off at 1e-3 and 1e-1: 9.7e-6 and 5.1e-6;
/// anchor.off at every weight, elk.off at 1e-4), and on a large component each step costs a
/// whole embedding (15 s on anchor.off).
constexpr double kUnfoldSmoothness[] = {1e-4, 1e-3, 1e-2, 3e-2, 1e-1};
constexpr double kUnfoldVertexErrorGrowth = 2;
constexpr int kUnfoldMaxTriangles = 128;

/// folded  embed's result for `map` (the map it was fitted on, before any refinement) when
/// folds(folded); returned unchanged when it does not fold, the method is not the spline, the
/// map is not a sphere's or larger than kUnfoldMaxTriangles, or no stiffer fit passes. Cost: up to
/// one embedding and Gauss–Bonnet check per weight.
ComponentEmbedding embed_unfolded(const PolygonMesh& mesh, const ComponentMap& map,
                                  ComponentEmbedding folded, const EmbedOptions& options);

/// Maps and embeds every component. Components whose map is not bijective carry no surface
/// and their `failure` (the CLI exits 3 for them).
MeshEmbedding embed(const PolygonMesh& mesh, const EmbedOptions& options = {});

}  // namespace manifold_uv
