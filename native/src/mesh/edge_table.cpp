#include "manifold_uv/mesh/edge_table.h"

#include <algorithm>

namespace manifold_uv {

EdgeTable build_edge_table(const PolygonMesh& mesh) {
  const int nv = mesh.vertex_count(), nf = mesh.face_count(), nl = mesh.corner_count();
  EdgeTable table;
  table.corner_face.resize(nl);
  for (int f = 0; f < nf; ++f)
    std::fill(table.corner_face.begin() + mesh.face_start[f],
              table.corner_face.begin() + mesh.face_start[f + 1], f);

  // Bucket every side under its smaller vertex (counting sort, so buckets keep corner order).
  // bucket_start is first used as a running end and shifted back after filling.
  std::vector<int> bucket_start(nv + 1, 0), bucket(nl);
  for (int k = 0; k < nl; ++k) {
    const int a = mesh.corner_vertex[k], b = mesh.corner_vertex[table.next_corner(mesh, k)];
    ++bucket_start[std::min(a, b) + 1];
  }
  for (int v = 0; v < nv; ++v) bucket_start[v + 1] += bucket_start[v];
  for (int k = 0; k < nl; ++k) {
    const int a = mesh.corner_vertex[k], b = mesh.corner_vertex[table.next_corner(mesh, k)];
    bucket[bucket_start[std::min(a, b)]++] = k;
  }
  for (int v = nv; v > 0; --v) bucket_start[v] = bucket_start[v - 1];
  bucket_start[0] = 0;

  // Within a bucket, sides with the same larger vertex are one edge; `owner` marks which
  // bucket last claimed a vertex so no clearing is needed between buckets.
  table.corner_edge.resize(nl);
  table.edge_vertices.reserve(nl / 2 + 1);
  table.edge_corners.reserve(nl / 2 + 1);
  table.edge_use.reserve(nl / 2 + 1);
  std::vector<int> owner(nv, -1), owner_edge(nv, -1);
  for (int u = 0; u < nv; ++u) {
    for (int i = bucket_start[u]; i < bucket_start[u + 1]; ++i) {
      const int k = bucket[i];
      const int w = std::max(mesh.corner_vertex[k], mesh.corner_vertex[table.next_corner(mesh, k)]);
      int e;
      if (owner[w] == u) {
        e = owner_edge[w];
        if (table.edge_use[e] == 1) table.edge_corners[e][1] = k;
        ++table.edge_use[e];
      } else {
        e = table.edge_count();
        owner[w] = u;
        owner_edge[w] = e;
        table.edge_vertices.push_back({u, w});
        table.edge_corners.push_back({k, -1});
        table.edge_use.push_back(1);
      }
      table.corner_edge[k] = e;
    }
  }
  return table;
}

}  // namespace manifold_uv
