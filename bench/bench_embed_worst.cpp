// Where the spline surface misses a real mesh most (issue #6): the worst vertices of the fit,
// each with the chart that evaluates it, every chart holding it (its normalised blend weight,
// the miss of that chart's own embedding E_c alone, whether the chart is unevenly sampled),
// the vertex's local spacing against the chart's median, and its distance to the chart's
// border. Prints figures; not a test.
//   bench_embed_worst MESH [COUNT]
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>

#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/io/mesh_io.h"

using namespace manifold_uv;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_embed_worst MESH [COUNT]\n");
    return 2;
  }
  const int shown = argc > 2 ? std::atoi(argv[2]) : 12;
  const PolygonMesh mesh = read_mesh(argv[1]);
  const double diagonal = bounding_diagonal(mesh);
  EmbedOptions options;
  const MeshEmbedding m = embed(mesh, options);
  const ComponentEmbedding& e = m.components.at(0);
  if (!e.surface) {
    std::printf("no surface: %s\n", e.failure.c_str());
    return 1;
  }
  std::printf("%s: %zu triangles, vertex_error max %.10e rms %.10e, area %.10e, %.2f s\n", argv[1],
              e.map.triangles.size(), e.vertex_error_max, e.vertex_error_rms, e.area, e.seconds);
  // The mesh's own area and the share of interior points whose normal opposes the mesh's.
  double flat = 0;
  long long samples = 0, flipped = 0;
  for (std::size_t t = 0; t < e.map.triangles.size(); ++t) {
    const auto& tri = e.map.triangles[t];
    const Eigen::Vector3d n = (mesh.positions[tri[1]] - mesh.positions[tri[0]])
                                  .cross(mesh.positions[tri[2]] - mesh.positions[tri[0]]);
    flat += 0.5 * n.norm();
    for (int j = 1; j < 4; ++j)
      for (int i = 1; i + j < 4; ++i) {
        const Eigen::Vector3d bary(double(4 - i - j) / 4, double(i) / 4, double(j) / 4);
        flipped += e.evaluate(static_cast<int>(t), bary).normal.dot(n) < 0;
        ++samples;
      }
  }
  std::printf("area ratio %.4f, normals flipped %.2f%%, distance rms %.3e max %.3e\n",
              e.area / flat, 100.0 * flipped / samples,
              e.opensubdiv ? e.opensubdiv->distance_rms : NAN,
              e.opensubdiv ? e.opensubdiv->distance_max : NAN);
  {
    // The worst triangle centroids against the limit, beside the flat centroid's own distance
    // from the limit and the triangle's longest edge (all over the diagonal).
    const LimitSurface limit(mesh);
    std::vector<Eigen::Vector3d> smooth, facet;
    for (std::size_t t = 0; t < e.map.triangles.size(); ++t) {
      const auto& tri = e.map.triangles[t];
      smooth.push_back(
          e.evaluate(static_cast<int>(t), Eigen::Vector3d::Constant(1.0 / 3)).position);
      facet.push_back((mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) /
                      3);
    }
    const auto a = limit.closest_points(smooth), b = limit.closest_points(facet);
    std::vector<std::pair<double, int>> order;
    for (std::size_t t = 0; t < a.size(); ++t)
      order.push_back({a[t].distance, static_cast<int>(t)});
    std::sort(order.rbegin(), order.rend());
    for (int k = 0; k < 5 && k < static_cast<int>(order.size()); ++k) {
      const int t = order[k].second;
      const auto& tri = e.map.triangles[t];
      double longest = 0;
      for (int i = 0; i < 3; ++i)
        longest =
            std::max(longest, (mesh.positions[tri[i]] - mesh.positions[tri[(i + 1) % 3]]).norm());
      std::printf("triangle %d (chart %d): smooth %.3e, facet %.3e, edge %.3e, smooth-facet %.3e\n",
                  t, e.map.triangle_chart[t], a[t].distance / diagonal, b[t].distance / diagonal,
                  longest / diagonal, (smooth[t] - facet[t]).norm() / diagonal);
    }
  }
  const Atlas& atlas = e.surface->atlas();
  const int charts = atlas.chart_count();
  // Per vertex and chart: its chart coordinates and √(area share) in the chart.
  const int nv = mesh.vertex_count();
  std::vector<int> row(nv, -1);
  for (std::size_t i = 0; i < e.map.vertex_ids.size(); ++i) row[e.map.vertex_ids[i]] = i;
  std::vector<std::vector<double>> share(charts, std::vector<double>(nv, 0.0));
  for (std::size_t t = 0; t < e.map.triangles.size(); ++t)
    for (int c = 0; c < charts; ++c) {
      Eigen::Vector2d p[3];
      bool held = true;
      for (int k = 0; k < 3; ++k) {
        p[k] = {e.map.chart_st[((t * 3 + k) * charts + c) * 2],
                e.map.chart_st[((t * 3 + k) * charts + c) * 2 + 1]};
        held = held && p[k].allFinite();
      }
      if (!held) continue;
      const Eigen::Vector2d e1 = p[1] - p[0], e2 = p[2] - p[0];
      const double a = std::abs(e1.x() * e2.y() - e1.y() * e2.x()) / 6;
      for (int k = 0; k < 3; ++k) share[c][e.map.triangles[t][k]] += a;
    }
  std::vector<double> median(charts, 0), uneven(charts, 0);
  for (int c = 0; c < charts; ++c) {
    std::vector<double> s;
    for (double a : share[c])
      if (a > 0) s.push_back(std::sqrt(a));
    if (s.empty()) continue;
    std::sort(s.begin(), s.end());
    median[c] = s[s.size() / 2];
    uneven[c] = s[s.size() * 95 / 100] / s[s.size() * 5 / 100];
    std::printf("chart %d: %zu vertices, uneven %.2f\n", c, s.size(), uneven[c]);
  }
  // Worst vertices through their first triangle.
  std::vector<int> first(nv, -1), corner(nv, -1);
  for (std::size_t t = 0; t < e.map.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (first[e.map.triangles[t][k]] < 0)
        first[e.map.triangles[t][k]] = t, corner[e.map.triangles[t][k]] = k;
  std::vector<std::pair<double, int>> errors;
  for (int v = 0; v < nv; ++v) {
    if (first[v] < 0) continue;
    const Eigen::Vector3d p = e.evaluate(first[v], Eigen::Vector3d::Unit(corner[v])).position;
    errors.push_back({(p - mesh.positions[v]).norm() / diagonal, v});
  }
  std::sort(errors.rbegin(), errors.rend());
  for (int k = 0; k < shown && k < static_cast<int>(errors.size()); ++k) {
    const int v = errors[k].second;
    const ChartPoint cp = e.chart_point(first[v], Eigen::Vector3d::Unit(corner[v]));
    std::printf("vertex %d: error %.3e (chart %d)\n", v, errors[k].first, cp.chart);
    const Eigen::Vector3d P = e.map.vertex_canonical[row[v]];
    double total = 0;
    std::vector<std::pair<int, double>> held;
    for (int c = 0; c < charts; ++c)
      if (const auto jet = atlas.canonical_to_chart(c, P)) {
        const double w = atlas.proto_blend(c, jet->value).value[0];
        held.push_back({c, w});
        total += w;
      }
    for (const auto& [c, w] : held) {
      const auto jet = atlas.canonical_to_chart(c, P);
      const ChartEmbedding* E = e.surface->chart_embedding(c);
      const double own =
          E ? (E->evaluate(jet->value).value - mesh.positions[v]).norm() / diagonal : NAN;
      std::printf(
          "   chart %d: st (%.4f, %.4f) blend %.3f, E_c alone %.3e, spacing/median %.3f, uneven "
          "%.2f, partition %d\n",
          c, jet->value.x(), jet->value.y(), w / total, own,
          share[c][v] > 0 ? std::sqrt(share[c][v]) / median[c] : 0.0, uneven[c],
          atlas.in_partition(c, jet->value) ? 1 : 0);
    }
  }
  return 0;
}
