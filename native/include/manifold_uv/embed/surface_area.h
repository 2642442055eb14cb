#pragma once
/// \file Total area of the embedded surface by quadrature over the manifold images of the mesh
/// triangles (triangle_point tiles the manifold exactly).
#include "manifold_uv/embed/embedding.h"
#include "manifold_uv/map/parameterization.h"

namespace manifold_uv {

/// Σ_T ∫_T |E_s × E_t| |det ∂(s,t)/∂(u,v)| du dv with a 7-point degree-5 Dunavant rule per
/// triangle, in the triangle's chart (the Jacobian of triangle_point by central differences).
/// Cost: 7 surface evaluations per triangle. Triangles that no chart holds are skipped.
double surface_area(const Embedding& surface, const ComponentMap& map);

}  // namespace manifold_uv
