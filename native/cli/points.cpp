// manifold-uv points MESH --out PREFIX [--json] [--spacing D]: §7.2's point distribution;
// PREFIX.obj holds the points as `v` lines.
#include <sstream>

#include "manifold_uv/surface/mesh_algorithms.h"
#include "surface_command.h"

namespace manifold_uv::cli {

Action add_points(CLI::App& app) {
  auto o = std::make_shared<SurfaceCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "points", "Points spread over the smooth surface with a given spacing (§7.2)");
  add_surface_options(sub, *o, "Distance between points");
  return [o]() {
    const PolygonMesh mesh = read_mesh(o->mesh);
    const MeshEmbedding e = embed_for_surface(mesh, *o);
    if (report_missing_surfaces(e, *o)) return 3;
    PointOptions options;
    options.spacing = o->spacing;
    const MeshPoints p = mesh_points(mesh, e, options);
    std::ostringstream obj;
    obj.precision(17);
    obj << "# manifold-uv points: " << p.positions.size() << " points, spacing " << p.spacing
        << " of the diagonal\n";
    for (const auto& x : p.positions) obj << "v " << x.x() << " " << x.y() << " " << x.z() << "\n";
    write_text(o->out + ".obj", obj.str());
    print_summary(to_json(p), *o);
    return 0;
  };
}

}  // namespace manifold_uv::cli
