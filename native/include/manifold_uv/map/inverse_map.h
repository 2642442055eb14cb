#pragma once
/// \file Inverting the map (§5.3): the triangle holding a canonical point and the point's
/// barycentric coordinates there. Plane and torus search their chart plane (the torus its
/// cover, with the point's translates), the sphere the Gnomonic triangles along the ray to
/// the point. A uniform grid over the triangles' boxes keeps a query O(1) on average.
#include <memory>

#include "manifold_uv/map/parameterization.h"

namespace manifold_uv {

/// corners: #T per triangle one connected copy of its corners: (u, v, 0) in the chart plane
/// (plane), in the universal cover (cylinder, torus), on the unit sphere (sphere). O(#T) to build.
std::shared_ptr<const InverseMap> make_inverse_map(ManifoldKind kind,
                                                   std::vector<std::array<Eigen::Vector3d, 3>> corners);

}  // namespace manifold_uv
