#pragma once
/// \file The embed report, field for field as INTERFACES.md lists it ("manifold-uv embed --json"),
/// with the component's manifold, genus and charts beside them.
#include <nlohmann/json.hpp>

#include "manifold_uv/embed/component_embedding.h"

namespace manifold_uv {

nlohmann::ordered_json to_json(const LimitComparison& comparison);
nlohmann::ordered_json to_json(const ComponentEmbedding& component);
nlohmann::ordered_json to_json(const MeshEmbedding& embedding);

}  // namespace manifold_uv
