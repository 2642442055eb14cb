#pragma once
/// \file The analysis report, field for field as INTERFACES.md lists it ("manifold-uv
/// analyze --json"). The command line prints it and the Python front parses the same text,
/// so `r.to_dict()` equals the CLI's JSON by construction.
#include <nlohmann/json.hpp>

#include "manifold_uv/topology/topology.h"

namespace manifold_uv {

nlohmann::ordered_json to_json(const ComponentTopology& component);
nlohmann::ordered_json to_json(const Topology& topology);

}  // namespace manifold_uv
