#pragma once
/// \file Undirected edges of indexed polygons, matched in O(#corners) by bucketing each
/// polygon side under its smaller vertex (no hashing, so the numbering is deterministic).
#include <array>
#include <vector>

#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

struct EdgeTable {
  /// #L face of each corner.
  std::vector<int> corner_face;
  /// #L edge of the polygon side leaving each corner (corner k to the next corner of its face).
  std::vector<int> corner_edge;
  /// #E the two end vertices of each edge, smaller first.
  std::vector<std::array<int, 2>> edge_vertices;
  /// #E the first two corners whose sides are this edge (-1 where there is none).
  std::vector<std::array<int, 2>> edge_corners;
  /// #E how many polygon sides use the edge (1 boundary, 2 interior, more: non-manifold).
  std::vector<int> edge_use;

  int edge_count() const { return static_cast<int>(edge_vertices.size()); }
  /// The corner after k in its face.
  int next_corner(const PolygonMesh& mesh, int k) const {
    return k + 1 < mesh.face_start[corner_face[k] + 1] ? k + 1 : mesh.face_start[corner_face[k]];
  }
};

/// Matches the sides of all polygons into undirected edges. Precondition: validate(mesh).
EdgeTable build_edge_table(const PolygonMesh& mesh);

}  // namespace manifold_uv
