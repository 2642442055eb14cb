#pragma once
/// \file The embed report, field for field as INTERFACES.md lists it ("manifold-uv embed --json"),
/// with the component's manifold, genus and charts beside them.
#include <nlohmann/json.hpp>

#include "manifold_uv/embed/component_embedding.h"

namespace manifold_uv {

nlohmann::ordered_json to_json(const LimitComparison& comparison);
/// Gauss–Bonnet on a closed component's surface (null for one with boundary or no surface):
/// {"euler_characteristic" χ, "total_curvature" ∫K dA (total_curvature.h), "expected" 2πχ,
/// "quadrature_error" (the adaptive rule's bound), "immersion" (true: no flip of the normal
/// found; false: a fold, a flip where the area element is below kFoldAreaRatio of the median;
/// null: a flip where it is regular, curvature finer than the quadrature resolves), "resolved"
/// (quadrature_error at most 0.05 · 4π), "holds" (an immersion, resolved, and |∫K dA − 2πχ|
/// within quadrature_error), "fold" null or {"triangle" (an
/// index into the component's triangles), "position", "area_ratio"}}, from
/// component.gauss_bonnet (computed by embed()).
nlohmann::ordered_json gauss_bonnet_json(const ComponentEmbedding& component);
nlohmann::ordered_json to_json(const ComponentEmbedding& component);
nlohmann::ordered_json to_json(const MeshEmbedding& embedding);

}  // namespace manifold_uv
