#pragma once
/// \file Shortest paths of §5.4 ("we may mark a subset of the vertices as not accessible"):
/// Dijkstra along mesh edges, weighted by their lengths in space, never entering a blocked
/// vertex. Ties are broken by vertex index, so the result does not depend on heap order.
#include <Eigen/Core>
#include <vector>

#include "manifold_uv/mesh/halfedge_mesh.h"

namespace manifold_uv {

struct VertexDistances {
  /// #V distance from the nearest source along edges (infinity where unreachable or blocked).
  std::vector<double> distance;
  /// #V the vertex before each on a shortest path (-1 for a source or an unreached vertex).
  std::vector<int> previous;
};

/// Distances from every source vertex. positions  #V by 3 (one per mesh vertex); blocked: #V
/// flags (empty for none), a blocked vertex is never entered, and a blocked source is an
/// InputError, as are indices out of range or sizes that do not match. max_settled > 0 stops
/// the search once that many vertices are settled (the nearest ones; the rest stay at
/// infinity), for searches that only need a neighbourhood. Cost O(#H log #V), or
/// O(k log k) for a neighbourhood of k vertices.
VertexDistances vertex_distances(const HalfedgeMesh& mesh,
                                 const std::vector<Eigen::Vector3d>& positions,
                                 const std::vector<int>& sources,
                                 const std::vector<char>& blocked = {}, int max_settled = 0);

/// The vertices of a shortest path from `from` to `to` (both included, from first) avoiding
/// the blocked vertices; empty when every path is blocked. Throws InputError as
/// vertex_distances() does (from or to blocked included). Cost O(#H log #V).
std::vector<int> shortest_path(const HalfedgeMesh& mesh,
                               const std::vector<Eigen::Vector3d>& positions, int from, int to,
                               const std::vector<char>& blocked = {});

}  // namespace manifold_uv
