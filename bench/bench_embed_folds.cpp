// Where and why a closed embedding folds (issue #6): per chart, the share of points of the
// triangles it gives weight to where its own fit E_c turns over (E_s × E_t against the flat
// triangle's normal), and per folded point of the blended surface whether a chart with weight
// turns over there (the fit) or none does (the blend of disagreeing charts). Prints figures;
// not a test.
//   bench_embed_folds MESH [STEPS] [SMOOTHNESS] [INTERVALS] [SAMPLES_PER_CELL]
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/embed/mesh_refinement.h"
#include "manifold_uv/embed/spline_embedding.h"
#include "manifold_uv/io/mesh_io.h"

using namespace manifold_uv;

namespace {

struct ChartFigures {
  long long weighted = 0, flipped = 0;
  double weight = 0, flipped_weight = 0;
  long long dominant_flips = 0;  // blended flips where this chart has the largest weight
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(
        stderr,
        "usage: bench_embed_folds MESH [STEPS] [SMOOTHNESS] [INTERVALS] [SAMPLES_PER_CELL]\n");
    return 2;
  }
  const int steps = argc > 2 ? std::atoi(argv[2]) : 8;
  EmbedOptions options;
  options.unfold = std::getenv("UNFOLD") != nullptr;
  if (argc > 3) options.spline.smoothness = std::atof(argv[3]);
  if (argc > 4) options.spline.intervals = std::atoi(argv[4]);
  if (argc > 5) options.spline.samples_per_cell = std::atof(argv[5]);
  const PolygonMesh mesh = read_mesh(argv[1]);
  const MeshEmbedding m = embed(mesh, options);
  for (const ComponentEmbedding& e : m.components) {
    if (!e.surface) {
      std::printf("no surface: %s\n", e.failure.c_str());
      continue;
    }
    const Embedding& s = *e.surface;
    const Atlas& atlas = s.atlas();
    const ComponentMap& map = e.refinement ? e.refinement->map : e.map;
    const std::vector<Eigen::Vector3d>& positions =
        e.refinement ? e.refinement->mesh.positions : mesh.positions;
    const int charts = atlas.chart_count();
    std::printf(
        "%s: %s genus %d, %zu fitted triangles (levels %d), %d charts, smoothness %g, "
        "vertex_error_max %.3e\n",
        argv[1], to_string(map.manifold).c_str(), map.genus, map.triangles.size(),
        e.refinement ? e.refinement->levels : 0, charts,
        e.smoothness > 0 ? e.smoothness : options.spline.smoothness, e.vertex_error_max);
    if (e.gauss_bonnet) {
      const TotalCurvature& tc = e.gauss_bonnet->total;
      std::printf("  gauss-bonnet: integral/2pi chi %.4f, bound/4pi %.2e, fold %s",
                  e.gauss_bonnet->euler_characteristic
                      ? tc.integral / (2 * M_PI * e.gauss_bonnet->euler_characteristic)
                      : tc.integral / (4 * M_PI),
                  tc.error / (4 * M_PI), tc.fold ? "yes" : "no");
      if (tc.fold)
        std::printf(" (triangle %d, area ratio %.2e)", tc.fold->triangle, tc.fold->area_ratio);
      std::printf("\n");
    }
    std::vector<ChartFigures> figures(charts);
    long long points = 0, blended_flips = 0, fit_flips = 0, blend_flips = 0;
    std::vector<int> flipped_triangles;
    for (int t = 0; t < static_cast<int>(map.triangles.size()); ++t) {
      if (map.triangle_chart[t] < 0) continue;
      const auto& tri = map.triangles[t];
      const Eigen::Vector3d flat = (positions[tri[1]] - positions[tri[0]])
                                       .cross(positions[tri[2]] - positions[tri[0]])
                                       .normalized();
      bool triangle_flips = false;
      for (int j = 0; j <= steps; ++j)
        for (int i = 0; i + j <= steps; ++i) {
          const Eigen::Vector3d bary(1 - double(i + j) / steps, double(i) / steps,
                                     double(j) / steps);
          const MeshPointChart p = mesh_point_chart(atlas, map, t, bary);
          const SurfacePoint q = s.point(p.chart, p.st);
          ++points;
          const bool flips = !(q.normal.dot(flat) > 0);
          double total = 0, largest = 0;
          int dominant = -1;
          bool any_chart_flips = false;
          for (int k = 0; k < charts; ++k) {
            if (!s.chart_embedding(k)) continue;
            if (k != p.chart && !atlas.adjacent(p.chart, k)) continue;
            const auto psi =
                k == p.chart
                    ? std::optional<ChartJet<2>>(ChartJet<2>{p.st, Eigen::Matrix2d::Identity(), {}})
                    : atlas.transition(p.chart, k, p.st);
            if (!psi) continue;
            const double b = atlas.proto_blend(k, psi->value).value(0);
            if (!(b > 0)) continue;
            const ChartJet<3> E = s.chart_embedding(k)->evaluate(psi->value);
            const Eigen::Vector3d n = s.orientation() * E.d.col(0).cross(E.d.col(1));
            const bool chart_flips = !(n.dot(flat) > 0);
            ChartFigures& f = figures[k];
            ++f.weighted;
            f.weight += b;
            if (chart_flips) ++f.flipped, f.flipped_weight += b;
            any_chart_flips = any_chart_flips || chart_flips;
            total += b;
            if (b > largest) largest = b, dominant = k;
          }
          if (flips) {
            ++blended_flips;
            triangle_flips = true;
            (any_chart_flips ? fit_flips : blend_flips) += 1;
            if (dominant >= 0) ++figures[dominant].dominant_flips;
          }
        }
      if (triangle_flips) flipped_triangles.push_back(t);
    }
    std::printf(
        "  blended: %lld of %lld points flipped (%.3f%%) in %zu triangles; of them %lld "
        "where a chart with weight flips, %lld where none does (the blend)\n",
        blended_flips, points, 100.0 * blended_flips / std::max(points, 1LL),
        flipped_triangles.size(), fit_flips, blend_flips);
    for (int k = 0; k < charts; ++k) {
      const ChartFigures& f = figures[k];
      const auto* spline = dynamic_cast<const SplineEmbedding*>(s.chart_embedding(k));
      if (f.flipped == 0 && f.dominant_flips == 0) continue;
      std::printf(
          "  chart %3d: %s %d intervals %zu levels, %lld weighted points, %lld flipped "
          "(%.2f%% of weight), dominant at %lld blended flips\n",
          k, spline ? "spline" : "other", spline ? spline->intervals() : 0,
          spline ? spline->levels().size() : 0, f.weighted, f.flipped,
          100 * f.flipped_weight / std::max(f.weight, 1e-300), f.dominant_flips);
    }
    std::printf("  flipped triangles:");
    for (std::size_t i = 0; i < flipped_triangles.size() && i < 40; ++i)
      std::printf(" %d", flipped_triangles[i]);
    std::printf("%s\n", flipped_triangles.size() > 40 ? " ..." : "");
  }
  return 0;
}
