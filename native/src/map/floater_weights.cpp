#include "manifold_uv/map/floater_weights.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace manifold_uv {
namespace {

// Weights below this (rows sum to 1) are as good as zero for the solve: treat as degenerate.
constexpr double kSmallestWeight = 1e-12;
// Edges shorter than this fraction of the longest edge of the star, and angles below this
// many radians, make the polar map degenerate.
constexpr double kShortEdge = 1e-10;
constexpr double kSmallAngle = 1e-10;

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool acceptable(const std::vector<double>& w) {
  double sum = 0;
  for (double x : w) {
    if (!std::isfinite(x) || x <= 0) return false;
    sum += x;
  }
  for (double x : w)
    if (x / sum < kSmallestWeight) return false;
  return true;
}

// Scratch arrays reused from vertex to vertex (two allocations a vertex otherwise).
struct PolarScratch {
  std::vector<double> phi;
  std::vector<Eigen::Vector2d> q;
};

// Floater's shape-preserving weights; false where the polar map degenerates.
bool shape_preserving(const std::vector<Eigen::Vector3d>& arm, const std::vector<double>& radius,
                      const std::vector<double>& angle, std::vector<double>& w,
                      PolarScratch& scratch) {
  const int d = static_cast<int>(arm.size());
  const double longest = *std::max_element(radius.begin(), radius.end());
  double total = 0;
  for (int j = 0; j < d; ++j) {
    if (!(radius[j] > kShortEdge * longest) || !(angle[j] > kSmallAngle)) return false;
    total += angle[j];
  }
  // Geodesic polar map: lengths kept, angles scaled to sum to 2π.
  std::vector<double>& phi = scratch.phi;
  phi.assign(d + 1, 0.0);
  for (int j = 0; j < d; ++j) phi[j + 1] = phi[j] + angle[j] * (2 * M_PI / total);
  phi[d] = 2 * M_PI;
  std::vector<Eigen::Vector2d>& q = scratch.q;
  q.resize(d);
  for (int j = 0; j < d; ++j)
    q[j] = radius[j] * Eigen::Vector2d(std::cos(phi[j]), std::sin(phi[j]));

  w.assign(d, 0.0);
  for (int j = 0; j < d; ++j) {
    // The ray from q_j through the centre leaves the polygon in the wedge (q_l, q_l+1).
    double opposite = phi[j] + M_PI;
    if (opposite >= 2 * M_PI) opposite -= 2 * M_PI;
    int l = static_cast<int>(std::upper_bound(phi.begin(), phi.end(), opposite) - phi.begin()) - 1;
    l = std::clamp(l, 0, d - 1);
    const int l1 = (l + 1) % d;
    if (l == j || l1 == j) return false;  // a polar angle of π or more: the centre is not inside
    const double area = cross2(q[l] - q[j], q[l1] - q[j]);
    if (!(area > 0)) return false;
    const double mj = std::max(0.0, cross2(q[l], q[l1])) / area;
    const double ml = std::max(0.0, cross2(q[l1], q[j])) / area;
    const double ml1 = std::max(0.0, cross2(q[j], q[l])) / area;
    w[j] += mj;
    w[l] += ml;
    w[l1] += ml1;
  }
  return acceptable(w);
}

// Floater's (2003) mean-value weights, positive while every angle lies in (0, π).
bool mean_value(const std::vector<double>& radius, const std::vector<double>& angle,
                std::vector<double>& w) {
  const int d = static_cast<int>(radius.size());
  w.assign(d, 0.0);
  for (int j = 0; j < d; ++j) {
    const double before = angle[(j + d - 1) % d], after = angle[j];
    w[j] = (std::tan(before / 2) + std::tan(after / 2)) / radius[j];
  }
  return acceptable(w);
}

}  // namespace

FloaterWeights floater_weights(const DiskMesh& disk) {
  return floater_weights(disk, vertex_stars(disk));
}

FloaterWeights floater_weights(const DiskMesh& disk, const VertexStars& stars) {
  const int nv = disk.vertex_count();
  FloaterWeights out;
  out.start.assign(nv + 1, 0);
  out.neighbour.reserve(stars.ring.size());
  out.weight.reserve(stars.ring.size());
  std::vector<Eigen::Vector3d> arm;
  std::vector<double> radius, angle, w;
  PolarScratch scratch;
  for (int v = 0; v < nv; ++v) {
    if (!stars.on_boundary[v]) {
      const int d = stars.degree(v);
      arm.resize(d);
      radius.resize(d);
      angle.resize(d);
      for (int j = 0; j < d; ++j) {
        arm[j] = disk.positions[stars.ring[stars.start[v] + j]] - disk.positions[v];
        radius[j] = arm[j].norm();
      }
      for (int j = 0; j < d; ++j) angle[j] = angle_between(arm[j], arm[(j + 1) % d]);
      if (!shape_preserving(arm, radius, angle, w, scratch)) {
        if (mean_value(radius, angle, w)) {
          ++out.mean_value_fallbacks;
        } else {
          w.assign(d, 1.0);
          ++out.uniform_fallbacks;
        }
      }
      double sum = 0;
      for (double x : w) sum += x;
      for (int j = 0; j < d; ++j) {
        out.neighbour.push_back(stars.ring[stars.start[v] + j]);
        out.weight.push_back(w[j] / sum);
      }
    }
    out.start[v + 1] = static_cast<int>(out.neighbour.size());
  }
  return out;
}

}  // namespace manifold_uv
