#pragma once
// Shared by the grow-disk, path and repair tests: generated meshes as plain triangle lists.
#include <array>
#include <vector>

#include "generated_meshes.h"
#include "manifold_uv/map/repair.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv::testing {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> triangles;
  HalfedgeMesh halfedges() const {
    return triangle_halfedges(triangles, static_cast<int>(positions.size()));
  }
};

/// The triangles of a generated polygon mesh, wound as its topology orients them.
inline TriangleMesh triangle_mesh(const PolygonMesh& input) {
  const Triangulation t = triangulate(input);
  PolygonMesh mesh;
  mesh.positions = input.positions;
  for (const auto& tri : t.triangles) mesh.add_face({tri[0], tri[1], tri[2]});
  const Topology topo = analyze(mesh);
  TriangleMesh out;
  out.positions = mesh.positions;
  for (int f = 0; f < mesh.face_count(); ++f) {
    std::array<int, 3> tri{mesh.corner_vertex[3 * f], mesh.corner_vertex[3 * f + 1],
                           mesh.corner_vertex[3 * f + 2]};
    if (topo.flipped[f]) std::swap(tri[1], tri[2]);
    out.triangles.push_back(tri);
  }
  return out;
}

}  // namespace manifold_uv::testing
