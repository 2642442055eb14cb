#include "manifold_uv/map/symmetric_weights.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace manifold_uv {
namespace {

// tan(θ/2) of the angle at a between the directions to b and c, stably: |u×v| / (|u||v| + u·v).
double tan_half_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a, v = c - a;
  const double denom = u.norm() * v.norm() + u.dot(v);
  const double num = u.cross(v).norm();
  if (denom <= 0) return num > 0 ? 1e8 : 0;  // angle near π
  return num / denom;
}

}  // namespace

std::vector<double> symmetric_mean_value_weights(const HalfedgeMesh& m,
                                                 const std::vector<Eigen::Vector3d>& p) {
  const int nh = m.halfedge_count();
  std::vector<double> lambda(nh, 0);
  for (int h = 0; h < nh; ++h) {
    const int i = m.tail(h), j = m.head(h);
    const double r = (p[j] - p[i]).norm();
    if (r == 0) continue;
    double sum = 0;
    if (!m.is_boundary(h)) sum += tan_half_angle(p[i], p[j], p[m.head(m.next(h))]);  // angle in h's face
    const int t = m.twin(h);
    if (!m.is_boundary(t)) sum += tan_half_angle(p[i], p[m.tail(m.next(m.next(t)))], p[j]);
    lambda[h] = sum / r;
  }
  // A floor per vertex keeps degenerate neighbourhoods connected with positive weights.
  std::vector<double> largest(m.vertex_count(), 0);
  for (int h = 0; h < nh; ++h)
    if (std::isfinite(lambda[h])) largest[m.tail(h)] = std::max(largest[m.tail(h)], lambda[h]);
  for (int h = 0; h < nh; ++h) {
    const double floor = largest[m.tail(h)] > 0 ? 1e-8 * largest[m.tail(h)] : 1.0;
    if (!std::isfinite(lambda[h]) || lambda[h] < floor) lambda[h] = std::isfinite(lambda[h]) ? floor : largest[m.tail(h)];
  }
  std::vector<double> w(nh);
  for (int h = 0; h < nh; ++h) w[h] = 0.5 * (lambda[h] + lambda[m.twin(h)]);
  return w;
}

}  // namespace manifold_uv
