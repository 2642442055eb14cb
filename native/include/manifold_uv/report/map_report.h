#pragma once
/// \file The map report, field for field as INTERFACES.md lists it ("manifold-uv map --json").
#include <nlohmann/json.hpp>

#include "manifold_uv/map/parameterization.h"

namespace manifold_uv {

nlohmann::ordered_json to_json(const Distortion& distortion);
nlohmann::ordered_json to_json(const ComponentMap& component);
nlohmann::ordered_json to_json(const Parameterization& parameterization);

}  // namespace manifold_uv
