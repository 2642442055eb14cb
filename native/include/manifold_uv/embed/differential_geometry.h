#pragma once
/// \file Differential geometry of §7.1 from a surface jet in any chart: normal, fundamental
/// forms, curvatures, principal directions, area element.
#include <Eigen/Core>

#include "manifold_uv/atlas/atlas.h"

namespace manifold_uv {

struct SurfacePoint {
  Eigen::Vector3d position, normal;
  /// K = k1 k2 and H = (k1 + k2) / 2, principal curvatures k1 ≥ k2 with the sign that makes
  /// a sphere with outward normals positive (k = eigenvalues of I⁻¹ (−II)).
  double gaussian = 0, mean = 0, k1 = 0, k2 = 0;
  /// Unit principal directions of k1 and k2 (orthogonal, d1 × d2 = normal).
  Eigen::Vector3d d1, d2;
  /// √det I in the evaluating chart's (s, t): depends on the chart, unlike the rest.
  double area_element = 0;
};

/// From E and its derivatives in one chart. orientation = +1 when E_s × E_t follows the mesh's
/// winding, −1 when it opposes it (the normal is flipped accordingly). A degenerate jet
/// (E_s ∥ E_t) gives NaN fields.
SurfacePoint surface_point(const ChartJet<3>& E, int orientation);

}  // namespace manifold_uv
