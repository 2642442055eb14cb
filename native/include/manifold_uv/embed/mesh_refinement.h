#pragma once
/// \file Coarse meshes embedded through a refined copy: a component whose triangles are too
/// large for the atlas's charts (a 12-triangle cube on the sphere: its faces lie in no single
/// chart, or their points leave every chart that holds the corners) is split by midpoints,
/// each triangle into 4^levels, and the refined copy is mapped and fitted instead. The
/// midpoints lie on the input's flat triangles, so the refined copy is the same polyhedron;
/// the smooth surface is then reported in the input's terms: mesh points (input triangle,
/// barycentric) go to the refined triangle holding them.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "manifold_uv/atlas/atlas.h"
#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/map/parameterization.h"
#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

/// Each input triangle t of a component split into 4^levels triangles; the split of
/// triangle [a, b, c] (a level) is [a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca].
struct MeshRefinement {
  int levels = 0;
  /// The refined component: #V_r positions (the component's input vertices first, in
  /// the order of the input map's vertex_ids, then the midpoints) and #T·4^levels triangles,
  /// sub-triangle j of input triangle t at index t·4^levels + j.
  PolygonMesh mesh;
  /// The refined mesh's map (vertex ids index mesh.positions).
  ComponentMap map;
  /// #T·4^levels: the row of map.triangles for each refined triangle (the map may reorder).
  std::vector<int> map_triangle;

  /// The refined map's triangle holding barycentric point `bary` of input triangle t, and
  /// the point's barycentric coordinates there (in map.triangles' corner order). O(levels).
  std::pair<int, Eigen::Vector3d> locate(int triangle, const Eigen::Vector3d& bary) const;
  /// The chart point of input triangle t at `bary`, through the refined map.
  MeshPointChart chart_point(const Atlas& atlas, int triangle, const Eigen::Vector3d& bary) const;
};

/// Splits the component's triangles (input vertex ids, #T) `levels` times. positions: the
/// input mesh's; vertex_ids: the component's input vertices (every triangle corner among
/// them). Throws InputError for a corner outside vertex_ids or levels < 1. Cost
/// O(#T·4^levels).
PolygonMesh refine_triangles(const std::vector<std::array<int, 3>>& triangles,
                             const std::vector<int>& vertex_ids,
                             const std::vector<Eigen::Vector3d>& positions, int levels);

/// Maps the refined copy of `map`'s component (`levels` splits) and checks that the refined
/// map is bijective and every refined triangle lies in a chart. Returns the refinement, or
/// nullopt with the reason in *failure. Cost: one parameterize() of #T·4^levels triangles.
std::optional<MeshRefinement> refine_component(const PolygonMesh& mesh, const ComponentMap& map,
                                               int levels, const MapOptions& options,
                                               std::string* failure);

/// The input component's map as the refined map sees it, for the report and for the loops
/// over input triangles: the input vertices' canonical points from the refined map, each
/// triangle's chart that of the refined triangle holding its centroid and its corners there
/// (NaN where that chart does not hold a corner), no per-chart corners and no inverse.
ComponentMap induced_map(const ComponentMap& input, const MeshRefinement& refinement,
                         const Atlas& atlas);

}  // namespace manifold_uv
