#pragma once
/// \file A system of 2g loops through one base vertex that generates the first homology of a
/// closed orientable surface, and the dual integer cocycles. Tree–cotree (Eppstein 2003) with
/// the greedy choice of Erickson & Whittlesey (2005): the primal tree holds shortest paths
/// from the base vertex, the dual cotree is a maximum spanning tree under the length of the
/// loop each edge closes, so the 2g leftover edges close the shortest such system.
#include <vector>

#include "manifold_uv/mesh/halfedge_mesh.h"

namespace manifold_uv {

struct HomologyBasis {
  int base_vertex = -1;
  /// 2g loops; loop k is a closed walk of halfedges from the base vertex back to it: the tree
  /// path to one end of generator edge k, the edge, and the tree path back.
  std::vector<std::vector<int>> loops;
  /// 2g generator halfedges (the edge each loop crosses out of the trees, as walked).
  std::vector<int> generators;
  /// cocycles[k][h]: integer 1-form on halfedges (cocycles[k][twin(h)] = -cocycles[k][h]),
  /// closed (sums to 0 around every face), with value 1 on loop k and 0 on the others.
  std::vector<std::vector<int>> cocycles;
  /// Sum of the loops' edge lengths.
  double total_length = 0;
};

/// Loops and cocycles of a closed, consistently oriented surface. positions: #V by 3 (every
/// vertex of the mesh, virtual cap vertices included). base_vertex < 0 chooses the vertex
/// nearest the centroid. Cost O(E log E + g·E) time, O(g·E) memory for the 2g cocycles.
HomologyBasis homology_basis(const HalfedgeMesh& mesh, const std::vector<Eigen::Vector3d>& positions,
                             int base_vertex = -1);

/// The same loops, generators and total_length as homology_basis, with `cocycles` left
/// empty: for callers that only draw the loops (canonical_schema's base search on a genus-133
/// surface would hold 266 cocycles of 870k halfedges, 0.9 GB). Cost O(E log E), O(E) memory.
HomologyBasis homology_loops(const HalfedgeMesh& mesh, const std::vector<Eigen::Vector3d>& positions,
                             int base_vertex = -1);

}  // namespace manifold_uv
