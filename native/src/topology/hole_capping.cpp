#include "manifold_uv/topology/hole_capping.h"

namespace manifold_uv {

CappedComponent cap_holes(const PolygonMesh& mesh, const Topology& topology, int component,
                          const Triangulation& triangulation) {
  const ComponentTopology& comp = topology.components[component];
  CappedComponent capped;
  for (std::size_t t = 0; t < triangulation.triangles.size(); ++t) {
    const int f = triangulation.triangle_face[t];
    if (topology.face_component[f] != component) continue;
    auto tri = triangulation.triangles[t];
    auto corners = triangulation.triangle_corner[t];
    if (topology.flipped[f]) {
      std::swap(tri[1], tri[2]);
      std::swap(corners[1], corners[2]);
    }
    capped.triangles.push_back(tri);
    capped.triangle_face.push_back(f);
    capped.triangle_corner.push_back(corners);
  }
  if (comp.holes_capped == 0) return capped;

  // Loops run the way their boundary halfedges do, so a fan (loop[i], loop[i+1], centre)
  // agrees with the faces beside it.
  for (int l = 0; l < comp.boundary_loops; ++l) {
    const std::vector<int>& loop = comp.loops[l];
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v : loop) centre += mesh.positions[v];
    const int c = mesh.vertex_count() + static_cast<int>(capped.virtual_positions.size());
    capped.virtual_positions.push_back(centre / static_cast<double>(loop.size()));
    capped.capped_loops.push_back(l);
    for (std::size_t i = 0; i < loop.size(); ++i) {
      capped.triangles.push_back({loop[i], loop[(i + 1) % loop.size()], c});
      capped.triangle_face.push_back(-1);
      capped.triangle_corner.push_back({-1, -1, -1});
    }
  }
  return capped;
}

std::vector<Eigen::Vector3d> capped_positions(const PolygonMesh& mesh, const CappedComponent& cap) {
  std::vector<Eigen::Vector3d> positions = mesh.positions;
  positions.insert(positions.end(), cap.virtual_positions.begin(), cap.virtual_positions.end());
  return positions;
}

}  // namespace manifold_uv
