#pragma once
/// \file Components too coarse for their atlas's charts (faces in no single chart, mesh points
/// outside every chart holding their triangle, or a map of a few faces that does not verify)
/// are embedded through a midpoint refinement (mesh_refinement.h): 1, 2, … levels until the
/// refined copy maps, fits and evaluates, and then reported in the input's terms.
#include "manifold_uv/embed/component_embedding.h"

namespace manifold_uv {

/// A refined embedding is kept only if it passes within this fraction of the bounding
/// diagonal of every input vertex and of the refined flat triangles (4 points each), or no
/// farther from them than the input's own OpenSubdiv limit surface does
/// (LimitSurface::mesh_distance over the component's faces): smooth surfaces through the
/// corners of CGAL's cubes cut them by up to 0.05; a tetrahedron is too coarse for any smooth
/// surface to stay near both its corners and its faces (its Loop limit lies 0.38 of the
/// diagonal inside its vertices; the fits 0.09 to 0.11 away from them); one fitted to a
/// distorted map misses by a diagonal (oblong.off before its uneven-chart fit).
constexpr double kRefinedVertexErrorMax = 0.1;

/// A refined copy's data are sparse and flat (a few corners holding large flat faces), and the
/// default fit's 1e-5 thin-plate weight lets it swing between them: where that fit misses,
/// spline fits with these thin-plate weights and at least kSparseSamplesPerCell samples per
/// cell are tried, each over all levels, before the next. Measured on the refined tetrahedra,
/// beam and horizons-domain: at 1e-5 the surface leaves the flat faces by 0.21 to 1.6
/// diagonals, at 1e-2 by 0.04 to 0.27, at 1e-1 by 0.05 to 0.14 (but cuts a tetrahedron's
/// corners, missing a vertex by 0.115).
constexpr double kSparseSmoothness[] = {1e-2, 2e-2, 5e-2, 1e-1};
constexpr double kSparseSamplesPerCell = 10;
/// After them, where nothing passed nor came within the limit surface's distance, the
/// caller's fit with its uneven-chart grid (fit_embedding) over all levels: mpi.off (52
/// polygons of up to 10 sides, ear-clipped into needles) misses by 0.27 with the others and
/// by 0.020 with it, at one level.

/// How far the fitted component e strays from its mesh, relative to `diagonal`: the larger of
/// its vertex_error_max and of the distance from its input triangles (#T of them) to the
/// surface at their centroids and at (0.6, 0.2, 0.2) and its turns (the probes of the refined
/// fits' face check). Infinity where a probe lies in no chart. Cost: 4 evaluations per
/// triangle.
double mesh_stray(const PolygonMesh& mesh, const ComponentEmbedding& e, double diagonal);

/// An unrefined fit that strays from its mesh by more than kRefinedVertexErrorMax (a coarse
/// component's spline swinging between its few vertices, where cells between them hold no
/// data: corner_tris_with_hole.off's surface left its faces by 3 diagonals) is fitted again
/// through the refinement (embed_refined), whose midpoints hold those cells, and the refined
/// fit replaces it where it strays less. Only components of at most
/// refine_max_triangles / 4 triangles, which can be refined at all, are checked.
ComponentEmbedding embed_unstrayed(const PolygonMesh& mesh, ComponentEmbedding fitted,
                                   const EmbedOptions& options);

/// The unrefined attempt `unrefined` (its map is the input's, its failure why it has no
/// surface) embedded again through a refinement of at most options.refine_max_levels levels
/// and options.refine_max_triangles refined triangles. On success: map is the induced map
/// (mesh_refinement.h induced_map), `refinement` is set, vertex errors are measured at the
/// input vertices (at most kRefinedVertexErrorMax or the limit surface's distance from the mesh)
/// and the area over the refined triangles.
/// Otherwise `unrefined` comes back with a failure naming a triangle without a chart where there is
/// one, what refinement was tried, and what the user can do. Cost: per level one map and one fit of
/// #T·4^level triangles.
ComponentEmbedding embed_refined(const PolygonMesh& mesh, ComponentEmbedding unrefined,
                                 const EmbedOptions& options);

}  // namespace manifold_uv
