#pragma once
/// \file Floater's (1997) shape-preserving weights, the convex combination each interior
/// vertex is of its neighbours in the projection of §5.4 ("Parametrization and smooth
/// approximation of surface triangulations", CAGD 14).
#include <vector>

#include "manifold_uv/map/disk_mesh.h"

namespace manifold_uv {

struct FloaterWeights {
  /// #V+1 offsets into neighbour/weight; a boundary vertex has an empty row.
  std::vector<int> start;
  /// Row v: the neighbours of interior vertex v (its ring, in order) ...
  std::vector<int> neighbour;
  /// ... and their weights: every one > 0, each row summing to 1.
  std::vector<double> weight;
  /// Interior vertices whose geodesic polar map degenerated (a zero-length edge, a zero
  /// angle, a zero-area polar triangle) and which got mean-value weights instead ...
  int mean_value_fallbacks = 0;
  /// ... or, where those degenerate too, uniform weights.
  int uniform_fallbacks = 0;

  int row_size(int v) const { return start[v + 1] - start[v]; }
};

/// Weights for every interior vertex of the disk: the star is flattened by the geodesic
/// polar map (lengths kept, angles scaled to sum to 2π), and the weights are the barycentric
/// coordinates of the centre in each polar triangle holding it, one per neighbour, averaged.
/// Computed once per mesh, cost O(#corners).
FloaterWeights floater_weights(const DiskMesh& disk, const VertexStars& stars);
/// The same, computing the stars.
FloaterWeights floater_weights(const DiskMesh& disk);

}  // namespace manifold_uv
