#include "manifold_uv/surface/curvature_lines.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>

#include "manifold_uv/error.h"
#include "manifold_uv/surface/partition_grid.h"
#include "point_grid.h"

namespace manifold_uv {

namespace {

struct Tracer {
  const Embedding& surface;
  const LineOptions& o;
  int family;
  // Points of finished lines of this family.
  detail::PointGrid finished;
  int finished_count = 0;

  struct Velocity {
    Eigen::Vector2d st;   // parameter velocity of unit surface speed
    Eigen::Vector3d dir;  // the principal direction it maps to
  };

  // The principal direction at (c, st) as a parameter velocity of chart c, signed to agree
  // with `previous` (zero: as it comes); nothing outside the chart, at an umbilic, or where
  // the surface cannot be evaluated.
  std::optional<Velocity> velocity(int c, const Eigen::Vector2d& st,
                                   const Eigen::Vector3d& previous) const {
    if (!surface.atlas().in_chart(c, st)) return std::nullopt;
    ChartJet<3> jet;
    try {
      jet = surface.jet(c, st);
    } catch (const InputError&) {
      return std::nullopt;
    }
    const SurfacePoint p = surface_point(jet, surface.orientation());
    if (!std::isfinite(p.k1) || !std::isfinite(p.k2)) return std::nullopt;
    const double split = std::abs(p.k1 - p.k2), size = std::abs(p.k1) + std::abs(p.k2);
    if (size < 1e-12 || split <= o.umbilic * size) return std::nullopt;
    Eigen::Vector3d v = family == 1 ? p.d1 : p.d2;
    if (v.dot(previous) < 0) v = -v;
    const Eigen::Matrix2d first = jet.d.transpose() * jet.d;
    Eigen::Vector2d w = first.ldlt().solve(jet.d.transpose() * v);
    const double speed = (jet.d * w).norm();
    if (!(speed > 0)) return std::nullopt;
    return Velocity{w / speed, v};
  }

  // One midpoint-rule step of surface length h in the sample's home chart (both velocities
  // in the same chart, so the step follows the parameter-space field), or nothing where the
  // line must stop.
  std::optional<std::pair<SurfaceSample, Eigen::Vector3d>> step(const SurfaceSample& s,
                                                                const Eigen::Vector3d& previous,
                                                                double h) const {
    const int c = s.home.chart;
    const auto a = velocity(c, s.home.st, previous);
    if (!a) return std::nullopt;
    const auto b = velocity(c, s.home.st + 0.5 * h * a->st, a->dir);
    if (!b) return std::nullopt;
    const Eigen::Vector2d st = s.home.st + h * b->st;
    if (!surface.atlas().in_chart(c, st)) return std::nullopt;
    try {
      return std::make_pair(surface_sample(surface, {c, st}), b->dir);
    } catch (const InputError&) {
      return std::nullopt;
    }
  }

  bool near_finished(const Eigen::Vector3d& p, double r) const {
    return !finished.within(p, r).empty();
  }

  CurvatureLine trace(const SurfaceSample& seed) {
    const double h = o.step * o.spacing, reach = o.stop * o.spacing;
    // Own points with their arc position, to see the line close: points less than
    // `exclude` apart along the line never stop it.
    const double exclude = 2 * reach + 2 * h;
    std::vector<std::pair<double, SurfaceSample>> ahead, behind;
    CurvatureLine line;
    line.family = family;
    auto meets_itself = [&](const SurfaceSample& s, double arc) {
      for (const auto* side : {&ahead, &behind})
        for (const auto& [a, q] : *side)
          if (std::abs(a - arc) > exclude && (q.position - s.position).norm() < reach) return true;
      return std::abs(arc) > exclude && (seed.position - s.position).norm() < reach;
    };
    for (int sense : {1, -1}) {
      const auto first = velocity(seed.home.chart, seed.home.st, Eigen::Vector3d::Zero());
      if (!first) break;
      Eigen::Vector3d previous = sense * first->dir;
      SurfaceSample s = seed;
      auto& out = sense > 0 ? ahead : behind;
      for (int k = 1; k <= o.max_steps; ++k) {
        auto next = step(s, previous, h);
        if (!next) break;
        const double arc = sense * k * h;
        if (near_finished(next->first.position, reach)) break;
        if (meets_itself(next->first, arc)) {
          line.closed = sense > 0;
          break;
        }
        s = std::move(next->first);
        previous = next->second;
        out.emplace_back(arc, s);
      }
      if (line.closed) break;
    }
    for (auto it = behind.rbegin(); it != behind.rend(); ++it) {
      line.chart_points.push_back(it->second.home);
      line.points.push_back(it->second.position);
    }
    line.chart_points.push_back(seed.home);
    line.points.push_back(seed.position);
    for (const auto& [a, q] : ahead) {
      line.chart_points.push_back(q.home);
      line.points.push_back(q.position);
    }
    if (line.closed) {  // repeat the first point so that the polyline draws the whole loop
      line.chart_points.push_back(line.chart_points.front());
      line.points.push_back(line.points.front());
    }
    return line;
  }

  void add(const CurvatureLine& line) {
    for (const auto& p : line.points) finished.insert(finished_count++, p);
  }
};

}  // namespace

std::vector<CurvatureLine> trace_curvature_lines(const Embedding& surface, const LineOptions& o) {
  if (!(o.spacing > 0))
    throw InputError("the curvature line spacing must be positive, got " +
                     std::to_string(o.spacing));
  if (!(o.step > 0 && o.step <= 1))
    throw InputError("the curvature line step is a fraction of the spacing in (0, 1], got " +
                     std::to_string(o.step));
  if (!(o.stop > 0 && o.stop < 1))
    throw InputError(
        "the curvature line stop distance is a fraction of the spacing in (0, 1), got " +
        std::to_string(o.stop));
  if (!(o.umbilic >= 0)) throw InputError("the umbilic tolerance must not be negative");
  if (o.max_steps < 1) throw InputError("a curvature line needs at least 1 step per direction");
  std::vector<CurvatureLine> lines;
  Tracer tracers[2] = {{surface, o, 1, detail::PointGrid(o.spacing)},
                       {surface, o, 2, detail::PointGrid(o.spacing)}};
  for (const PartitionCell& cell :
       partition_grid(surface, partition_resolution(surface, 0.5 * o.spacing)))
    for (Tracer& tracer : tracers) {
      if (tracer.near_finished(cell.centre.position, o.spacing)) continue;
      CurvatureLine line = tracer.trace(cell.centre);
      if (line.points.size() < 2) continue;
      tracer.add(line);
      lines.push_back(std::move(line));
    }
  return lines;
}

}  // namespace manifold_uv
