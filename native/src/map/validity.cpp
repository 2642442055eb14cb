#include "manifold_uv/map/validity.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/map/project.h"

namespace manifold_uv {
namespace {

constexpr double kOnBoundary = 1e-12;
constexpr double kAreaTolerance = 1e-9;

// Perimeter parameter in [0, 4) of a point on the unit square's boundary, counter-clockwise
// from (0,0); -1 for a point off it.
double perimeter_parameter(const Eigen::Vector2d& p) {
  const double u = p.x(), v = p.y();
  if (std::abs(v) <= kOnBoundary && u < 1 - kOnBoundary) return std::max(u, 0.0);
  if (std::abs(u - 1) <= kOnBoundary && v < 1 - kOnBoundary) return 1 + std::max(v, 0.0);
  if (std::abs(v - 1) <= kOnBoundary && u > kOnBoundary) return 2 + (1 - std::min(u, 1.0));
  if (std::abs(u) <= kOnBoundary && v > kOnBoundary) return 3 + (1 - std::min(v, 1.0));
  return -1;
}

}  // namespace

PlanarValidity check_unit_square_map(const DiskMesh& disk, const Eigen::MatrixX2d& uv) {
  if (uv.rows() != disk.vertex_count())
    throw InputError("uv has " + std::to_string(uv.rows()) + " rows, expected one per vertex (" +
                     std::to_string(disk.vertex_count()) + ")");
  PlanarValidity out;
  const int nt = disk.triangle_count();
  std::vector<double> area(nt);
  double total = 0;
  for (int t = 0; t < nt; ++t) {
    const auto& f = disk.triangles[t];
    total += area[t] = 0.5 * signed_area2(uv.row(f[0]), uv.row(f[1]), uv.row(f[2]));
  }
  const double sign = total < 0 ? -1.0 : 1.0;
  out.area = total;
  out.smallest_area = nt ? sign * area[0] : 0.0;
  for (int t = 0; t < nt; ++t) {
    // A NaN area fails the test and counts as flipped.
    if (!(sign * area[t] > 0)) ++out.flipped_faces;
    out.smallest_area = std::min(out.smallest_area, sign * area[t]);
  }
  out.area_error = std::abs(std::abs(total) - 1.0);
  if (!std::isfinite(out.area_error)) out.area_error = INFINITY;

  for (int v = 0; v < disk.vertex_count(); ++v) {
    const double u = uv(v, 0), w = uv(v, 1);
    if (!(u >= -kOnBoundary && u <= 1 + kOnBoundary && w >= -kOnBoundary && w <= 1 + kOnBoundary))
      ++out.boundary_off;
  }
  const int nb = static_cast<int>(disk.boundary.size());
  std::vector<double> param(nb);
  for (int i = 0; i < nb; ++i) {
    param[i] = perimeter_parameter(uv.row(disk.boundary[i]).transpose());
    if (param[i] < 0) ++out.boundary_off;
  }
  // Once round: the parameter increases (decreases for a mirrored map) at every step but
  // one, where it wraps from near 4 back to near 0.
  int wraps = 0, breaks = 0;
  for (int i = 0; i < nb; ++i) {
    const double step = sign * (param[(i + 1) % nb] - param[i]);
    if (step > 0) continue;
    if (step < -2)
      ++wraps;
    else
      ++breaks;
  }
  out.boundary_order_breaks = breaks + std::abs(wraps - 1);
  out.bijective = out.flipped_faces == 0 && out.area_error <= kAreaTolerance &&
                  out.boundary_off == 0 && out.boundary_order_breaks == 0;
  return out;
}

}  // namespace manifold_uv
