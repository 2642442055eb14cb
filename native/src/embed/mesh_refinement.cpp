#include "manifold_uv/embed/mesh_refinement.h"

#include <cmath>
#include <map>

#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/error.h"

namespace manifold_uv {

PolygonMesh refine_triangles(const std::vector<std::array<int, 3>>& triangles,
                             const std::vector<int>& vertex_ids,
                             const std::vector<Eigen::Vector3d>& positions, int levels) {
  if (levels < 1)
    throw InputError("a refinement needs at least 1 level, got " + std::to_string(levels));
  PolygonMesh out;
  std::map<int, int> local;
  for (int v : vertex_ids) {
    if (v < 0 || v >= static_cast<int>(positions.size()))
      throw InputError("vertex id " + std::to_string(v) + " is outside the " +
                       std::to_string(positions.size()) + " mesh positions");
    local.emplace(v, out.vertex_count());
    out.positions.push_back(positions[v]);
  }
  std::vector<std::array<int, 3>> tris;
  tris.reserve(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    std::array<int, 3> f;
    for (int k = 0; k < 3; ++k) {
      const auto it = local.find(triangles[t][k]);
      if (it == local.end())
        throw InputError("corner " + std::to_string(k) + " of triangle " + std::to_string(t) +
                         " (vertex " + std::to_string(triangles[t][k]) +
                         ") is not among the component's vertices");
      f[k] = it->second;
    }
    tris.push_back(f);
  }
  for (int level = 0; level < levels; ++level) {
    // Midpoints by edge; lookups only, so the numbering follows the traversal.
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto [it, fresh] = midpoint.try_emplace(key, out.vertex_count());
      if (fresh) out.positions.push_back(0.5 * (out.positions[a] + out.positions[b]));
      return it->second;
    };
    std::vector<std::array<int, 3>> next;
    next.reserve(4 * tris.size());
    for (const auto& [a, b, c] : tris) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.push_back({a, ab, ca});
      next.push_back({ab, b, bc});
      next.push_back({ca, bc, c});
      next.push_back({ab, bc, ca});
    }
    tris = std::move(next);
  }
  for (const auto& f : tris) out.add_face({f[0], f[1], f[2]});
  return out;
}

std::pair<int, Eigen::Vector3d> MeshRefinement::locate(int triangle,
                                                       const Eigen::Vector3d& bary) const {
  const int per = 1 << (2 * levels);
  const int T = static_cast<int>(map_triangle.size()) / per;
  check_mesh_point(triangle, T, bary);
  Eigen::Vector3d l = bary;
  int index = triangle;
  for (int level = 0; level < levels; ++level) {
    // The child holding l and l in the child's corners (see the split's order).
    int child;
    if (l[0] >= 0.5)
      child = 0, l = Eigen::Vector3d(2 * l[0] - 1, 2 * l[1], 2 * l[2]);
    else if (l[1] >= 0.5)
      child = 1, l = Eigen::Vector3d(2 * l[0], 2 * l[1] - 1, 2 * l[2]);
    else if (l[2] >= 0.5)
      child = 2, l = Eigen::Vector3d(2 * l[0], 2 * l[1], 2 * l[2] - 1);
    else
      child = 3, l = Eigen::Vector3d(1 - 2 * l[2], 1 - 2 * l[0], 1 - 2 * l[1]);
    index = 4 * index + child;
  }
  // The refined mesh's face `index` as the map lists it (same vertices, maybe rotated).
  const int row = map_triangle[index];
  const int* face = &mesh.corner_vertex[mesh.face_start[index]];
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
    for (int q = 0; q < 3; ++q)
      if (map.triangles[row][q] == face[k]) out[q] = l[k];
  return {row, out};
}

MeshPointChart MeshRefinement::chart_point(const Atlas& atlas, int triangle,
                                           const Eigen::Vector3d& bary) const {
  const auto [row, b] = locate(triangle, bary);
  return mesh_point_chart(atlas, map, row, b);
}

