#include <cmath>
#include <string>

#include "component_builders.h"
#include "manifold_uv/atlas/n_torus.h"
#include "manifold_uv/map/chart_fit_relax.h"
#include "manifold_uv/map/n_torus_map.h"

namespace manifold_uv::detail {
namespace {

Eigen::Vector3d point(Complex z) { return {z.real(), z.imag(), 0}; }

}  // namespace

ComponentImage build_n_torus(const LocalSurface& s, const Atlas& atlas, double diagonal) {
  ComponentImage b;
  const auto& nt = dynamic_cast<const NTorusAtlas&>(atlas);
  std::vector<std::array<int, 3>> triangles;
  for (int f = 0; f < s.mesh.face_count(); ++f)
    triangles.push_back({s.mesh.corner_vertex[3 * f], s.mesh.corner_vertex[3 * f + 1],
                         s.mesh.corner_vertex[3 * f + 2]});
  const NTorusMap map = n_torus_map(s.mesh.positions, triangles);
  b.loops_length = map.schema.loops_length / diagonal;
  for (int v = 0; v < s.mesh.vertex_count(); ++v) b.vertex.push_back(point(map.vertex[v]));
  const int T = static_cast<int>(triangles.size());
  b.triangle_chart.assign(T, -1);
  b.corner_st.assign(T, {});
  b.triangle_extended.assign(T, 0);
  for (int t = 0; t < T; ++t) {
    const auto& z = map.corners[t];
    b.corners.push_back({point(z[0]), point(z[1]), point(z[2])});
    // The chart holding the triangle with the widest margin (chart_fit_relax.h); where no
    // window holds it, the chart missing it least, whose extended frame (n_torus.h) holds its
    // connected copy as a positive geodesic triangle: ties to the lower chart either way.
    double best = INFINITY;
    for (int c = 0; c < atlas.chart_count(); ++c) {
      std::array<Eigen::Vector2d, 3> st;
      const double excess = n_torus_chart_excess(nt, z, c, st);
      if (excess < best) best = excess, b.triangle_chart[t] = c, b.corner_st[t] = st;
    }
    b.triangle_extended[t] = b.triangle_chart[t] >= 0 && best > 0;
  }
  b.flipped = map.flipped;
  const double area = nt.polygon().area();
  const bool area_ok = std::abs(map.area - area) < 1e-8 * area;  // long LFT products on the seams
  // The verdict is the final map's (after the relaxation): orientation and area in the cover,
  // and the cut's seams agreeing under the pairings.
  b.valid = map.flipped == 0 && area_ok && map.seam_error < 1e-9;
  if (!b.valid)
    b.failure = std::to_string(map.flipped) + " faces not positive in the hyperbolic cover (" +
                std::to_string(map.tutte_flipped) + " after the Tutte map, " +
                std::to_string(map.refined_flipped) + " refined ones there), area " +
                std::to_string(map.area) + " of " + std::to_string(area) + ", seam error " +
                std::to_string(map.seam_error);
  return b;
}

}  // namespace manifold_uv::detail
