#include "manifold_uv/map/chart_fit_relax.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/map/n_torus_map.h"

namespace manifold_uv {
namespace {

bool inside_disk(Complex z) {
  return std::isfinite(z.real()) && std::isfinite(z.imag()) && std::norm(z) < 1;
}

// The LFT taking the copy z's points to chart c's coordinates (see n_torus_chart_excess).
bool chart_frame(const NTorusAtlas& atlas, const std::array<Complex, 3>& z, int c, Lft& back) {
  const FundamentalPolygon& polygon = atlas.polygon();
  const Complex centre = klein_to_poincare(
      (poincare_to_klein(z[0]) + poincare_to_klein(z[1]) + poincare_to_klein(z[2])) / 3.0);
  const Complex r = polygon.reduction(centre)(centre);
  const auto jet = atlas.canonical_to_chart(c, {r.real(), r.imag(), 0.0});
  if (!jet) return false;
  const Lft& cover = atlas.chart_cover(c);
  const Complex w = cover(to_complex(jet->value));
  // centre -> its representative -> the chart's copy w -> the chart.
  const Lft deck = (polygon.reduction(w).inverse() * polygon.reduction(centre)).normalized();
  back = (cover.inverse() * deck).normalized();
  return true;
}

// The smallest corner angle of the geodesic triangle (Poincaré angles, the model is conformal).
double smallest_angle(const std::array<Complex, 3>& z) {
  double out = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const Lft m = to_origin(z[k]);
    out = std::min(out, std::abs(std::arg(m(z[(k + 2) % 3]) / m(z[(k + 1) % 3]))));
  }
  return out;
}

bool positive(const std::array<Complex, 3>& z) {
  return klein_signed_area2(z[0], z[1], z[2]) > 0 && hyperbolic_triangle_area(z[0], z[1], z[2]) > 0;
}

}  // namespace

double n_torus_chart_excess(const NTorusAtlas& atlas, const std::array<Complex, 3>& z, int c,
                            std::array<Eigen::Vector2d, 3>& st) {
  Lft back;
  if (!chart_frame(atlas, z, c, back)) return INFINITY;
  const bool disk = atlas.chart_shape(c) == ChartShape::disk;
  // In the chart's own Poincaré frame w = scale · st the chart's centre is at 0, so
  // 2 artanh(scale · |st|) is a hyperbolic distance from it (the squares' max norm a monotone
  // stand-in): a far corner costs in proportion, where |st| itself saturates below 1 / scale.
  const double scale = disk ? atlas.disk_scale() : atlas.edge_scale();
  double excess = -INFINITY;
  for (int k = 0; k < 3; ++k) {
    st[k] = to_vector(back(z[k]));
    const double r = scale * (disk ? st[k].norm() : st[k].cwiseAbs().maxCoeff());
    if (!std::isfinite(r) || r >= 1) return INFINITY;
    excess = std::max(excess, 2 * (std::atanh(r) - std::atanh(0.5 * scale)));
  }
  return excess;
}

double n_torus_chart_excess(const NTorusAtlas& atlas, const std::array<Complex, 3>& z, int* chart) {
  double best = INFINITY;
  if (chart) *chart = -1;
  std::array<Eigen::Vector2d, 3> st;
  for (int c = 0; c < atlas.chart_count(); ++c) {
    const double e = n_torus_chart_excess(atlas, z, c, st);
    if (e < best) {
      best = e;
      if (chart) *chart = c;
    }
  }
  return best;
}

