#include "manifold_uv/map/square_boundary.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace manifold_uv {
namespace {

// ∫_0^z t^(p−1) (1−t)^(q−1) dt for z ≤ 1/2, through s = t^p (t^(p−1) dt = ds / p), whose
// integrand (1 − s^(1/p))^(q−1) / p is smooth there.
double lower_beta(double z, double p, double q) {
  if (z <= 0) return 0;
  const int n = 64;
  const double top = std::pow(z, p), h = top / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double s = i * h, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * std::pow(1 - std::pow(s, 1 / p), q - 1);
  }
  return sum * h / 3 / p;
}

// The (unregularized) incomplete beta function B(z; p, q), split at 1/2.
double incomplete_beta(double z, double p, double q) {
  z = std::clamp(z, 0.0, 1.0);
  if (z <= 0.5) return lower_beta(z, p, q);
  return lower_beta(0.5, p, q) + lower_beta(0.5, q, p) - lower_beta(1 - z, q, p);
}

Eigen::Vector2d square_point(int side, double f) {
  switch (side) {
    case 0:
      return {f, 0};
    case 1:
      return {1, f};
    case 2:
      return {1 - f, 1};
    default:
      return {0, 1 - f};
  }
}

}  // namespace

std::array<double, 4> corner_exponents(const DiskMesh& disk, const std::array<int, 4>& corners) {
  std::array<double, 4> angle{};
  for (const auto& t : disk.triangles)
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 4; ++c) {
        if (t[k] != disk.boundary[corners[c]]) continue;
        const Eigen::Vector3d e1 = disk.positions[t[(k + 1) % 3]] - disk.positions[t[k]];
        const Eigen::Vector3d e2 = disk.positions[t[(k + 2) % 3]] - disk.positions[t[k]];
        angle[c] += std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      }
  std::array<double, 4> out;
  for (int c = 0; c < 4; ++c)
    out[c] = angle[c] > 0 ? std::clamp(M_PI / 2 / angle[c], 0.25, 2.0) : 1.0;
  for (double& a : out)
    if (std::abs(a - 1) < 1e-6) a = 1;
  return out;
}

double side_position(double u, double a, double b) {
  if (u <= 0) return 0;
  if (u >= 1) return 1;
  if (a == 1 && b == 1) return u;
  const double p = a / 2, q = b / 2, s = std::sin(M_PI * u / 2);
  return incomplete_beta(s * s, p, q) / incomplete_beta(1, p, q);
}

Eigen::MatrixX2d square_boundary(const DiskMesh& disk, const std::array<int, 4>& corners,
                                 const std::vector<double>& arc, BoundaryPlacement placement) {
  const int nb = static_cast<int>(disk.boundary.size());
  const std::array<double, 4> exponent = placement == BoundaryPlacement::corner_angles
                                             ? corner_exponents(disk, corners)
                                             : std::array<double, 4>{1, 1, 1, 1};
  Eigen::MatrixX2d uv(nb, 2);
  for (int s = 0; s < 4; ++s) {
    const int from = corners[s], to = s < 3 ? corners[s + 1] : nb;
    const double start = arc[from], span = arc[to] - start;
    for (int i = from; i < to; ++i)
      uv.row(i) = square_point(
                      s, side_position((arc[i] - start) / span, exponent[s], exponent[(s + 1) % 4]))
                      .transpose();
  }
  return uv;
}

}  // namespace manifold_uv
