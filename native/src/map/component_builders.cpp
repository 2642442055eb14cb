#include "component_builders.h"

#include <algorithm>
#include <cmath>

namespace manifold_uv::detail {
namespace {

// Chart c of the 3 x 3 torus atlas (or the 3 cylinder charts, with wrap_t false) holding a
// connected cover triangle, with its corners' (s, t); the most central chart wins.
bool periodic_chart(const std::array<Eigen::Vector3d, 3>& cover, int c, bool wrap_t,
                    std::array<Eigen::Vector2d, 3>& st, double& margin) {
  const double a = (c % 3) / 3.0, b = (c / 3) / 3.0;
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (const auto& p : cover) umin = std::min(umin, p.x()), umax = std::max(umax, p.x()), vmin = std::min(vmin, p.y()), vmax = std::max(vmax, p.y());
  // The window [a + n, a + n + 2/3] holding [umin, umax]: n from the triangle's middle.
  const double n = std::floor(0.5 * (umin + umax) - a - 1.0 / 3 + 0.5);
  const double m = wrap_t ? std::floor(0.5 * (vmin + vmax) - b - 1.0 / 3 + 0.5) : 0;
  const double tb = wrap_t ? b + m : 0, tscale = wrap_t ? 1.5 : 1.0;
  margin = 1e300;
  for (int k = 0; k < 3; ++k) {
    st[k] = {1.5 * (cover[k].x() - a - n), tscale * (cover[k].y() - tb)};
    margin = std::min({margin, st[k].x(), 1 - st[k].x()});
    if (wrap_t) margin = std::min({margin, st[k].y(), 1 - st[k].y()});
  }
  return margin >= 0;
}

}  // namespace

bool periodic_chart_may_hold(const std::array<Eigen::Vector3d, 3>& cover, int c, bool wrap_t) {
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (const auto& p : cover) umin = std::min(umin, p.x()), umax = std::max(umax, p.x()), vmin = std::min(vmin, p.y()), vmax = std::max(vmax, p.y());
  if (umax - umin >= 1.0 / 3 || (wrap_t && vmax - vmin >= 1.0 / 3)) return true;
  std::array<Eigen::Vector2d, 3> st;
  double margin;
  periodic_chart(cover, c, wrap_t, st, margin);
  return margin >= -1e-9;
}

double signed_area(const std::array<Eigen::Vector2d, 3>& t) {
  const Eigen::Vector2d a = t[1] - t[0], b = t[2] - t[0];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

LocalSurface local_surface(const PolygonMesh& mesh, const Topology& topo, int component,
                           const Triangulation& triangulation) {
  LocalSurface s;
  s.capped = cap_holes(mesh, topo, component, triangulation);
  std::vector<int> local(mesh.vertex_count() + s.capped.virtual_positions.size(), -1);
  const std::size_t nt = s.capped.triangles.size();
  s.mesh.corner_vertex.reserve(3 * nt), s.mesh.face_start.reserve(nt + 1);
  std::vector<int> face(3);
  for (const auto& t : s.capped.triangles) {
    for (int k = 0; k < 3; ++k) {
      int& l = local[t[k]];
      if (l < 0) {
        l = static_cast<int>(s.input_vertex.size());
        const bool real = t[k] < mesh.vertex_count();
        s.input_vertex.push_back(real ? t[k] : -1);
        s.mesh.positions.push_back(real ? mesh.positions[t[k]] : s.capped.virtual_positions[t[k] - mesh.vertex_count()]);
      }
      face[k] = l;
    }
    s.mesh.add_face(face);
  }
  return s;
}

HalfedgeMesh oriented_halfedges(const PolygonMesh& mesh) {
  return HalfedgeMesh(mesh, std::vector<char>(mesh.face_count(), 0));
}

namespace {

// Each triangle gets the chart where its corners lie farthest inside (the most central one).
// place(t, c, st, margin) puts triangle t in chart c, or returns false where c does not hold it.
template <typename Place>
void assign_charts(const Atlas& atlas, ComponentImage& b, Place place) {
  const int T = static_cast<int>(b.corners.size());
  b.triangle_chart.assign(T, -1);
  b.corner_st.assign(T, {});
  for (int t = 0; t < T; ++t) {
    double best = -1;
    for (int c = 0; c < atlas.chart_count(); ++c) {
      std::array<Eigen::Vector2d, 3> st;
      double margin;
      if (place(t, c, st, margin) && margin > best) best = margin, b.triangle_chart[t] = c, b.corner_st[t] = st;
    }
  }
}

}  // namespace

void assign_periodic_charts(const Atlas& atlas, bool wrap_t, ComponentImage& b) {
  assign_charts(atlas, b, [&](int t, int c, std::array<Eigen::Vector2d, 3>& st, double& margin) {
    return periodic_chart(b.corners[t], c, wrap_t, st, margin);
  });
}

void assign_sphere_charts(const Atlas& atlas, ComponentImage& b) {
  assign_charts(atlas, b, [&](int t, int c, std::array<Eigen::Vector2d, 3>& st, double& margin) {
    margin = 1e300;
    for (int k = 0; k < 3; ++k) {
      const auto jet = atlas.canonical_to_chart(c, b.corners[t][k]);
      if (!jet) return false;
      st[k] = jet->value;
      margin = std::min({margin, st[k].x(), 1 - st[k].x(), st[k].y(), 1 - st[k].y()});
    }
    return true;
  });
}

}  // namespace manifold_uv::detail
