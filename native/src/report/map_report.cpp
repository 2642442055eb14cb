#include "manifold_uv/report/map_report.h"

#include <cmath>

namespace manifold_uv {
namespace {

// JSON has no infinity: an unbounded figure (a degenerate image) is reported as null.
nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json to_json(const Distortion& d) {
  nlohmann::ordered_json j;
  j["area_rms"] = number(d.area_rms);
  j["area_max"] = number(d.area_max);
  j["conformal_mean"] = number(d.conformal_mean);
  j["conformal_max"] = number(d.conformal_max);
  j["stretch_l2"] = number(d.stretch_l2);
  j["stretch_linf"] = number(d.stretch_linf);
  return j;
}

nlohmann::ordered_json to_json(const ComponentMap& c) {
  nlohmann::ordered_json j;
  j["manifold"] = to_string(c.manifold);
  j["genus"] = c.genus;
  j["holes_capped"] = c.holes_capped;
  j["charts"] = c.charts;
  j["bijective"] = c.bijective;
  j["flipped_faces"] = c.flipped_faces;
  j["faces_without_chart"] = c.faces_without_chart;
  j["distortion"] = to_json(c.distortion);
  if (c.loops_length) j["loops_length"] = *c.loops_length;
  if (!c.construction.empty()) j["construction"] = c.construction;
  if (c.repaired_faces > 0) j["repaired_faces"] = c.repaired_faces;
  if (!c.bijective) j["failure"] = c.failure;
  j["seconds"] = c.seconds;
  return j;
}

nlohmann::ordered_json to_json(const Parameterization& p) {
  nlohmann::ordered_json j;
  j["seconds"] = p.seconds;
  j["atlas"] = {{"utilisation", p.utilisation}, {"islands", p.islands}};
  j["components"] = nlohmann::ordered_json::array();
  for (const auto& c : p.components) j["components"].push_back(to_json(c));
  return j;
}

}  // namespace manifold_uv
