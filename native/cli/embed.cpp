// manifold-uv embed MESH [--json] [--method spline|rbf|rbf-exact] [--cap-holes auto|all]
//                        [--out PREFIX] [--density K] [--refine-levels L]
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/embed/embed_report.h"
#include "manifold_uv/embed/tessellation.h"
#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"

namespace manifold_uv::cli {
namespace {

struct EmbedCommandOptions {
  std::string mesh, out, cap_holes = "auto", method = "spline";
  bool json = false;
  int density = 3;
  int refine_levels = EmbedOptions{}.refine_max_levels;
};

// PREFIX.obj: every component's tessellation, with normals, one after another.
void write_tessellation(const std::string& path, const MeshEmbedding& m, int density) {
  std::ofstream out(path);
  if (!out) throw InputError("cannot write " + path);
  out << std::setprecision(17) << "# manifold-uv embed: the smooth surface, " << density
      << " segments per mesh edge\n";
  long long base = 1;
  for (std::size_t i = 0; i < m.components.size(); ++i) {
    const ComponentEmbedding& e = m.components[i];
    if (!e.surface) continue;
    const Tessellation t = tessellate(*e.surface, e.map, density, e.refinement.get());
    out << "o component_" << i << "\n";
    for (const auto& p : t.positions) out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (const auto& n : t.normals) out << "vn " << n.x() << " " << n.y() << " " << n.z() << "\n";
    for (const auto& f : t.triangles) {
      out << "f";
      for (int k = 0; k < 3; ++k) out << " " << base + f[k] << "//" << base + f[k];
      out << "\n";
    }
    base += static_cast<long long>(t.positions.size());
  }
  if (!out) throw InputError("cannot write " + path);
}

void print_text(const MeshEmbedding& m) {
  for (std::size_t i = 0; i < m.components.size(); ++i) {
    const ComponentEmbedding& e = m.components[i];
    std::cout << "component " << i << ": " << to_string(e.map.manifold) << ", "
              << to_string(e.method);
    if (!e.surface) {
      std::cout << ", no surface: " << e.failure << "\n";
      continue;
    }
    std::cout << ", area " << e.area << ", vertex error max " << e.vertex_error_max << " rms "
              << e.vertex_error_rms;
    if (e.opensubdiv)
      std::cout << ", " << e.opensubdiv->scheme << " limit distance rms "
                << e.opensubdiv->distance_rms;
    std::cout << "\n";
  }
}

}  // namespace

Action add_embed(CLI::App& app) {
  auto o = std::make_shared<EmbedCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "embed", "Smooth embedding of the manifold (§6): chart fits blended into one surface");
  sub->add_option("mesh", o->mesh, "OBJ, OFF or PLY file")->required();
  sub->add_flag("--json", o->json, "Print one JSON object");
  sub->add_option("--method", o->method,
                  "spline (default), rbf (reduced centres) or rbf-exact (dense, at most 3000 "
                  "vertices per chart)")
      ->check(CLI::IsMember({"spline", "rbf", "rbf-exact"}));
  sub->add_option("--cap-holes", o->cap_holes, "Which boundary loops to cap virtually")
      ->check(CLI::IsMember({"auto", "all"}));
  sub->add_option("--out", o->out,
                  "Write PREFIX.obj: a watertight tessellation of the smooth surface");
  sub->add_option("--density", o->density, "Segments per mesh edge in the tessellation")
      ->check(CLI::Range(1, 64));
  sub->add_option("--refine-levels", o->refine_levels,
                  "Components too coarse for their charts are embedded through a copy with each "
                  "triangle split into 4^L, L = 1 up to this (0: never; default 3)")
      ->check(CLI::Range(0, 5));
  return [o]() {
    const PolygonMesh mesh = read_mesh(o->mesh);
    EmbedOptions options;
    options.method = embed_method_from_string(o->method);
    options.map.cap_holes = cap_holes_from_string(o->cap_holes);
    options.refine_max_levels = o->refine_levels;
    const MeshEmbedding m = embed(mesh, options);
    if (!o->out.empty()) write_tessellation(o->out + ".obj", m, o->density);
    if (o->json)
      std::cout << to_json(m).dump() << "\n";
    else
      print_text(m);
    for (const auto& c : m.components)
      if (!c.surface) return 3;
    return 0;
  };
}

}  // namespace manifold_uv::cli
