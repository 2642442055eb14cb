#include "manifold_uv/surface/curvature_segmentation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "manifold_uv/error.h"

namespace manifold_uv {

namespace {

// Faces sharing an edge, each list ascending.
std::vector<std::vector<int>> face_neighbours(const PolygonMesh& mesh) {
  std::vector<std::tuple<int, int, int>> edges;
  for (int f = 0; f < mesh.face_count(); ++f)
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k) {
      const int next = k + 1 < mesh.face_start[f + 1] ? k + 1 : mesh.face_start[f];
      const int a = mesh.corner_vertex[k], b = mesh.corner_vertex[next];
      edges.emplace_back(std::min(a, b), std::max(a, b), f);
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::vector<int>> out(mesh.face_count());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i]))
      ++j;
    for (std::size_t x = i; x < j; ++x)
      for (std::size_t y = i; y < j; ++y)
        if (std::get<2>(edges[x]) != std::get<2>(edges[y]))
          out[std::get<2>(edges[x])].push_back(std::get<2>(edges[y]));
    i = j;
  }
  for (auto& n : out) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  return out;
}

}  // namespace

Segmentation segment_by_curvature(const PolygonMesh& mesh, const std::vector<double>& K,
                                  const std::vector<double>& area, const SegmentOptions& o) {
  const int nf = mesh.face_count();
  if (static_cast<int>(K.size()) != nf || static_cast<int>(area.size()) != nf)
    throw InputError("segmentation needs one curvature and one area per face: " +
                     std::to_string(nf) + " faces, got " + std::to_string(K.size()) +
                     " curvatures and " + std::to_string(area.size()) + " areas");
  if (o.classes < 1)
    throw InputError("segmentation needs at least 1 class, got " + std::to_string(o.classes));
  if (!(o.contrast >= 0))
    throw InputError("the segmentation contrast must not be negative, got " +
                     std::to_string(o.contrast));
  if (!(o.min_area_fraction >= 0 && o.min_area_fraction < 1))
    throw InputError("the smallest segment's area fraction must lie in [0, 1), got " +
                     std::to_string(o.min_area_fraction));
  double total = 0;
  for (int f = 0; f < nf; ++f) {
    if (!std::isfinite(K[f]))
      throw InputError("face " + std::to_string(f) +
                       " has a Gaussian curvature that is not finite");
    if (!(area[f] >= 0) || !std::isfinite(area[f]))
      throw InputError("face " + std::to_string(f) + " has an area that is negative or not finite");
    total += area[f];
  }
  if (!(total > 0)) throw InputError("segmentation needs faces of positive total area");

  Segmentation s;
  // Area-weighted quantiles.
  std::vector<int> order(nf);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::tie(K[a], a) < std::tie(K[b], b); });
  auto quantile = [&](double q) {
    double running = 0;
    for (int f : order) {
      running += area[f];
      if (running >= q * total) return K[f];
    }
    return K[order.back()];
  };
  double mean_abs = 0;
  for (int f = 0; f < nf; ++f) mean_abs += area[f] * std::abs(K[f]);
  const double gap = o.contrast * mean_abs / total, low = quantile(0.05), high = quantile(0.95);
  double last = low;
  for (int k = 1; k < o.classes; ++k) {
    const double t = quantile(static_cast<double>(k) / o.classes);
    if (t - last < gap || high - t < gap) continue;
    s.thresholds.push_back(t);
    last = t;
  }
  if (K[order.front()] < 0 && K[order.back()] > 0) s.thresholds.push_back(0.0);
  std::sort(s.thresholds.begin(), s.thresholds.end());
  s.thresholds.erase(std::unique(s.thresholds.begin(), s.thresholds.end()), s.thresholds.end());
  std::vector<int> cls(nf);
  for (int f = 0; f < nf; ++f)
    cls[f] = static_cast<int>(std::upper_bound(s.thresholds.begin(), s.thresholds.end(), K[f]) -
                              s.thresholds.begin());

  // Connected regions of one class.
  const auto adj = face_neighbours(mesh);
  std::vector<int> region(nf, -1);
  int regions = 0;
  for (int f = 0; f < nf; ++f) {
    if (region[f] >= 0) continue;
    std::vector<int> stack{f};
    region[f] = regions;
    while (!stack.empty()) {
      const int g = stack.back();
      stack.pop_back();
      for (int h : adj[g])
        if (region[h] < 0 && cls[h] == cls[f]) {
          region[h] = regions;
          stack.push_back(h);
        }
    }
    ++regions;
  }

  // Merge small regions, smallest first, into the neighbour of the nearest mean K.
  std::vector<int> parent(regions);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int r) {
    while (parent[r] != r) r = parent[r] = parent[parent[r]];
    return r;
  };
  std::vector<char> isolated(regions, 0);
  for (;;) {
    std::vector<double> ra(regions, 0.0), rk(regions, 0.0);
    for (int f = 0; f < nf; ++f) {
      ra[root(region[f])] += area[f];
      rk[root(region[f])] += area[f] * K[f];
    }
    int small = -1;
    for (int r = 0; r < regions; ++r)
      if (root(r) == r && !isolated[r] && ra[r] < o.min_area_fraction * total &&
          (small < 0 || ra[r] < ra[small]))
        small = r;
    if (small < 0) break;
    const double mean = ra[small] > 0 ? rk[small] / ra[small] : 0;
    int target = -1;
    double best = 0;
    for (int f = 0; f < nf; ++f) {
      if (root(region[f]) != small) continue;
      for (int h : adj[f]) {
        const int r = root(region[h]);
        if (r == small) continue;
        const double other = ra[r] > 0 ? rk[r] / ra[r] : 0;
        // Never across K = 0 while a neighbour of the same sign exists.
        const double diff = std::abs(other - mean) + ((other > 0) != (mean > 0) ? 1e150 : 0.0);
        if (target < 0 || diff < best || (diff == best && r < target)) {
          target = r;
          best = diff;
        }
      }
    }
    if (target < 0) {  // a whole small mesh component: it stays a segment of its own
      isolated[small] = 1;
      continue;
    }
    parent[small] = target;
  }
  std::vector<int> label(regions, -1);
  s.face_segment.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const int r = root(region[f]);
    if (label[r] < 0) {
      label[r] = s.segments++;
      s.segment_gaussian.push_back(0);
      s.segment_area.push_back(0);
    }
    s.face_segment[f] = label[r];
    s.segment_gaussian[label[r]] += area[f] * K[f];
    s.segment_area[label[r]] += area[f];
  }
  for (int r = 0; r < s.segments; ++r)
    if (s.segment_area[r] > 0) s.segment_gaussian[r] /= s.segment_area[r];
  return s;
}