ChartFitReport chart_fit_relax(const NTorusAtlas& atlas,
                               const std::vector<std::array<int, 3>>& triangles,
                               std::vector<LiftedEdge>& edges,
                               std::vector<std::array<Lft, 2>>& corner_lift,
                               std::vector<Complex>& p, const ChartFitOptions& options) {
  const int T = static_cast<int>(triangles.size()), V = static_cast<int>(p.size());
  if (corner_lift.size() != triangles.size())
    throw InputError("the chart fit needs one pair of corner lifts per triangle, got " +
                     std::to_string(corner_lift.size()) + " for " + std::to_string(T) +
                     " triangles");
  for (int v = 0; v < V; ++v)
    if (!inside_disk(p[v]))
      throw InputError("the chart fit needs points in the open Poincaré disk, vertex " +
                       std::to_string(v) + " is not");
  // Each triangle corner's edge (the one to the next corner), as an index into edges.
  std::vector<std::array<int, 3>> face_edge(T);
  {
    std::map<std::pair<int, int>, int> forward;
    int next = 0;
    for (int t = 0; t < T; ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
        if (a < 0 || a >= V || b < 0 || b >= V || a == b)
          throw InputError("the chart fit's triangle " + std::to_string(t) +
                           " names a vertex out of range 0…" + std::to_string(V - 1) +
                           " or the same vertex twice");
        if (a > b) continue;
        if (next >= static_cast<int>(edges.size()) || edges[next].a != a || edges[next].b != b)
          throw InputError("the chart fit's edge " + std::to_string(next) + " should join " +
                           std::to_string(a) + " to " + std::to_string(b) + " (triangle " +
                           std::to_string(t) + "), as n_torus_map lists them");
        if (!forward.emplace(std::make_pair(a, b), next).second)
          throw InputError("the chart fit's triangles are not an oriented manifold: the edge " +
                           std::to_string(a) + " -> " + std::to_string(b) + " appears twice");
        face_edge[t][k] = next++;
      }
    for (int t = 0; t < T; ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
        if (a < b) continue;
        const auto e = forward.find({b, a});
        if (e == forward.end())
          throw InputError("the chart fit's triangles are not closed: the edge " +
                           std::to_string(b) + " -> " + std::to_string(a) + " of triangle " +
                           std::to_string(t) + "'s neighbour is missing");
        face_edge[t][k] = e->second;
      }
    if (next != static_cast<int>(edges.size()))
      throw InputError("the chart fit got " + std::to_string(edges.size()) + " edges, the " +
                       "triangles have " + std::to_string(next));
  }

  ChartFitReport report;
  auto copy = [&](const std::vector<Complex>& q, const std::vector<std::array<Lft, 2>>& lift,
                  int t) {
    const auto& v = triangles[t];
    return std::array<Complex, 3>{q[v[0]], lift[t][0](q[v[1]]), lift[t][1](q[v[2]])};
  };
  std::vector<double> excess(T);
  // Faces held by no chart (their excess into `out`), or -1 when a triangle is not positive.
  auto misses = [&](const std::vector<Complex>& q, const std::vector<std::array<Lft, 2>>& lift,
                    std::vector<double>& out) {
    int n = 0;
    for (int t = 0; t < T; ++t) {
      const auto z = copy(q, lift, t);
      if (!positive(z)) return -1;
      out[t] = n_torus_chart_excess(atlas, z);
      n += out[t] > -options.margin;
    }
    return n;
  };
  int count = misses(p, corner_lift, excess);
  report.without_chart_before = report.without_chart = count;
  if (count <= 0) {  // nothing to fit, or a start that folds (left to the map's verdict)
    report.without_chart = std::max(count, 0);
    return report;
  }

  // Stage 1: stiffer springs on the faces held by no chart, re-solved from the last map.
  const FundamentalPolygon& polygon = atlas.polygon();
  HyperbolicHarmonicOptions harmonic;
  harmonic.reduce = [&polygon](Complex w) { return polygon.reduction(w); };
  std::vector<double> scale(edges.size(), 1.0), trial_excess = excess;
  for (int round = 0; round < options.stiffen_rounds && count > 0; ++round) {
    // The faces of the last trial (kept or not): a rejected round's misses get stiffer too.
    for (int t = 0; t < T; ++t)
      if (trial_excess[t] > -options.margin)
        for (int k = 0; k < 3; ++k)
          scale[face_edge[t][k]] *= std::exp(
              std::min(options.max_log_step, options.excess_gain * std::max(trial_excess[t], 0.0)));
    std::vector<LiftedEdge> trial_edges = edges;
    for (std::size_t e = 0; e < edges.size(); ++e) trial_edges[e].weight *= scale[e];
    std::vector<Complex> trial = p;
    const HyperbolicHarmonicReport r = hyperbolic_harmonic_map(trial_edges, trial, harmonic);
    ++report.rounds_tried;
    report.newton_iterations += r.iterations;
    std::vector<std::array<Lft, 2>> trial_lift = corner_lift;
    if (r.moves > 0)
      for (int t = 0; t < T; ++t)
        for (int j = 0; j < 2; ++j)
          trial_lift[t][j] = snap_lift((r.moved[triangles[t][0]] * corner_lift[t][j] *
                                        r.moved[triangles[t][j + 1]].inverse())
                                           .normalized(),
                                       harmonic.reduce);
    const int trial_count = misses(trial, trial_lift, trial_excess);
    if (trial_count < 0) break;  // folded: stiffer still would not unfold it
    if (trial_count >= count) continue;
    ++report.rounds_kept;
    count = trial_count;
    p.swap(trial);
    corner_lift.swap(trial_lift);
    excess = trial_excess;
    // The kept weights: a later round stiffens from these.
    for (std::size_t e = 0; e < edges.size(); ++e) {
      edges[e].lift = r.edges[e].lift;
      edges[e].weight = trial_edges[e].weight;
      scale[e] = 1;
    }
  }

  // Stage 2: moves of single vertices, each checked on the faces round the vertex.
  std::vector<std::vector<std::pair<int, int>>> around(V);  // (triangle, corner)
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < 3; ++k) around[triangles[t][k]].push_back({t, k});
  auto lift_of = [&](int t, int k) { return k == 0 ? Lft{} : corner_lift[t][k - 1]; };
  // The face across each triangle side, and its corner opposite that side.
  std::vector<std::array<std::pair<int, int>, 3>> across(T);
  {
    std::map<std::pair<int, int>, std::pair<int, int>> half;  // (a, b) -> (triangle, corner a)
    for (int t = 0; t < T; ++t)
      for (int k = 0; k < 3; ++k) half[{triangles[t][k], triangles[t][(k + 1) % 3]}] = {t, k};
    for (int t = 0; t < T; ++t)
      for (int k = 0; k < 3; ++k) {
        const auto [f, j] = half.at({triangles[t][(k + 1) % 3], triangles[t][k]});
        across[t][k] = {f, (j + 2) % 3};
      }
  }
  std::vector<Complex> targets;
  std::vector<std::pair<int, int>> movers;  // (triangle, corner) of the vertices to try
  for (int pass = 0; pass < options.move_passes && count > 0; ++pass) {
    const int moves_before = report.vertex_moves;
    for (int t = 0; t < T; ++t) {
      if (excess[t] <= -options.margin) continue;
      // The face's corners, then the far corners of its neighbours (moved, they make room).
      movers.clear();
      for (int k = 0; k < 3; ++k) movers.push_back({t, k});
      for (int k = 0; k < 3; ++k) movers.push_back(across[t][k]);
      for (const auto& [mt, k] : movers) {
        if (excess[t] <= -options.margin) break;
        const int v = triangles[mt][k];
        const auto z = copy(p, corner_lift, mt);
        targets.clear();
        // Small steps every way ...
        const Lft from_origin = to_origin(z[k]).inverse();
        for (double d : {0.3, 0.1, 0.03})
          for (int a = 0; a < 8; ++a)
            targets.push_back(
                from_origin(std::tanh(d / 2) * std::polar(1.0, a * 0.78539816339744831)));
        if (mt == t) {
          // ... shrinking the needle: towards the geodesic midpoint of the opposite side ...
          const Complex mid = geodesic_point(z[(k + 1) % 3], z[(k + 2) % 3], 0.5);
          for (double s : {0.5, 0.3, 0.15, 0.07, 0.03})
            targets.push_back(geodesic_point(z[k], mid, s));
          // ... or towards the centre of a chart that nearly holds the face.
          std::array<Eigen::Vector2d, 3> st;
          for (int c = 0; c < atlas.chart_count(); ++c) {
            Lft back;
            if (n_torus_chart_excess(atlas, z, c, st) > excess[t] + 0.2 ||
                !chart_frame(atlas, z, c, back))
              continue;
            const Complex w = back(z[k]);
            for (double s : {0.3, 0.15, 0.07, 0.03}) targets.push_back(back.inverse()(w * (1 - s)));
          }
        }
        // A move is scored on the faces round v: fewer misses, then a smaller summed excess.
        // Its smallest corner angle may only fall to options.min_angle (or stay where it was
        // lower): shrinking a needle by flattening its neighbours would trade the chart for
        // distortion without bound.
        int misses_before = 0;
        double sum_before = 0, angle_before = INFINITY;
        for (const auto& [f, j] : around[v]) {
          misses_before += excess[f] > -options.margin;
          sum_before += std::max(0.0, excess[f] + options.slack);
          angle_before = std::min(angle_before, smallest_angle(copy(p, corner_lift, f)));
        }
        const double angle_floor = std::min(angle_before, options.min_angle);
        const Complex kept = p[v];
        const Lft to_canonical = lift_of(mt, k).inverse();
        int best_misses = misses_before;
        double best_sum = sum_before - 1e-9;
        Complex best = kept;
        for (const Complex target : targets) {
          const Complex moved = to_canonical(target);
          if (!inside_disk(moved)) continue;
          p[v] = moved;
          bool ok = true;
          int misses_after = 0;
          double sum_after = 0;
          for (const auto& [f, j] : around[v]) {
            const auto y = copy(p, corner_lift, f);
            if (!positive(y) || smallest_angle(y) < angle_floor) {
              ok = false;
              break;
            }
            const double e = n_torus_chart_excess(atlas, y);
            misses_after += e > -options.margin;
            sum_after += std::max(0.0, e + options.slack);
          }
          if (ok &&
              (misses_after < best_misses || (misses_after == best_misses && sum_after < best_sum)))
            best_misses = misses_after, best_sum = sum_after, best = moved;
        }
        p[v] = best;
        if (best == kept) continue;
        for (const auto& [f, j] : around[v])
          excess[f] = n_torus_chart_excess(atlas, copy(p, corner_lift, f));
        count += best_misses - misses_before;
        ++report.vertex_moves;
      }
    }
    if (report.vertex_moves == moves_before) break;
  }
  report.without_chart = count;
  return report;
}

}  // namespace manifold_uv