std::optional<MeshRefinement> refine_component(const PolygonMesh& mesh, const ComponentMap& map,
                                               int levels, const MapOptions& options,
                                               std::string* failure) {
  MeshRefinement r;
  r.levels = levels;
  r.mesh = refine_triangles(map.triangles, map.vertex_ids, mesh.positions, levels);
  Parameterization p = parameterize(r.mesh, options);
  auto fail = [&](const std::string& why) -> std::optional<MeshRefinement> {
    if (failure) *failure = why;
    return std::nullopt;
  };
  if (p.components.size() != 1)
    return fail("the refined copy has " + std::to_string(p.components.size()) +
                " components, expected 1");
  r.map = std::move(p.components[0]);
  const std::string split = "with each triangle split into " + std::to_string(1 << (2 * levels));
  if (!r.map.bijective) return fail("the map is not bijective " + split + ": " + r.map.failure);
  if (r.map.manifold != map.manifold || r.map.genus != map.genus)
    return fail("the refined copy maps onto " + to_string(r.map.manifold) + " of genus " +
                std::to_string(r.map.genus) + ", the input onto " + to_string(map.manifold) +
                " of genus " + std::to_string(map.genus));
  r.map_triangle.assign(r.mesh.face_count(), -1);
  for (std::size_t t = 0; t < r.map.triangles.size(); ++t) {
    const int f = r.map.triangle_face[t];
    if (f >= 0 && f < r.mesh.face_count()) r.map_triangle[f] = static_cast<int>(t);
  }
  const int T = static_cast<int>(map.triangles.size()), per = 1 << (2 * levels);
  for (int f = 0; f < r.mesh.face_count(); ++f) {
    const int row = r.map_triangle[f];
    if (row < 0) return fail("refined triangle " + std::to_string(f) + " is not in the map");
    if (r.map.triangle_chart[row] < 0)
      return fail("triangle " + std::to_string(f / per) + " of " + std::to_string(T) +
                  " still has a piece in no single chart " + split);
  }
  return r;
}

ComponentMap induced_map(const ComponentMap& input, const MeshRefinement& refinement,
                         const Atlas& atlas) {
  const ComponentMap& r = refinement.map;
  ComponentMap out = input;
  out.manifold = r.manifold;
  out.genus = r.genus;
  out.charts = r.charts;
  out.bijective = r.bijective;
  out.flipped_faces = r.flipped_faces;
  out.faces_without_chart = 0;
  out.failure.clear();
  out.construction = r.construction;
  out.inverse = nullptr;
  out.chart_st.clear();
  // The refined mesh's first vertices are the input's, in vertex_ids order.
  std::map<int, int> refined_of;
  for (std::size_t i = 0; i < input.vertex_ids.size(); ++i)
    refined_of.emplace(input.vertex_ids[i], static_cast<int>(i));
  std::vector<Eigen::Vector3d> canonical(refinement.mesh.vertex_count(),
                                         Eigen::Vector3d::Constant(NAN));
  for (std::size_t i = 0; i < r.vertex_ids.size(); ++i)
    canonical[r.vertex_ids[i]] = r.vertex_canonical[i];
  for (std::size_t i = 0; i < input.vertex_ids.size(); ++i)
    out.vertex_canonical[i] = canonical[refined_of.at(input.vertex_ids[i])];
  const Eigen::Vector2d nan(NAN, NAN);
  for (std::size_t t = 0; t < input.triangles.size(); ++t) {
    const MeshPointChart centre =
        refinement.chart_point(atlas, static_cast<int>(t), Eigen::Vector3d::Constant(1.0 / 3));
    out.triangle_chart[t] = centre.chart;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = canonical[refined_of.at(input.triangles[t][k])];
      out.corner_canonical[t][k] = p;
      const auto jet = atlas.canonical_to_chart(centre.chart, p);
      out.corner_st[t][k] = jet ? jet->value : nan;
    }
  }
  return out;
}

}  // namespace manifold_uv
