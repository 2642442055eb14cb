#include "manifold_uv/embed/tessellation.h"

#include <unordered_map>

#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/error.h"

namespace manifold_uv {

Tessellation tessellate(const Embedding& surface, const ComponentMap& map, int k,
                        const MeshRefinement* refinement) {
  if (k < 1)
    throw InputError("a tessellation needs at least 1 segment per edge, got " + std::to_string(k));
  const Atlas& atlas = surface.atlas();
  Tessellation out;
  // Shared points: mesh vertices by id, edge points by (lower id, higher id, steps from the
  // lower); interior points belong to one triangle. Lookups only, so the output order is the
  // traversal order whatever the hash.
  std::unordered_map<long long, int> vertex_point;
  std::unordered_map<long long, int> edge_point;
  std::vector<int> local((k + 1) * (k + 1));
  auto grid = [k](int i, int j) { return j * (k + 1) + i; };
  for (std::size_t t = 0; t < map.triangles.size(); ++t) {
    const int c = map.triangle_chart[t];
    if (c < 0 && !refinement)
      throw InputError("triangle " + std::to_string(t) +
                       " lies in no single chart: it cannot be tessellated");
    const auto& tri = map.triangles[t];
    for (int j = 0; j <= k; ++j)
      for (int i = 0; i + j <= k; ++i) {
        const int b[3] = {k - i - j, i, j};
        int* slot = nullptr;
        int nonzero = 0, first = -1, second = -1;
        for (int q = 0; q < 3; ++q)
          if (b[q] > 0) {
            ++nonzero;
            (first < 0 ? first : second) = q;
          }
        if (nonzero == 1) {
          auto [it, fresh] = vertex_point.try_emplace(tri[first], -1);
          slot = &it->second;
        } else if (nonzero == 2) {
          int lo = first, hi = second;
          if (tri[lo] > tri[hi]) std::swap(lo, hi);
          const long long key =
              (static_cast<long long>(tri[lo]) * (1LL << 31) + tri[hi]) * (k + 1) + b[lo];
          auto [it, fresh] = edge_point.try_emplace(key, -1);
          slot = &it->second;
        }
        if (slot && *slot >= 0) {
          local[grid(i, j)] = *slot;
          continue;
        }
        const Eigen::Vector3d bary(double(b[0]) / k, double(b[1]) / k, double(b[2]) / k);
        const MeshPointChart q = refinement
                                     ? refinement->chart_point(atlas, static_cast<int>(t), bary)
                                     : mesh_point_chart(atlas, map, static_cast<int>(t), bary);
        const SurfacePoint p = surface.point(q.chart, q.st);
        const int index = static_cast<int>(out.positions.size());
        out.positions.push_back(p.position);
        out.normals.push_back(p.normal);
        if (slot) *slot = index;
        local[grid(i, j)] = index;
      }
    for (int j = 0; j < k; ++j)
      for (int i = 0; i + j < k; ++i) {
        out.triangles.push_back({local[grid(i, j)], local[grid(i + 1, j)], local[grid(i, j + 1)]});
        if (i + j + 1 < k)
          out.triangles.push_back(
              {local[grid(i + 1, j)], local[grid(i + 1, j + 1)], local[grid(i, j + 1)]});
      }
  }
  return out;
}

}  // namespace manifold_uv
