#include "manifold_uv/mesh/halfedge_mesh.h"

#include "manifold_uv/mesh/edge_table.h"

namespace manifold_uv {

HalfedgeMesh::HalfedgeMesh(const PolygonMesh& mesh, const std::vector<char>& flip)
    : HalfedgeMesh(mesh, flip, build_edge_table(mesh)) {}

HalfedgeMesh::HalfedgeMesh(const PolygonMesh& mesh, const std::vector<char>& flip,
                           const EdgeTable& edges) {
  const int nl = mesh.corner_count(), nf = mesh.face_count();

  // Halfedge k leaves corner k. A flipped face runs its corners backwards, so its side
  // leaving corner k goes to the previous corner, and that side is the edge of the previous
  // corner in the table.
  next_.resize(nl);
  tail_.resize(nl);
  face_.resize(nl);
  corner_.resize(nl);
  face_halfedge_.resize(nf);
  std::vector<int> side_edge(nl);
  for (int f = 0; f < nf; ++f) {
    const int b = mesh.face_start[f], e = mesh.face_start[f + 1];
    face_halfedge_[f] = b;
    for (int k = b; k < e; ++k) {
      const int succ = k + 1 < e ? k + 1 : b, pred = k > b ? k - 1 : e - 1;
      next_[k] = flip[f] ? pred : succ;
      side_edge[k] = edges.corner_edge[flip[f] ? pred : k];
      tail_[k] = mesh.corner_vertex[k];
      face_[k] = f;
      corner_[k] = k;
    }
  }

  const int nv = mesh.vertex_count();
  twin_.assign(nl, -1);
  vertex_halfedge_.assign(nv, -1);
  // Pair the halfedges of each edge.
  std::vector<int> first(edges.edge_count(), -1);
  for (int k = 0; k < nl; ++k) {
    const int e = side_edge[k];
    if (first[e] < 0) {
      first[e] = k;
    } else {
      twin_[k] = first[e];
      twin_[first[e]] = k;
    }
    if (vertex_halfedge_[tail_[k]] < 0) vertex_halfedge_[tail_[k]] = k;
  }

  // One boundary halfedge per unpaired side, running the other way; on a manifold vertex
  // exactly one boundary halfedge leaves, which gives next() along the hole.
  std::vector<int> boundary_out(nv, -1);
  for (int k = 0; k < nl; ++k) {
    if (twin_[k] >= 0) continue;
    const int h = static_cast<int>(next_.size());
    next_.push_back(-1);
    twin_.push_back(k);
    twin_[k] = h;
    tail_.push_back(tail_[next_[k]]);
    face_.push_back(-1);
    corner_.push_back(-1);
    boundary_out[tail_[h]] = h;
    vertex_halfedge_[tail_[h]] = h;
  }
  for (int h = nl; h < halfedge_count(); ++h) next_[h] = boundary_out[tail_[twin_[h]]];
}

}  // namespace manifold_uv
