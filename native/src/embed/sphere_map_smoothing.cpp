#include "manifold_uv/embed/sphere_map_smoothing.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "manifold_uv/atlas/atlas.h"
#include "manifold_uv/map/distortion.h"
#include "manifold_uv/map/inverse_map.h"
#include "manifold_uv/map/sphere_relax.h"
#include "manifold_uv/map/sphere_stretch.h"
#include "manifold_uv/mesh/halfedge_mesh.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {
namespace {

// The cotangent weights (cot α + cot β)/2 of each halfedge's edge, the discrete conformal
// (Dirichlet) energy's; obtuse pairs that would make one negative are floored at 1e-3 of the
// mean, which the kernel-bounded relax needs positive.
std::vector<double> cotangent_weights(const HalfedgeMesh& he,
                                      const std::vector<Eigen::Vector3d>& positions) {
  std::vector<double> w(he.halfedge_count(), 0.0);
  for (int h = 0; h < he.halfedge_count(); ++h) {
    if (he.is_boundary(h)) continue;
    const Eigen::Vector3d& a = positions[he.tail(h)];
    const Eigen::Vector3d& b = positions[he.head(h)];
    const Eigen::Vector3d& o = positions[he.tail(he.next(he.next(h)))];
    const Eigen::Vector3d u = a - o, v = b - o;
    const double cross = u.cross(v).norm();
    const double cot = cross > 0 ? u.dot(v) / cross : 0.0;
    w[h] += 0.5 * cot;
    w[he.twin(h)] += 0.5 * cot;
  }
  double mean = 0;
  for (double x : w) mean += std::abs(x);
  mean /= std::max(1, he.halfedge_count());
  for (double& x : w) x = std::max(x, 1e-3 * mean);
  return w;
}

}  // namespace

std::optional<ComponentMap> smooth_sphere_map(const PolygonMesh& mesh, const ComponentMap& map,
                                              int sweeps, double stretch_rise) {
  if (map.manifold != ManifoldKind::sphere || !map.bijective || map.triangles.empty() ||
      map.vertex_ids.size() != map.vertex_canonical.size() || sweeps <= 0)
    return std::nullopt;
  // The component on its own vertices, in vertex_ids order.
  std::map<int, int> local;
  PolygonMesh component;
  for (std::size_t i = 0; i < map.vertex_ids.size(); ++i) {
    const int v = map.vertex_ids[i];
    if (v < 0 || v >= mesh.vertex_count()) return std::nullopt;
    local.emplace(v, static_cast<int>(i));
    component.positions.push_back(mesh.positions[v]);
  }
  std::vector<std::array<int, 3>> triangles;
  for (const auto& t : map.triangles) {
    std::array<int, 3> f;
    for (int k = 0; k < 3; ++k) {
      const auto it = local.find(t[k]);
      if (it == local.end()) return std::nullopt;
      f[k] = it->second;
    }
    triangles.push_back(f);
    component.add_face({f[0], f[1], f[2]});
  }
  const HalfedgeMesh he(component, std::vector<char>(component.face_count(), 0));
  for (int h = 0; h < he.halfedge_count(); ++h)
    if (he.is_boundary(h)) return std::nullopt;  // capped holes: the caps are not in the map
  std::vector<Eigen::Vector3d> sphere = map.vertex_canonical;
  relax_sphere(he, cotangent_weights(he, component.positions), sweeps, sphere);
  if (!sphere_map_valid(triangles, sphere) ||
      sphere_stretch_l2(triangles, component.positions, sphere) >
          stretch_rise * sphere_stretch_l2(triangles, component.positions, map.vertex_canonical))
    return std::nullopt;

  const std::unique_ptr<Atlas> atlas = make_atlas(map.manifold, map.genus);
  const int C = atlas->chart_count();
  ComponentMap out = map;
  out.vertex_canonical = sphere;
  out.faces_without_chart = 0;
  out.chart_st.assign(map.triangles.size() * 3 * C * 2, NAN);
  std::vector<std::array<Eigen::Vector3d, 3>> mesh_triangles;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    std::array<Eigen::Vector3d, 3> P;
    for (int k = 0; k < 3; ++k) P[k] = sphere[triangles[t][k]];
    out.corner_canonical[t] = P;
    mesh_triangles.push_back({component.positions[triangles[t][0]],
                              component.positions[triangles[t][1]],
                              component.positions[triangles[t][2]]});
    out.triangle_chart[t] = -1;
    const int preferred = atlas->partition_chart((P[0] + P[1] + P[2]).normalized());
    for (int pass = 0; pass < 2; ++pass)
      for (int c = 0; c < C; ++c) {
        if (pass == 0 && c != preferred) continue;
        std::array<Eigen::Vector2d, 3> st;
        bool held = true;
        for (int k = 0; k < 3 && held; ++k) {
          const auto jet = atlas->canonical_to_chart(c, P[k]);
          held = jet.has_value();
          if (held) st[k] = jet->value;
        }
        if (!held) continue;
        for (int k = 0; k < 3; ++k) {
          out.chart_st[((t * 3 + k) * C + c) * 2] = st[k].x();
          out.chart_st[((t * 3 + k) * C + c) * 2 + 1] = st[k].y();
        }
        if (out.triangle_chart[t] < 0) out.triangle_chart[t] = c, out.corner_st[t] = st;
      }
    if (out.triangle_chart[t] < 0) return std::nullopt;
  }
  const double diagonal = bounding_diagonal(component);
  out.distortion =
      distortion(mesh_triangles, out.corner_canonical, kZeroAreaTolerance * diagonal * diagonal);
  out.inverse = make_inverse_map(out.manifold, out.corner_canonical);
  return out;
}

}  // namespace manifold_uv
