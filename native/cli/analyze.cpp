// manifold-uv analyze MESH [--json] [--cap-holes auto|all]
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/report/topology_report.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv::cli {
namespace {

struct AnalyzeOptions {
  std::string mesh;
  bool json = false;
  std::string cap_holes = "auto";
};

void print_text(const Topology& t) {
  std::cout << t.vertices << " vertices, " << t.faces << " faces (" << t.triangles
            << " triangles), " << t.edges << " edges";
  if (t.unreferenced_vertices) std::cout << ", " << t.unreferenced_vertices << " unreferenced vertices";
  if (t.reoriented_faces) std::cout << ", " << t.reoriented_faces << " faces re-oriented";
  if (t.zero_area_faces) std::cout << ", " << t.zero_area_faces << " zero-area faces";
  std::cout << "\n";
  for (std::size_t i = 0; i < t.components.size(); ++i) {
    const ComponentTopology& c = t.components[i];
    std::cout << "component " << i << ": " << c.faces << " faces, euler characteristic "
              << c.euler_characteristic << ", " << c.boundary_loops << " boundary loops, ";
    if (!c.orientable) {
      std::cout << "not orientable\n";
      continue;
    }
    std::cout << "genus " << *c.genus << ", manifold " << to_string(*c.manifold);
    if (c.holes_capped) std::cout << " (" << c.holes_capped << " holes capped)";
    std::cout << "\n";
  }
}

}  // namespace

Action add_analyze(CLI::App& app) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand("analyze", "Components, boundary loops, genus and manifold of a mesh");
  sub->add_option("mesh", options->mesh, "OBJ, OFF or PLY file")->required();
  sub->add_flag("--json", options->json, "Print one JSON object");
  sub->add_option("--cap-holes", options->cap_holes, "Which boundary loops to cap virtually")
      ->check(CLI::IsMember({"auto", "all"}));
  return [options]() {
    const Topology t = analyze(read_mesh(options->mesh), cap_holes_from_string(options->cap_holes));
    if (options->json)
      std::cout << to_json(t).dump() << "\n";
    else
      print_text(t);
    return 0;
  };
}

}  // namespace manifold_uv::cli
