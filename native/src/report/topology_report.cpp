#include "manifold_uv/report/topology_report.h"

namespace manifold_uv {

nlohmann::ordered_json to_json(const ComponentTopology& c) {
  nlohmann::ordered_json j;
  j["vertices"] = c.vertices;
  j["faces"] = c.faces;
  j["triangles"] = c.triangles;
  j["edges"] = c.edges;
  j["euler_characteristic"] = c.euler_characteristic;
  j["boundary_loops"] = c.boundary_loops;
  j["genus"] = c.genus ? nlohmann::ordered_json(*c.genus) : nlohmann::ordered_json(nullptr);
  j["orientable"] = c.orientable;
  j["manifold"] = c.manifold ? nlohmann::ordered_json(to_string(*c.manifold)) : nlohmann::ordered_json(nullptr);
  j["holes_capped"] = c.holes_capped;
  return j;
}

nlohmann::ordered_json to_json(const Topology& t) {
  nlohmann::ordered_json j;
  j["vertices"] = t.vertices;
  j["faces"] = t.faces;
  j["triangles"] = t.triangles;
  j["edges"] = t.edges;
  j["unreferenced_vertices"] = t.unreferenced_vertices;
  j["reoriented_faces"] = t.reoriented_faces;
  j["zero_area_faces"] = t.zero_area_faces;
  j["components"] = nlohmann::ordered_json::array();
  for (const auto& c : t.components) j["components"].push_back(to_json(c));
  return j;
}

}  // namespace manifold_uv
