#include "manifold_uv/embed/flat_points.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "manifold_uv/embed/mesh_point.h"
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
  r.uneven = spacing[spacing.size() * 95 / 100] / spacing[spacing.size() * 5 / 100];
  return r;
}

void add_flat_points(const Atlas& atlas, const ComponentMap& map,
                     const std::vector<Eigen::Vector3d>& positions,
                     const std::vector<std::vector<int>>& sample_of,
                     const std::vector<ChartSpacing>& spacing, double far,
                     std::vector<ChartSamples>& samples) {
  const int charts = static_cast<int>(samples.size());
  constexpr int kPoints = (kFlatSteps + 1) * (kFlatSteps + 2) / 2;
  for (std::size_t t = 0; t < map.triangles.size(); ++t) {
    if (map.triangle_chart[t] < 0) continue;
    const auto& tri = map.triangles[t];
    const auto& q = map.corner_st[t];
    const Eigen::Vector2d e1 = q[1] - q[0], e2 = q[2] - q[0];
    const double area = std::abs(e1.x() * e2.y() - e1.y() * e2.x()) / 2;
    const double size = std::max({e1.norm(), e2.norm(), (q[2] - q[1]).norm()});
    std::vector<std::pair<int, double>> flat;  // chart, weight
    for (int c = 0; c < charts; ++c) {
      const int held =
          (sample_of[c][tri[0]] >= 0) + (sample_of[c][tri[1]] >= 0) + (sample_of[c][tri[2]] >= 0);
      if (held > 0 && spacing[c].uneven >= kUnevenSpacing && size > far * spacing[c].typical)
        flat.emplace_back(c, held == 3 ? 1.0 : kFlatBorderWeight);
    }
    if (flat.empty()) continue;
    const double share = area / kPoints;
    for (int j = 0; j <= kFlatSteps; ++j)
      for (int i = 0; i + j <= kFlatSteps; ++i) {
        const Eigen::Vector3d bary(double(kFlatSteps - i - j) / kFlatSteps, double(i) / kFlatSteps,
                                   double(j) / kFlatSteps);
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
