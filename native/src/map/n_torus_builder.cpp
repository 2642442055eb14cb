#include <cmath>
#include <string>

#include "component_builders.h"
#include "manifold_uv/atlas/n_torus.h"
#include "manifold_uv/map/n_torus_map.h"

namespace manifold_uv::detail {
namespace {

Eigen::Vector3d point(Complex z) { return {z.real(), z.imag(), 0}; }

// Chart c holding the connected triangle copy z: the copy is moved by the deck transformation
// that takes its Klein centroid to the chart's own copy of it, and read through the chart's
// single cover LFT, so the three corners are one connected piece of the chart.
bool n_torus_chart(const NTorusAtlas& atlas, const std::array<Complex, 3>& z, int c,
                   std::array<Eigen::Vector2d, 3>& st, double& margin) {
  const FundamentalPolygon& polygon = atlas.polygon();
  const Complex centre = klein_to_poincare(
      (poincare_to_klein(z[0]) + poincare_to_klein(z[1]) + poincare_to_klein(z[2])) / 3.0);
  const auto jet = atlas.canonical_to_chart(c, point(polygon.reduction(centre)(centre)));
  if (!jet) return false;
  const Lft& cover = atlas.chart_cover(c);
  const Complex w = cover(to_complex(jet->value));
  // centre -> its representative -> the chart's copy w.
  const Lft deck = (polygon.reduction(w).inverse() * polygon.reduction(centre)).normalized();
  const Lft back = cover.inverse();
  margin = 1e300;
  const bool disk = atlas.chart_shape(c) == ChartShape::disk;
  for (int k = 0; k < 3; ++k) {
    st[k] = to_vector(back(deck(z[k])));
    if (!atlas.in_chart(c, st[k])) return false;
    margin = std::min(margin, disk ? 0.5 - st[k].norm() : 0.5 - st[k].cwiseAbs().maxCoeff());
  }
  return margin >= 0;
}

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
  for (int t = 0; t < T; ++t) {
    const auto& z = map.corners[t];
    b.corners.push_back({point(z[0]), point(z[1]), point(z[2])});
    double best = -1;
    for (int c = 0; c < atlas.chart_count(); ++c) {
      std::array<Eigen::Vector2d, 3> st;
      double margin;
      if (n_torus_chart(nt, z, c, st, margin) && margin > best)
        best = margin, b.triangle_chart[t] = c, b.corner_st[t] = st;
    }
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
