#pragma once
// Private: pieces shared by the atlases whose charts are the unit square.
#include <string>

#include "manifold_uv/atlas/atlas.h"

namespace manifold_uv::detail {

/// st in the closed unit square (false for NaN).
bool in_unit_square(const Eigen::Vector2d& st);

/// "(x, y)" / "(x, y, z)" at full precision, for error messages.
std::string describe(const Eigen::Vector2d& st);
std::string describe(const Eigen::Vector3d& P);

/// Throws InputError unless atlas.in_chart(c, st).
void require_in_chart(const Atlas& atlas, int c, const Eigen::Vector2d& st);

/// b(s) b(t) with the spline bump b, and its derivatives.
ChartJet<1> tensor_bump(const Eigen::Vector2d& st);
/// b(s) alone (t free).
ChartJet<1> bump_in_s(const Eigen::Vector2d& st);

/// Σ β_i corner_i.
Eigen::Vector2d planar_triangle_point(const std::array<Eigen::Vector2d, 3>& corners,
                                      const Eigen::Vector3d& bary);
/// The β with Σ β_i corner_i = st and Σ β_i = 1; throws InputError for a degenerate triangle.
Eigen::Vector3d planar_barycentric(const std::array<Eigen::Vector2d, 3>& corners,
                                   const Eigen::Vector2d& st);

}  // namespace manifold_uv::detail
