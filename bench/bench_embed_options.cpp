// The spline surface of a mesh under other fit options (issue #6): per component the vertex
// error, how far it strays from the mesh (mesh_stray), its area over the mesh's and the
// refinement levels, to compare a mechanism's figures with the default fit's. Prints figures;
// not a test.
//   bench_embed_options MESH [smoothness=W] [uneven=0|1] [tolerance=T] [levels=L]
//                            [flat_far=F] [corrections=C] [refine=R]
#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "manifold_uv/embed/coarse_embedding.h"
#include "manifold_uv/embed/mesh_refinement.h"
#include "manifold_uv/io/mesh_io.h"

using namespace manifold_uv;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_embed_options MESH [key=value ...]\n");
    return 2;
  }
  const PolygonMesh mesh = read_mesh(argv[1]);
  EmbedOptions options;
  options.compare_limit = false;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    const std::string key = arg.substr(0, eq);
    const double value = std::atof(arg.substr(eq + 1).c_str());
    if (key == "smoothness")
      options.spline.smoothness = value;
    else if (key == "uneven")
      options.spline.uneven_grid = value != 0;
    else if (key == "tolerance")
      options.spline.tolerance = value;
    else if (key == "levels")
      options.spline.levels = static_cast<int>(value);
    else if (key == "flat_far")
      options.spline.flat_far = value;
    else if (key == "corrections")
      options.spline.corrections = static_cast<int>(value);
    else if (key == "refine")
      options.refine_max_levels = static_cast<int>(value);
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  const double diagonal = bounding_diagonal(mesh);
  const auto start = std::chrono::steady_clock::now();
  const MeshEmbedding m = embed(mesh, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (std::size_t c = 0; c < m.components.size(); ++c) {
    const ComponentEmbedding& e = m.components[c];
    if (!e.surface) {
      std::printf("component %zu: no surface: %s\n", c, e.failure.c_str());
      continue;
    }
    double flat = 0;
    for (const auto& tri : e.map.triangles)
      flat += 0.5 * (mesh.positions[tri[1]] - mesh.positions[tri[0]])
                        .cross(mesh.positions[tri[2]] - mesh.positions[tri[0]])
                        .norm();
    std::printf(
        "component %zu: %zu triangles, vertex_error_max %.4e rms %.4e, stray %.4e, area ratio "
        "%.4f, levels %d, gauss_bonnet %s\n",
        c, e.map.triangles.size(), e.vertex_error_max, e.vertex_error_rms,
        mesh_stray(mesh, e, diagonal), e.area / flat, e.refinement ? e.refinement->levels : 0,
        e.gauss_bonnet ? (gauss_bonnet_holds(*e.gauss_bonnet) ? "holds" : "fails") : "-");
  }
  std::printf("%.2f s\n", seconds);
  return 0;
}
