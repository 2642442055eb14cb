#include "manifold_uv/surface/surface_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "manifold_uv/error.h"

namespace manifold_uv {

namespace {

// Gauss–Legendre nodes and weights on [0, 1] for 2 to 5 nodes.
struct Rule {
  std::array<double, 5> x, w;
};
const Rule& rule(int nodes) {
  static const std::array<Rule, 4> rules = {{
      {{0.2113248654051871, 0.7886751345948129}, {0.5, 0.5}},
      {{0.1127016653792583, 0.5, 0.8872983346207417}, {5.0 / 18, 8.0 / 18, 5.0 / 18}},
      {{0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263},
       {0.1739274225687269, 0.3260725774312731, 0.3260725774312731, 0.1739274225687269}},
      {{0.0469100770306680, 0.2307653449471585, 0.5, 0.7692346550528415, 0.9530899229693320},
       {0.1184634425280945, 0.2393143352496832, 0.2844444444444444, 0.2393143352496832,
        0.1184634425280945}},
  }};
  return rules[nodes - 2];
}

}  // namespace

double segment_length(const Embedding& surface, int c, const Eigen::Vector2d& a,
                      const Eigen::Vector2d& b, int nodes) {
  if (nodes < 2 || nodes > 5)
    throw InputError("segment_length takes 2 to 5 quadrature nodes, got " + std::to_string(nodes));
  const Eigen::Vector2d delta = b - a;
  if (delta.squaredNorm() == 0.0) return 0.0;
  const Rule& r = rule(nodes);
  // Long segments (waypoint legs) in pieces of at most a tenth of a chart.
  const int pieces = std::max(1, static_cast<int>(std::ceil(delta.norm() / 0.1)));
  double length = 0;
  for (int piece = 0; piece < pieces; ++piece)
    for (int k = 0; k < nodes; ++k) {
      const ChartJet<3> jet = surface.jet(c, a + (piece + r.x[k]) / pieces * delta);
      length += r.w[k] * (jet.d * delta).norm() / pieces;
    }
  return length;
}

SurfaceDistance::SurfaceDistance(const Embedding& surface, int waypoints_per_side)
    : surface_(surface) {
  if (waypoints_per_side < 1)
    throw InputError("a surface distance needs at least 1 waypoint per chart side, got " +
                     std::to_string(waypoints_per_side));
  const Atlas& atlas = surface.atlas();
  const double lo = atlas.kind() == ManifoldKind::n_torus ? -0.5 : 0.0;
  for (int c = 0; c < atlas.chart_count(); ++c)
    for (int j = 0; j < waypoints_per_side; ++j)
      for (int i = 0; i < waypoints_per_side; ++i) {
        const Eigen::Vector2d st(lo + (i + 0.5) / waypoints_per_side,
                                 lo + (j + 0.5) / waypoints_per_side);
        if (!atlas.in_chart(c, st)) continue;
        try {
          waypoints_.push_back(surface_sample(surface, {c, st}));
        } catch (const InputError&) {
          // A chart without a fitted neighbourhood there: no waypoint.
        }
      }
}

bool SurfaceDistance::shared_chart_length(const SurfaceSample& a, const SurfaceSample& b,
                                          double& length) const {
  int best = -1;
  double shortest = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d *best_a = nullptr, *best_b = nullptr;
  for (const ChartPoint& p : a.charts) {
    const Eigen::Vector2d* q = coordinates_in(b, p.chart);
    if (!q) continue;
    const double l = (*q - p.st).norm();
    if (l < shortest) {
      shortest = l;
      best = p.chart;
      best_a = &p.st;
      best_b = q;
    }
  }
  if (best < 0) return false;
  length = segment_length(surface_, best, *best_a, *best_b);
  return true;
}

double SurfaceDistance::operator()(const SurfaceSample& a, const SurfaceSample& b) const {
  double length;
  if (shared_chart_length(a, b, length)) return length;
  double best = std::numeric_limits<double>::infinity();
  for (const SurfaceSample& w : waypoints_) {
    double first, second;
    // Bound by the chord first: the surface path is at least as long.
    if ((a.position - w.position).norm() + (w.position - b.position).norm() >= best) continue;
    if (!shared_chart_length(a, w, first) || !shared_chart_length(w, b, second)) continue;
    best = std::min(best, first + second);
  }
  return best;
}

}  // namespace manifold_uv
