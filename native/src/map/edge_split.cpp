#include "manifold_uv/map/edge_split.h"

#include <algorithm>
#include <string>

#include "manifold_uv/error.h"

namespace manifold_uv {

DiskMesh split_edges(const DiskMesh& disk, std::vector<std::array<int, 2>> edges) {
  for (auto& e : edges) {
    if (e[0] > e[1]) std::swap(e[0], e[1]);
    if (e[0] < 0 || e[1] >= disk.vertex_count() || e[0] == e[1])
      throw InputError("cannot split (" + std::to_string(e[0]) + ", " + std::to_string(e[1]) +
                       "): expected two distinct vertices of the disk");
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  DiskMesh out;
  out.positions = disk.positions;
  out.vertex_input = disk.vertex_input;
  out.vertex_parents = disk.vertex_parents;
  const int first_new = disk.vertex_count();
  for (const auto& [a, b] : edges) {
    out.positions.push_back(0.5 * (disk.positions[a] + disk.positions[b]));
    out.vertex_input.push_back(-1);
    out.vertex_parents.push_back({a, b});
  }
  std::vector<char> used(edges.size(), 0);
  auto midpoint = [&](int a, int b) {
    const std::array<int, 2> key{std::min(a, b), std::max(a, b)};
    auto it = std::lower_bound(edges.begin(), edges.end(), key);
    if (it == edges.end() || *it != key) return -1;
    used[it - edges.begin()] = 1;
    return first_new + static_cast<int>(it - edges.begin());
  };

  const std::size_t capacity = disk.triangles.size() + 3 * edges.size();
  out.triangles.reserve(capacity);
  out.triangle_input.reserve(capacity);
  out.triangle_bary.reserve(capacity);
  for (int t = 0; t < disk.triangle_count(); ++t) {
    const auto& tri = disk.triangles[t];
    const auto& bary = disk.triangle_bary[t];
    std::array<int, 3> mid;
    int count = 0;
    for (int k = 0; k < 3; ++k) count += (mid[k] = midpoint(tri[k], tri[(k + 1) % 3])) >= 0;
    // Rotate so that the split edges come first: edge k runs from corner k to corner k + 1.
    int r = 0;
    if (count == 1)
      while (mid[r] < 0) ++r;
    if (count == 2)
      while (mid[(r + 2) % 3] >= 0) ++r;
    std::array<int, 3> v, m;
    std::array<Eigen::Vector3d, 3> b, bm;
    for (int k = 0; k < 3; ++k) {
      v[k] = tri[(k + r) % 3];
      m[k] = mid[(k + r) % 3];
      b[k] = bary[(k + r) % 3];
    }
    for (int k = 0; k < 3; ++k) bm[k] = 0.5 * (b[k] + b[(k + 1) % 3]);
    auto piece = [&](int i0, const Eigen::Vector3d& b0, int i1, const Eigen::Vector3d& b1, int i2,
                     const Eigen::Vector3d& b2) {
      out.triangles.push_back({i0, i1, i2});
      out.triangle_input.push_back(disk.triangle_input[t]);
      out.triangle_bary.push_back({b0, b1, b2});
    };
    if (count == 0) {
      piece(v[0], b[0], v[1], b[1], v[2], b[2]);
    } else if (count == 1) {
      piece(v[0], b[0], m[0], bm[0], v[2], b[2]);
      piece(m[0], bm[0], v[1], b[1], v[2], b[2]);
    } else if (count == 2) {
      piece(m[0], bm[0], v[1], b[1], m[1], bm[1]);
      piece(v[0], b[0], m[0], bm[0], m[1], bm[1]);
      piece(v[0], b[0], m[1], bm[1], v[2], b[2]);
    } else {
      piece(v[0], b[0], m[0], bm[0], m[2], bm[2]);
      piece(m[0], bm[0], v[1], b[1], m[1], bm[1]);
      piece(m[2], bm[2], m[1], bm[1], v[2], b[2]);
      piece(m[0], bm[0], m[1], bm[1], m[2], bm[2]);
    }
  }
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (!used[i])
      throw InputError("cannot split (" + std::to_string(edges[i][0]) + ", " +
                       std::to_string(edges[i][1]) + "): it is not an edge of the disk");

  const int nb = static_cast<int>(disk.boundary.size());
  for (int i = 0; i < nb; ++i) {
    const int a = disk.boundary[i], c = disk.boundary[(i + 1) % nb];
    out.boundary.push_back(a);
    const int m = midpoint(a, c);
    if (m >= 0) out.boundary.push_back(m);
  }
  return out;
}

}  // namespace manifold_uv
