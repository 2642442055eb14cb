#pragma once
/// \file Virtual caps over boundary loops: one virtual vertex per capped loop and a fan of
/// virtual triangles, so a holed surface maps onto a closed manifold. Virtual elements are
/// flagged and never reach an output.
#include <array>
#include <vector>

#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {

struct CappedComponent {
  /// Triangles of the component followed by the virtual cap triangles; vertex indices are
  /// input vertex indices, then vertex_count + k for the k-th virtual vertex.
  std::vector<std::array<int, 3>> triangles;
  /// Input polygon of each triangle, -1 for a virtual one.
  std::vector<int> triangle_face;
  /// Input corners (-1 at virtual corners).
  std::vector<std::array<int, 3>> triangle_corner;
  /// Positions of the virtual vertices (centroids of their loops).
  std::vector<Eigen::Vector3d> virtual_positions;
  /// Which of the component's loops were capped.
  std::vector<int> capped_loops;
};

/// The component's triangles (oriented as its topology says) with the loops chosen by the
/// capping rule capped.
CappedComponent cap_holes(const PolygonMesh& mesh, const Topology& topology, int component,
                          const Triangulation& triangulation);

/// The positions the capped triangles index: the mesh's, then the virtual vertices'
/// (#V + #virtual by 3). O(#V).
std::vector<Eigen::Vector3d> capped_positions(const PolygonMesh& mesh, const CappedComponent& cap);

}  // namespace manifold_uv
