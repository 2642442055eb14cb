#include "manifold_uv/embed/embed_report.h"

#include <cmath>

#include "manifold_uv/embed/mesh_refinement.h"
#include "manifold_uv/embed/total_curvature.h"

namespace manifold_uv {
namespace {

nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

// The input triangle (index into e.map.triangles) holding triangle t of the quadrature's map.
int input_triangle(const ComponentEmbedding& e, int t) {
  if (!e.refinement) return t;
  const std::vector<int>& rows = e.refinement->map_triangle;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i] == t) return static_cast<int>(i >> (2 * e.refinement->levels));
  return -1;
}

}  // namespace

nlohmann::ordered_json gauss_bonnet_json(const ComponentEmbedding& e) {
  if (!e.gauss_bonnet) return nullptr;
  const int chi = e.gauss_bonnet->euler_characteristic;
  const TotalCurvature& tc = e.gauss_bonnet->total;
  const double expected = 2 * M_PI * chi;
  nlohmann::ordered_json j;
  j["euler_characteristic"] = chi;
  j["total_curvature"] = number(tc.integral);
  j["expected"] = expected;
  j["quadrature_error"] = number(tc.error);
  // A flip where the area element is regular is curvature finer than the cells: undecided.
  if (!tc.fold)
    j["immersion"] = true;
  else if (tc.fold->area_ratio < kFoldAreaRatio)
    j["immersion"] = false;
  else
    j["immersion"] = nullptr;
  j["resolved"] = tc.error <= kResolvedBound * 4 * M_PI;
  j["holds"] = gauss_bonnet_holds(*e.gauss_bonnet);
  if (tc.fold) {
    const Eigen::Vector3d& p = tc.fold->position;
    j["fold"] = {{"triangle", input_triangle(e, tc.fold->triangle)},
                 {"position", {p.x(), p.y(), p.z()}},
                 {"area_ratio", number(tc.fold->area_ratio)}};
  } else {
    j["fold"] = nullptr;
  }
  return j;
}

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
  j["gauss_bonnet"] = gauss_bonnet_json(e);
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
