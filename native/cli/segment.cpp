// manifold-uv segment MESH --out PREFIX [--json] [--classes N]: segmentation by Gaussian
// curvature; PREFIX.json is {"face_segment": [...], "face_gaussian": [...]}, per input face.
#include "manifold_uv/surface/mesh_algorithms.h"
#include "surface_command.h"

namespace manifold_uv::cli {

Action add_segment(CLI::App& app) {
  auto o = std::make_shared<SurfaceCommandOptions>();
  auto classes = std::make_shared<int>(SegmentOptions{}.classes);
  auto fraction = std::make_shared<double>(SegmentOptions{}.min_area_fraction);
  CLI::App* sub = app.add_subcommand("segment", "Connected regions of similar Gaussian curvature");
  add_surface_options(sub, *o, "");
  sub->add_option("--classes", *classes, "Quantile classes of K")->check(CLI::PositiveNumber);
  sub->add_option("--min-area", *fraction, "Smallest segment, as a fraction of the area")
      ->check(CLI::Range(0.0, 0.999));
  return [o, classes, fraction]() {
    const PolygonMesh mesh = read_mesh(o->mesh);
    const MeshEmbedding e = embed_for_surface(mesh, *o);
    if (report_missing_surfaces(e, *o)) return 3;
    SegmentOptions options;
    options.classes = *classes;
    options.min_area_fraction = *fraction;
    const MeshSegmentation s = mesh_segmentation(mesh, e, options);
    write_text(o->out + ".json",
               nlohmann::ordered_json{{"face_segment", s.segmentation.face_segment},
                                      {"face_gaussian", s.face_gaussian}}
                       .dump() +
                   "\n");
    print_summary(to_json(s), *o);
    return 0;
  };
}

}  // namespace manifold_uv::cli
