#include "manifold_uv/embed/embed_report.h"

#include <cmath>

#include "manifold_uv/embed/mesh_refinement.h"

namespace manifold_uv {
namespace {

nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json to_json(const LimitComparison& c) {
  nlohmann::ordered_json j;
  j["scheme"] = c.scheme;
  j["distance_rms"] = number(c.distance_rms);
  j["distance_max"] = number(c.distance_max);
  j["gaussian_rms_difference"] = number(c.gaussian_rms_difference);
  j["mesh_distance_max"] = number(c.mesh_distance_max);
  return j;
}

nlohmann::ordered_json to_json(const ComponentEmbedding& e) {
  nlohmann::ordered_json j;
  j["manifold"] = to_string(e.map.manifold);
  j["genus"] = e.map.genus;
  j["charts"] = e.map.charts;
  j["method"] = to_string(e.method);
  const bool fitted = e.surface != nullptr;
  j["vertex_error_max"] = fitted ? number(e.vertex_error_max) : nullptr;
  j["vertex_error_rms"] = fitted ? number(e.vertex_error_rms) : nullptr;
  j["area"] = fitted ? number(e.area) : nullptr;
  j["opensubdiv"] = e.opensubdiv ? to_json(*e.opensubdiv) : nlohmann::ordered_json(nullptr);
  if (!fitted) j["failure"] = e.failure;
  // Coarse components are embedded through a refined copy (coarse_embedding.h).
  j["refinement_levels"] = e.refinement ? e.refinement->levels : 0;
  j["seconds"] = e.seconds;
  j["fit_seconds"] = e.fit_seconds;
  return j;
}

nlohmann::ordered_json to_json(const MeshEmbedding& m) {
  nlohmann::ordered_json j;
  j["seconds"] = m.seconds;
  j["components"] = nlohmann::ordered_json::array();
  for (const auto& c : m.components) j["components"].push_back(to_json(c));
  return j;
}

}  // namespace manifold_uv