void face_curvature(const PolygonMesh& mesh, const MeshEmbedding& embedding,
                    std::vector<double>& face_gaussian, std::vector<double>& face_area) {
  face_gaussian.assign(mesh.face_count(), 0.0);
  face_area.assign(mesh.face_count(), 0.0);
  std::vector<double> weight(mesh.face_count(), 0.0);
  for (std::size_t c = 0; c < embedding.components.size(); ++c) {
    const ComponentEmbedding& e = embedding.components[c];
    if (!e.surface)
      throw InputError("component " + std::to_string(c) + " has no smooth surface: " + e.failure);
    for (std::size_t t = 0; t < e.map.triangles.size(); ++t) {
      const auto& tri = e.map.triangles[t];
      const double a = 0.5 * (mesh.positions[tri[1]] - mesh.positions[tri[0]])
                                 .cross(mesh.positions[tri[2]] - mesh.positions[tri[0]])
                                 .norm();
      const int f = e.map.triangle_face[t];
      face_area[f] += a;
      if (e.map.triangle_chart[t] < 0) continue;
      const double k = e.evaluate(static_cast<int>(t), Eigen::Vector3d::Constant(1.0 / 3)).gaussian;
      if (!std::isfinite(k)) continue;
      // Degenerate triangles still carry their face's curvature.
      const double w = std::max(a, 1e-300);
      face_gaussian[f] += w * k;
      weight[f] += w;
    }
  }
  for (int f = 0; f < mesh.face_count(); ++f)
    if (weight[f] > 0) face_gaussian[f] /= weight[f];
}

}  // namespace manifold_uv
