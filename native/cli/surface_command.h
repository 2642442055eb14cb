#pragma once
// What the §7 commands (points, regions, lines, segment) share: the mesh, its embedding, the
// options every one of them takes, and the refusal (exit 3) when a component has no surface.
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.h"
#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"

namespace manifold_uv::cli {

struct SurfaceCommandOptions {
  std::string mesh, out, cap_holes = "auto", method = "spline";
  bool json = false;
  double spacing = 0.05;
};

/// Adds the shared options to `sub`; spacing_help says what the spacing is for this command
/// (empty: no --spacing).
inline void add_surface_options(CLI::App* sub, SurfaceCommandOptions& o,
                                const std::string& spacing_help) {
  sub->add_option("mesh", o.mesh, "OBJ, OFF or PLY file")->required();
  sub->add_flag("--json", o.json, "Print one JSON object");
  sub->add_option("--out", o.out, "Output prefix (PREFIX.obj or PREFIX.json)")->required();
  if (!spacing_help.empty())
    sub->add_option("--spacing", o.spacing,
                    spacing_help + ", relative to the bounding-box diagonal")
        ->check(CLI::PositiveNumber);
  sub->add_option("--cap-holes", o.cap_holes, "Which boundary loops to cap virtually")
      ->check(CLI::IsMember({"auto", "all"}));
  sub->add_option("--method", o.method, "Embedding: spline, rbf or rbf-exact")
      ->check(CLI::IsMember({"spline", "rbf", "rbf-exact"}));
}

inline MeshEmbedding embed_for_surface(const PolygonMesh& mesh, const SurfaceCommandOptions& o) {
  EmbedOptions options;
  options.method = embed_method_from_string(o.method);
  options.map.cap_holes = cap_holes_from_string(o.cap_holes);
  options.compare_limit = false;
  return embed(mesh, options);
}

/// Prints the failing components (JSON or text) and returns true when some component has no
/// surface, for exit status 3.
inline bool report_missing_surfaces(const MeshEmbedding& e, const SurfaceCommandOptions& o) {
  nlohmann::ordered_json failed = nlohmann::ordered_json::array();
  for (std::size_t c = 0; c < e.components.size(); ++c)
    if (!e.components[c].surface)
      failed.push_back({{"component", c}, {"failure", e.components[c].failure}});
  if (failed.empty()) return false;
  if (o.json)
    std::cout << nlohmann::ordered_json{{"failed_components", failed}}.dump() << "\n";
  else
    for (const auto& f : failed)
      std::cout << "component " << f["component"]
                << " has no smooth surface: " << f["failure"].get<std::string>() << "\n";
  return true;
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw InputError("cannot write " + path);
  out << text;
  if (!out) throw InputError("cannot write " + path);
}

inline void print_summary(const nlohmann::ordered_json& summary, const SurfaceCommandOptions& o) {
  if (o.json) {
    std::cout << summary.dump() << "\n";
    return;
  }
  for (const auto& [key, value] : summary.items()) std::cout << key << ": " << value.dump() << "\n";
}

}  // namespace manifold_uv::cli
