// manifold-uv map MESH [--json] [--cap-holes auto|all] [--out PREFIX] [--texture-size N --padding PX]
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/map/parameterization.h"
#include "manifold_uv/report/map_report.h"

namespace manifold_uv::cli {
namespace {

struct MapCommandOptions {
  std::string mesh, out, cap_holes = "auto";
  bool json = false;
  int texture_size = 1024, padding = 4;
};

void print_text(const Parameterization& p) {
  std::cout << "atlas: " << p.islands << " islands, utilisation " << p.utilisation << "\n";
  for (std::size_t i = 0; i < p.components.size(); ++i) {
    const ComponentMap& c = p.components[i];
    std::cout << "component " << i << ": " << to_string(c.manifold) << " (" << c.charts << " charts), "
              << (c.bijective ? "bijective" : "NOT bijective: " + c.failure) << ", " << c.flipped_faces
              << " flipped faces, area_rms " << c.distortion.area_rms << ", conformal_mean "
              << c.distortion.conformal_mean << "\n";
  }
}

}  // namespace

Action add_map(CLI::App& app) {
  auto o = std::make_shared<MapCommandOptions>();
  CLI::App* sub = app.add_subcommand("map", "Bijective map of every component onto its manifold, and a packed atlas");
  sub->add_option("mesh", o->mesh, "OBJ, OFF or PLY file")->required();
  sub->add_flag("--json", o->json, "Print one JSON object");
  sub->add_option("--cap-holes", o->cap_holes, "Which boundary loops to cap virtually")->check(CLI::IsMember({"auto", "all"}));
  sub->add_option("--out", o->out, "Write PREFIX.obj: the mesh with the packed atlas UVs");
  sub->add_option("--texture-size", o->texture_size, "Texture size in texels, for the padding")->check(CLI::PositiveNumber);
  sub->add_option("--padding", o->padding, "Gap between atlas islands in texels")->check(CLI::NonNegativeNumber);
  return [o]() {
    const PolygonMesh mesh = read_mesh(o->mesh);
    MapOptions options;
    options.cap_holes = cap_holes_from_string(o->cap_holes);
    options.pack = {o->texture_size, o->padding};
    const Parameterization p = parameterize(mesh, options);
    if (!o->out.empty()) write_obj(o->out + ".obj", mesh, &p.corner_atlas_uv);
    if (o->json)
      std::cout << to_json(p).dump() << "\n";
    else
      print_text(p);
    for (const auto& c : p.components)
      if (!c.bijective) return 3;
    return 0;
  };
}

}  // namespace manifold_uv::cli
