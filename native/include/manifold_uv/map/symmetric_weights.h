#pragma once
/// \file Positive symmetric edge weights for maps that need symmetry (the periodic torus map):
/// Floater's mean-value weights (2003), averaged over the two ends of each edge.
#include <vector>

#include "manifold_uv/mesh/halfedge_mesh.h"

namespace manifold_uv {

/// #H weights, weight[h] == weight[twin(h)] > 0: (λ_ij + λ_ji)/2 with the mean-value
/// λ_ij = (tan(α/2) + tan(β/2)) / |p_j − p_i|, α and β the angles at i beside edge ij.
/// Degenerate edges and angles (zero lengths, zero areas) get a floor of 1e-8 of the largest
/// weight at their vertex, so every weight stays positive. Triangles only; O(#H).
std::vector<double> symmetric_mean_value_weights(const HalfedgeMesh& mesh,
                                                 const std::vector<Eigen::Vector3d>& positions);

}  // namespace manifold_uv
