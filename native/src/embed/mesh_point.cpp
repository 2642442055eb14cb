#include "manifold_uv/embed/mesh_point.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "manifold_uv/atlas/n_torus.h"
#include "manifold_uv/error.h"

namespace manifold_uv {

void check_mesh_point(int triangle, int triangles, const Eigen::Vector3d& bary) {
  if (triangle < 0 || triangle >= triangles)
    throw InputError("triangle " + std::to_string(triangle) +
                     " is out of range: the component has " + std::to_string(triangles) +
                     " triangles");
  if (!bary.allFinite())
    throw InputError("the barycentric coordinates for triangle " + std::to_string(triangle) +
                     " are not finite");
}

namespace {

// Crowded maps' copies reach the rim to within rounding (couplingdown: 1 − |z| ≈ 1e-16), where
// a convex combination or an isometry can round onto it: such a point is put just inside.
Complex inside_disk_point(Complex z) {
  constexpr double kRim = 1 - 0x1p-52;
  const double r = std::abs(z);
  return r < kRim ? z : z * (kRim / r);
}

// Triangle t's connected copy in the frame centred on its Klein centroid, and that frame's
// point at bary, on the disk.
MeshPointChart::Frame centred_frame(const ComponentMap& map, int t, Lft& back) {
  std::array<Complex, 3> z;
  Complex centroid = 0.0;
  for (int k = 0; k < 3; ++k) {
    z[k] = {map.corner_canonical[t][k].x(), map.corner_canonical[t][k].y()};
    centroid += poincare_to_klein(z[k]) / 3.0;
  }
  const Lft to = to_origin(klein_to_poincare(centroid));
  back = to.inverse();
  MeshPointChart::Frame f;
  for (int k = 0; k < 3; ++k) f.corners[k] = inside_disk_point(to(z[k]));
  return f;
}

}  // namespace

Eigen::Vector2d mesh_point_st(const Atlas& atlas, const MeshPointChart& p,
                              const Eigen::Vector3d& bary) {
  if (!p.frame) return atlas.triangle_point(p.chart, p.corners, bary);
  if (!bary.allFinite()) throw InputError("barycentric coordinates must be finite");
  Complex k = 0.0;
  for (int v = 0; v < 3; ++v) k += bary(v) * poincare_to_klein(p.frame->corners[v]);
  if (!std::isfinite(std::norm(k)) || std::norm(k) >= 1 + 1e-9)
    throw InputError("barycentric coordinates reach past the Klein disk (use a convex combination)");
  return to_vector(p.frame->to_chart(klein_to_poincare(inside_disk_point(k))));
}

MeshPointChart mesh_point_chart(const Atlas& atlas, const ComponentMap& map, int triangle,
                                const Eigen::Vector3d& bary) {
  const int T = static_cast<int>(map.triangles.size());
  check_mesh_point(triangle, T, bary);
  MeshPointChart p;
  p.chart = map.triangle_chart[triangle];
  if (p.chart < 0)
    throw InputError("triangle " + std::to_string(triangle) + " lies in no single chart");
  p.corners = map.corner_st[triangle];
  // A triangle no window holds: its point, placed in the frame centred on it, goes into the
  // chart whose partition region holds it.
  const auto* nt = dynamic_cast<const NTorusAtlas*>(&atlas);
  if (nt && in_extended_frame(map, triangle)) {
    Lft back;
    MeshPointChart::Frame f = centred_frame(map, triangle, back);
    f.to_chart = Lft{};
    p.frame = f;
    const Complex z = inside_disk_point(back(to_complex(mesh_point_st(atlas, p, bary))));
    const Eigen::Vector3d P(z.real(), z.imag(), 0.0);
    const int d = nt->partition_chart(P);
    if (const std::optional<Lft> m = nt->disk_to_chart(z, d)) {
      p.frame->to_chart = (*m * back).normalized();
      p.chart = d;
      p.st = mesh_point_st(atlas, p, bary);
      if (atlas.in_chart(d, p.st)) return p;
      // Near the rim the composed LFT can round past the window: the chart's own (clamped)
      // coordinates of the point.
      if (const auto jet = nt->canonical_to_chart(d, P)) {
        p.st = jet->value;
        return p;
      }
    }
    throw InputError("the point at barycentric coordinates of triangle " + std::to_string(triangle) +
                     " (held by no chart window) could not be carried into its partition chart");
  }
  p.st = atlas.triangle_point(p.chart, p.corners, bary);
  if (atlas.in_chart(p.chart, p.st)) return p;
  const int C = map.charts;
  if (static_cast<std::size_t>(T) * 3 * C * 2 == map.chart_st.size()) {
    for (int c = 0; c < C; ++c) {
      if (c == map.triangle_chart[triangle]) continue;
      std::array<Eigen::Vector2d, 3> corners;
      bool held = true;
      for (int k = 0; k < 3 && held; ++k) {
        const double* q = &map.chart_st[((static_cast<std::size_t>(triangle) * 3 + k) * C + c) * 2];
        corners[k] = {q[0], q[1]};
        held = corners[k].allFinite();
      }
      if (!held) continue;
      const Eigen::Vector2d st = atlas.triangle_point(c, corners, bary);
      if (atlas.in_chart(c, st)) return {c, corners, st, std::nullopt};
    }
  }
  char where[96];
  std::snprintf(where, sizeof where, "(%.3g, %.3g, %.3g)", bary[0], bary[1], bary[2]);
  throw InputError("the point at barycentric coordinates " + std::string(where) + " of triangle " +
                   std::to_string(triangle) +
                   " lies outside every chart that holds the triangle's corners (the triangle "
                   "spans too much of the manifold)");
}

std::string chart_coverage_gap(const Atlas& atlas, const ComponentMap& map, int k) {
  for (std::size_t t = 0; t < map.triangles.size(); ++t) {
    if (map.triangle_chart[t] < 0) continue;
    for (int j = 0; j <= k; ++j)
      for (int i = 0; i + j <= k; ++i) {
        try {
          mesh_point_chart(atlas, map, static_cast<int>(t),
                           Eigen::Vector3d(double(k - i - j) / k, double(i) / k, double(j) / k));
        } catch (const InputError& error) {
          return error.what();
        }
      }
  }
  return {};
}

}  // namespace manifold_uv
