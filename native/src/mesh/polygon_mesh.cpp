#include "manifold_uv/mesh/polygon_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "manifold_uv/error.h"

namespace manifold_uv {

void PolygonMesh::add_face(const std::vector<int>& vertices) {
  corner_vertex.insert(corner_vertex.end(), vertices.begin(), vertices.end());
  face_start.push_back(static_cast<int>(corner_vertex.size()));
}

PolygonMesh PolygonMesh::from_loops(std::vector<Eigen::Vector3d> positions,
                                    std::vector<int> loop_vertices,
                                    const std::vector<int>& face_sizes) {
  PolygonMesh mesh;
  mesh.positions = std::move(positions);
  mesh.face_start.resize(face_sizes.size() + 1);
  mesh.face_start[0] = 0;
  long long total = 0;
  for (std::size_t f = 0; f < face_sizes.size(); ++f) {
    if (face_sizes[f] < 3)
      throw InputError("face " + std::to_string(f) + " has " + std::to_string(face_sizes[f]) +
                       " corners; a polygon needs at least 3");
    total += face_sizes[f];
    if (total > static_cast<long long>(loop_vertices.size())) break;
    mesh.face_start[f + 1] = static_cast<int>(total);
  }
  if (total != static_cast<long long>(loop_vertices.size()))
    throw InputError("face sizes add up to " + std::to_string(total) + " corners but " +
                     std::to_string(loop_vertices.size()) + " loop vertices were given");
  mesh.corner_vertex = std::move(loop_vertices);
  return mesh;
}

void validate(const PolygonMesh& mesh) {
  const int nv = mesh.vertex_count();
  const int nf = mesh.face_count();
  if (nf <= 0)
    throw InputError(nv > 0 ? "the mesh is empty: it has no faces, only " + std::to_string(nv) +
                                  " vertices (a point cloud?)"
                            : std::string("the mesh is empty: it has no faces"));

  std::vector<long long> small, out_of_range, repeated, not_finite;
  for (int f = 0; f < nf; ++f) {
    if (mesh.face_size(f) < 3) small.push_back(f);
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k) {
      const int v = mesh.corner_vertex[k];
      if (v < 0 || v >= nv) {
        out_of_range.push_back(f);
        break;
      }
    }
  }
  if (!small.empty())
    throw InputError(describe_offenders(small, "faces with fewer than 3 corners"));
  if (!out_of_range.empty()) {
    const int f = static_cast<int>(out_of_range.front());
    int bad = 0;
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k)
      if (mesh.corner_vertex[k] < 0 || mesh.corner_vertex[k] >= nv) bad = mesh.corner_vertex[k];
    throw InputError(describe_offenders(out_of_range, "faces with vertex indices out of range") +
                     ": face " + std::to_string(f) + " uses vertex " + std::to_string(bad) +
                     ", expected 0 <= index < " + std::to_string(nv));
  }
  std::vector<int> seen(nv, -1);
  for (int f = 0; f < nf; ++f) {
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k) {
      const int v = mesh.corner_vertex[k];
      if (seen[v] == f) {
        repeated.push_back(f);
        break;
      }
      seen[v] = f;
    }
  }
  if (!repeated.empty()) {
    const int f = static_cast<int>(repeated.front());
    int twice = -1;
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1] && twice < 0; ++k)
      for (int l = mesh.face_start[f]; l < k; ++l)
        if (mesh.corner_vertex[l] == mesh.corner_vertex[k]) twice = mesh.corner_vertex[k];
    throw InputError(describe_offenders(repeated, "faces that repeat a vertex index") + ": face " +
                     std::to_string(f) + " uses vertex " + std::to_string(twice) + " twice");
  }
  for (int v = 0; v < nv; ++v)
    if (!mesh.positions[v].allFinite()) not_finite.push_back(v);
  if (!not_finite.empty())
    throw InputError(describe_offenders(not_finite, "vertices with NaN or infinite coordinates"));
}

double bounding_diagonal(const PolygonMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (int v : mesh.corner_vertex) box.extend(mesh.positions[v]);
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

}  // namespace manifold_uv
