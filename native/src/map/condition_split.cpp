#include "manifold_uv/map/condition_split.h"

#include <algorithm>
#include <string>
#include <utility>

#include "manifold_uv/error.h"
#include "manifold_uv/map/edge_split.h"

namespace manifold_uv {
namespace {

// Sides of the polygon each boundary vertex lies on: {s, s} inside side s, {s - 1, s} at
// corner s; {-1, -1} off the boundary.
std::vector<std::array<int, 2>> vertex_sides(const DiskMesh& disk,
                                             const std::vector<int>& corners) {
  const int nb = static_cast<int>(disk.boundary.size()), k = static_cast<int>(corners.size());
  if (k < 3)
    throw InputError("a convex polygon needs at least 3 corners, got " + std::to_string(k));
  for (int i = 0; i < k; ++i) {
    if (corners[i] < 0 || corners[i] >= nb)
      throw InputError("polygon corner " + std::to_string(i) + " is at loop position " +
                       std::to_string(corners[i]) + ", expected 0 to " + std::to_string(nb - 1));
    if (i > 0 && corners[i] <= corners[i - 1])
      throw InputError("polygon corners must be ascending loop positions, corner " +
                       std::to_string(i) + " is at " + std::to_string(corners[i]) + " after " +
                       std::to_string(corners[i - 1]));
  }
  std::vector<std::array<int, 2>> sides(disk.vertex_count(), {-1, -1});
  // Positions before corners[0] belong to the last side, which wraps round.
  int s = k - 1;
  for (int i = 0, next = 0; i < nb; ++i) {
    if (next < k && i == corners[next]) {
      sides[disk.boundary[i]] = {(next + k - 1) % k, next};
      s = next++;
    } else {
      sides[disk.boundary[i]] = {s, s};
    }
  }
  return sides;
}

bool share_side(const std::array<int, 2>& a, const std::array<int, 2>& b) {
  return a[0] == b[0] || a[0] == b[1] || a[1] == b[0] || a[1] == b[1];
}

}  // namespace

std::vector<std::array<int, 2>> dividing_edges(const DiskMesh& disk, const VertexStars& stars,
                                               const std::vector<int>& corners) {
  const auto sides = vertex_sides(disk, corners);
  std::vector<std::array<int, 2>> out;
  for (int a : disk.boundary) {
    // The first and last ring entries of a boundary vertex are its boundary edges.
    for (const int* it = stars.begin(a) + 1; it + 1 < stars.end(a); ++it) {
      const int b = *it;
      if (b > a && stars.on_boundary[b] && share_side(sides[a], sides[b])) out.push_back({a, b});
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

ConditionSplit condition_split(DiskMesh disk, const std::vector<int>& corners) {
  const VertexStars stars = vertex_stars(disk);
  const auto sides = vertex_sides(disk, corners);
  ConditionSplit out;
  for (const auto& t : disk.triangles) {
    const auto &a = sides[t[0]], &b = sides[t[1]], &c = sides[t[2]];
    if (a[0] < 0 || b[0] < 0 || c[0] < 0) continue;
    for (int s : a)
      if ((b[0] == s || b[1] == s) && (c[0] == s || c[1] == s)) {
        ++out.ears;
        break;
      }
  }
  const auto edges = dividing_edges(disk, stars, corners);
  out.dividing_edges = static_cast<int>(edges.size());
  // Moved when nothing is split: the disk of a 400k-triangle mesh is 60 MB.
  out.disk = edges.empty() ? std::move(disk) : split_edges(disk, edges);
  return out;
}

}  // namespace manifold_uv
