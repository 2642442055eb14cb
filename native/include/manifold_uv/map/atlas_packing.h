#pragma once
/// \file The packed atlas: the one UV set a game engine gets. Each face keeps the coordinates
/// of its partition chart; faces of one chart joined by an edge whose two ends agree in that
/// chart form an island; islands are scaled to one texel density (their 3D area over their
/// chart area) and shelf-packed into [0,1]² with a padding gap in texels.
#include <vector>

#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

struct PackOptions {
  /// Texture size in texels (square), for the padding.
  int texture_size = 1024;
  /// Gap between islands, and from the border, in texels.
  int padding = 4;
};

struct PackedAtlas {
  /// #L packed coordinates of every corner, in [0,1]².
  std::vector<Eigen::Vector2d> corner_uv;
  /// #F island of each face (islands numbered by their first face).
  std::vector<int> face_island;
  int islands = 0;
  /// Fraction of [0,1]² covered by the faces' packed images.
  double utilisation = 0;
};

/// The corners of polygon f laid flat, isometrically where the polygon is planar: projected
/// onto the plane of its Newell normal, first corner at the origin, first edge along +u, so the
/// result winds counter-clockwise. An island of its own for a polygon no chart holds whole.
/// Returns #corners of f points; all (0,0) for a polygon of zero area. Cost O(#corners).
std::vector<Eigen::Vector2d> lay_flat(const PolygonMesh& mesh, int f);

/// mesh: the input polygons (3D positions give each island's texel density). corner_uv: #L
/// coordinates of each corner in its face's chart. face_chart: #F which chart that is (faces
/// of different charts never share an island); -1 leaves a face out (its corners get (0,0)).
/// Deterministic; cost O(L log L) plus O(islands log islands) per packing trial.
PackedAtlas pack_atlas(const PolygonMesh& mesh, const std::vector<Eigen::Vector2d>& corner_uv,
                       const std::vector<int>& face_chart, const PackOptions& options = {});

}  // namespace manifold_uv
