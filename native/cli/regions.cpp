// manifold-uv regions MESH --out PREFIX [--json] [--spacing D]: §7.3's regions of similar area
// (diameter D); PREFIX.json is {"face_region": [...]}, one id per input face.
#include "manifold_uv/surface/mesh_algorithms.h"
#include "surface_command.h"

namespace manifold_uv::cli {

Action add_regions(CLI::App& app) {
  auto o = std::make_shared<SurfaceCommandOptions>();
  o->spacing = 0.1;
  CLI::App* sub = app.add_subcommand("regions", "Roughly circular regions of similar area (§7.3)");
  add_surface_options(sub, *o, "Region diameter");
  return [o]() {
    const PolygonMesh mesh = read_mesh(o->mesh);
    const MeshEmbedding e = embed_for_surface(mesh, *o);
    if (report_missing_surfaces(e, *o)) return 3;
    RegionOptions options;
    options.spacing = o->spacing;
    const MeshRegions r = mesh_regions(mesh, e, options);
    write_text(
        o->out + ".json",
        nlohmann::ordered_json{{"face_region", r.face_region}, {"area", r.area}}.dump() + "\n");
    print_summary(to_json(r), *o);
    return 0;
  };
}

}  // namespace manifold_uv::cli
