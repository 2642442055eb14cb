#include "manifold_uv/embed/flat_points.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "manifold_uv/embed/mesh_point.h"
#include "manifold_uv/embed/spline_embedding.h"
#include "manifold_uv/error.h"

namespace manifold_uv {

ChartSpacing chart_spacing(const ChartSamples& samples) {
  std::vector<double> spacing;
  for (double a : samples.area)
    if (a > 0) spacing.push_back(std::sqrt(a));
  ChartSpacing r;
  if (spacing.empty()) return r;
  std::sort(spacing.begin(), spacing.end());
  r.typical = spacing[spacing.size() / 2];
  r.fine = spacing[spacing.size() * 5 / 100];
  r.uneven = spacing[spacing.size() * 95 / 100] / r.fine;
  return r;
}

int uneven_chart_intervals(const ChartSamples& samples, const ChartSpacing& spacing,
                           double samples_per_cell) {
  if (!is_uneven(spacing) || samples.st.empty() || !(spacing.fine > 0)) return 0;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (const Eigen::Vector2d& st : samples.st) lo = lo.cwiseMin(st), hi = hi.cwiseMax(st);
  const int plain = spline_intervals(samples.st.size(), samples_per_cell);
  const double cells = std::ceil((hi - lo).maxCoeff() / (kUnevenCellSpacing * spacing.fine));
  return static_cast<int>(std::clamp(cells, double(plain), double(kMaxSplineIntervals)));
}

void add_flat_points(const Atlas& atlas, const ComponentMap& map,
                     const std::vector<Eigen::Vector3d>& positions,
                     const std::vector<std::vector<int>>& sample_of,
                     const std::vector<ChartSpacing>& spacing, double far,
                     const std::vector<double>& cell, std::vector<ChartSamples>& samples) {
  const int charts = atlas.chart_count();
  const auto per_chart = [&](std::size_t size, const char* what) {
    if (size != static_cast<std::size_t>(charts))
      throw InputError("flat points need one " + std::string(what) + " per chart of the " +
                       std::to_string(charts) + "-chart atlas, got " + std::to_string(size));
  };
  per_chart(samples.size(), "sample set");
  per_chart(sample_of.size(), "sample index array");
  per_chart(spacing.size(), "spacing");
  per_chart(cell.size(), "cell size");
  for (int c = 0; c < charts; ++c)
    if (sample_of[c].size() != positions.size())
      throw InputError("flat points need chart " + std::to_string(c) +
                       "'s sample index for each of the " + std::to_string(positions.size()) +
                       " mesh positions, got " + std::to_string(sample_of[c].size()));
  for (std::size_t t = 0; t < map.triangles.size(); ++t) {
    if (map.triangle_chart[t] < 0) continue;
    const auto& tri = map.triangles[t];
    const auto& q = map.corner_st[t];
    const Eigen::Vector2d e1 = q[1] - q[0], e2 = q[2] - q[0];
    const double area = std::abs(e1.x() * e2.y() - e1.y() * e2.x()) / 2;
    const double size = std::max({e1.norm(), e2.norm(), (q[2] - q[1]).norm()});
    std::vector<std::pair<int, double>> flat;  // chart, weight
    int steps = 0;
    for (int c = 0; c < charts; ++c) {
      const int held =
          (sample_of[c][tri[0]] >= 0) + (sample_of[c][tri[1]] >= 0) + (sample_of[c][tri[2]] >= 0);
      if (held == 0 || !is_uneven(spacing[c])) continue;
      const bool far_apart = size > far * spacing[c].typical;
      const bool wide = cell[c] > 0 && size > cell[c];
      if (!far_apart && !wide) continue;
      // Beside a vertex in every cell the facets weigh less (the fit follows the vertices first).
      const double weight = cell[c] > 0 ? kFlatWeight : 1.0;
      flat.emplace_back(c, weight * (held == 3 ? 1.0 : kFlatBorderWeight));
      if (far_apart) steps = std::max(steps, kFlatSteps);
      if (wide)
        steps = std::max(steps, static_cast<int>(std::ceil(kFlatPointsPerCell * size / cell[c])));
    }
    if (flat.empty()) continue;
    steps = std::clamp(steps, 2, kMaxFlatSteps);
    const double share = area / ((steps + 1) * (steps + 2) / 2);
    for (int j = 0; j <= steps; ++j)
      for (int i = 0; i + j <= steps; ++i) {
        const Eigen::Vector3d bary(double(steps - i - j) / steps, double(i) / steps,
                                   double(j) / steps);
        MeshPointChart p;
        try {
          p = mesh_point_chart(atlas, map, static_cast<int>(t), bary);
        } catch (const InputError&) {
          continue;  // a point of a huge triangle that no chart holding its corners holds
        }
        const Eigen::Vector3d position =
            bary[0] * positions[tri[0]] + bary[1] * positions[tri[1]] + bary[2] * positions[tri[2]];
        for (const auto& [c, weight] : flat) {
          std::optional<Eigen::Vector2d> st;
          if (c == p.chart)
            st = p.st;
          else if (const auto psi = atlas.transition(p.chart, c, p.st))
            st = psi->value;
          if (!st) continue;
          samples[c].extra_st.push_back(*st);
          samples[c].extra_position.push_back(position);
          samples[c].extra_area.push_back(weight * share);
        }
      }
  }
}

}  // namespace manifold_uv
