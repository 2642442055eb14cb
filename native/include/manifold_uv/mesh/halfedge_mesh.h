#pragma once
/// \file Halfedge connectivity of an oriented manifold polygon mesh, kept apart from geometry.
/// Halfedge h < #L is input corner h's side (so results on halfedges go back to Blender
/// loops); halfedges from #L on are boundary halfedges (face -1), one per boundary edge.
#include <vector>

#include "manifold_uv/mesh/edge_table.h"
#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

class HalfedgeMesh {
 public:
  /// Builds from polygons, reversing those with flip[f] set. Preconditions (checked by
  /// topology analysis, which is how callers get here): manifold edges and vertices, faces
  /// consistently oriented once flipped. Cost O(#corners).
  HalfedgeMesh(const PolygonMesh& mesh, const std::vector<char>& flip);
  /// The same, reusing the mesh's edge table.
  HalfedgeMesh(const PolygonMesh& mesh, const std::vector<char>& flip, const EdgeTable& edges);

  int vertex_count() const { return static_cast<int>(vertex_halfedge_.size()); }
  int face_count() const { return static_cast<int>(face_halfedge_.size()); }
  int halfedge_count() const { return static_cast<int>(next_.size()); }

  int next(int h) const { return next_[h]; }
  int twin(int h) const { return twin_[h]; }
  /// The vertex h leaves from.
  int tail(int h) const { return tail_[h]; }
  int head(int h) const { return tail_[next_[h]]; }
  /// -1 for a boundary halfedge.
  int face(int h) const { return face_[h]; }
  /// Input corner of tail(h) in face(h); -1 for a boundary halfedge.
  int corner(int h) const { return corner_[h]; }
  bool is_boundary(int h) const { return face_[h] < 0; }

  /// An outgoing halfedge of v, the boundary one if v is on the boundary; -1 if unreferenced.
  int vertex_halfedge(int v) const { return vertex_halfedge_[v]; }
  int face_halfedge(int f) const { return face_halfedge_[f]; }

  /// The outgoing halfedge of tail(h) in the face across h: one step around tail(h),
  /// clockwise for counter-clockwise faces.
  int rotate(int h) const { return next_[twin_[h]]; }

  /// The halfedge from a to b, -1 where they share no edge. O(valence of a).
  int find_halfedge(int a, int b) const {
    const int h0 = vertex_halfedge_[a];
    if (h0 < 0) return -1;
    int h = h0;
    do {
      if (head(h) == b) return h;
      h = rotate(h);
    } while (h != h0);
    return -1;
  }

 private:
  std::vector<int> next_, twin_, tail_, face_, corner_;
  std::vector<int> vertex_halfedge_, face_halfedge_;
};

}  // namespace manifold_uv
