// manifold-uv lines MESH --out PREFIX [--json] [--spacing D]: §7.4's principal curvature lines;
// PREFIX.obj holds them as `v` vertices and one `l` polyline per line.
#include <sstream>

#include "manifold_uv/surface/mesh_algorithms.h"
#include "surface_command.h"

namespace manifold_uv::cli {

Action add_lines(CLI::App& app) {
  auto o = std::make_shared<SurfaceCommandOptions>();
  CLI::App* sub =
      app.add_subcommand("lines", "Lines along the principal curvature directions (§7.4)");
  add_surface_options(sub, *o, "Distance between lines of one family");
  return [o]() {
    const PolygonMesh mesh = read_mesh(o->mesh);
    const MeshEmbedding e = embed_for_surface(mesh, *o);
    if (report_missing_surfaces(e, *o)) return 3;
    LineOptions options;
    options.spacing = o->spacing;
    const MeshLines l = mesh_lines(mesh, e, options);
    std::ostringstream obj;
    obj.precision(17);
    obj << "# manifold-uv lines: " << l.polylines.size() << " principal curvature lines\n";
    long next = 1;
    for (std::size_t k = 0; k < l.polylines.size(); ++k) {
      for (const auto& x : l.polylines[k])
        obj << "v " << x.x() << " " << x.y() << " " << x.z() << "\n";
      obj << "g " << (l.family[k] == 1 ? "max" : "min") << "_curvature_" << k << "\nl";
      for (std::size_t i = 0; i < l.polylines[k].size(); ++i)
        obj << " " << next + static_cast<long>(i);
      obj << "\n";
      next += static_cast<long>(l.polylines[k].size());
    }
    write_text(o->out + ".obj", obj.str());
    print_summary(to_json(l), *o);
    return 0;
  };
}

}  // namespace manifold_uv::cli
