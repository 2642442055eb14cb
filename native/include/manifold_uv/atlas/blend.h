#pragma once
/// \file Blend functions of §6: the proto-blends of an atlas normalised into a partition of
/// unity on the manifold, with derivatives in the coordinates of any chart holding the point.
#include <vector>

#include "manifold_uv/atlas/atlas.h"

namespace manifold_uv {

/// B_k at P for every chart k (0 where chart k does not hold P); they sum to 1.
std::vector<double> blend(const Atlas& atlas, const Eigen::Vector3d& P);

/// B_k ∘ α_c⁻¹ and its first and second derivatives with respect to chart c's (s, t), for
/// every chart k (zero jets where chart k does not hold the point).
std::vector<ChartJet<1>> blend_in_chart(const Atlas& atlas, int c, const Eigen::Vector2d& st);

}  // namespace manifold_uv
