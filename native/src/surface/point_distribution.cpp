#include "manifold_uv/surface/point_distribution.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "manifold_uv/error.h"
#include "manifold_uv/surface/partition_grid.h"
#include "manifold_uv/surface/surface_distance.h"
#include "point_grid.h"

namespace manifold_uv {

namespace {

Eigen::Vector3d unit_normal(const SurfaceSample& s) {
  return s.tangent.col(0).cross(s.tangent.col(1)).normalized();
}

// The component of q − p in p's tangent plane.
Eigen::Vector3d tangent_offset(const SurfaceSample& p, const SurfaceSample& q) {
  const Eigen::Vector3d n = unit_normal(p), d = q.position - p.position;
  return d - d.dot(n) * n;
}

struct Neighbour {
  int id;
  double distance;
};

}  // namespace

PointDistribution distribute_points(const Embedding& surface, const PointOptions& o) {
  if (!(o.spacing > 0))
    throw InputError("the point spacing must be positive, got " + std::to_string(o.spacing));
  if (o.add_delete_every < 1)
    throw InputError("points are added and deleted every n-th iteration with n >= 1, got " +
                     std::to_string(o.add_delete_every));
  if (o.max_iterations < 0)
    throw InputError("the iteration count must not be negative, got " +
                     std::to_string(o.max_iterations));
  const double d = o.spacing;
  const SurfaceDistance distance(surface);

  // Points by id; deleted ones stay as holes until the end so that ids are stable.
  std::vector<SurfaceSample> points;
  std::vector<char> alive;
  detail::PointGrid grid(d);
  auto neighbours = [&](const SurfaceSample& p, double radius, int self) {
    std::vector<Neighbour> out;
    for (int j : grid.within(p.position, radius)) {
      if (j == self) continue;
      const double l = distance(p, points[j]);
      if (l <= radius) out.push_back({j, l});
    }
    return out;
  };
  auto add = [&](const SurfaceSample& s) {
    points.push_back(s);
    alive.push_back(1);
    grid.insert(static_cast<int>(points.size()) - 1, s.position);
  };
  auto too_near = [&](const SurfaceSample& s, double radius) {
    for (int j : grid.within(s.position, radius))
      if (distance(s, points[j]) < radius) return true;
    return false;
  };

  // Greedy seeds: partition cells a third of d across, each kept unless a seed is within d.
  for (const PartitionCell& cell : partition_grid(surface, partition_resolution(surface, d / 3)))
    if (!too_near(cell.centre, d)) add(cell.centre);

  PointDistribution result;
  for (int iter = 0; iter < o.max_iterations; ++iter) {
    const bool edit = iter % o.add_delete_every == o.add_delete_every - 1;
    const int n = static_cast<int>(points.size());
    std::vector<Eigen::Vector3d> push(n, Eigen::Vector3d::Zero());
    std::vector<std::tuple<double, int, int>> close_pairs;
    std::vector<std::pair<int, Eigen::Vector3d>> gaps;
    double largest_move = 0;
    for (int i = 0; i < n; ++i) {
      if (!alive[i]) continue;
      const SurfaceSample& p = points[i];
      const std::vector<Neighbour> near = neighbours(p, o.neighbourhood * d, i);
      const Eigen::Vector3d normal = unit_normal(p);
      const Eigen::Vector3d e1 = p.tangent.col(0).normalized(), e2 = normal.cross(e1);
      std::vector<double> angles;
      for (const Neighbour& q : near) {
        const Eigen::Vector3d w = tangent_offset(p, points[q.id]);
        angles.push_back(std::atan2(w.dot(e2), w.dot(e1)));
        if (q.distance < o.push * d && w.norm() > 0)
          push[i] -= 0.5 * (o.push * d - q.distance) * w.normalized();
        if (q.distance < o.too_close * d && i < q.id) close_pairs.emplace_back(q.distance, i, q.id);
      }
      // The largest angular gap between neighbours, in the tangent plane (the chart's
      // parameter plane under its first fundamental form).
      std::sort(angles.begin(), angles.end());
      double gap = 2 * M_PI, middle = 0;
      for (std::size_t k = 0; k < angles.size(); ++k) {
        const double a = angles[k],
                     b = k + 1 < angles.size() ? angles[k + 1] : angles[0] + 2 * M_PI;
        if (k == 0 || b - a > gap) {
          gap = b - a;
          middle = 0.5 * (a + b);
        }
      }
      if (gap > o.gap_angle) gaps.emplace_back(i, std::cos(middle) * e1 + std::sin(middle) * e2);
    }
    for (int i = 0; i < n; ++i) {
      if (!alive[i] || push[i].squaredNorm() == 0) continue;
      const Eigen::Vector3d v = o.step * push[i];
      largest_move = std::max(largest_move, v.norm());
      points[i] = moved(surface, points[i], v);
      grid.move(i, points[i].position);
    }
    result.iterations = iter + 1;
    int edits = 0;
    if (edit) {
      std::sort(close_pairs.begin(), close_pairs.end());
      for (auto [l, i, j] : close_pairs) {
        if (!alive[i] || !alive[j]) continue;
        alive[j] = 0;
        grid.erase(j);
        ++result.deleted;
        ++edits;
      }
      for (auto [i, direction] : gaps) {
        if (!alive[i]) continue;
        const SurfaceSample s = moved(surface, points[i], d * direction);
        if (too_near(s, o.push * d)) continue;
        add(s);
        ++result.added;
        ++edits;
      }
      if (edits == 0 && largest_move < 0.05 * d) break;
    }
  }

  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!alive[i]) continue;
    result.points.push_back(points[i]);
    for (const Neighbour& q : neighbours(points[i], o.neighbourhood * d, static_cast<int>(i)))
      closest = std::min(closest, q.distance);
  }
  result.closest = std::isfinite(closest) ? closest / d : o.neighbourhood;
  return result;
}

}  // namespace manifold_uv
