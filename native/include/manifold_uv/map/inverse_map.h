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

/// The n-holed torus (genus >= 2): corners #T per triangle one connected copy in the Poincaré
/// disk (x, y, 0); anchors, optional (empty, or #T by 3), the canonical point of each corner's
/// vertex, in the central polygon. A query point is taken to the central polygon; each
/// triangle is binned (in the Klein model, where the triangles are straight) as given and as
/// moved by the deck transformations that bring its corners and its centroid into the central
/// polygon, so triangles across the seams are found, and in each moved copy a corner brought
/// onto its anchor is the anchor exactly, so a vertex's own canonical point lies on that
/// corner. The barycentric coordinates are those of the Klein image of the triangle's own
/// copy, evaluated in a frame centred on the corner nearest the point, which keeps their
/// relative precision on triangles crowded to sides of 1e-9. InputError for anchors of another
/// length. O(#T) to build.
std::shared_ptr<const InverseMap> make_hyperbolic_inverse_map(
    int genus, const std::vector<std::array<Eigen::Vector3d, 3>>& corners,
    const std::vector<std::array<Eigen::Vector3d, 3>>& anchors = {});

}  // namespace manifold_uv
