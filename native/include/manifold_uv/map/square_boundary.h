#pragma once
/// \file Where the plane map puts the disk's boundary loop on the unit square's perimeter.
/// A corner of the square on a boundary vertex whose surface angle α is not π/2 makes the
/// map locally w ~ z^((π/2)/α); the placement along each side follows that power at both
/// ends, so that the chart → surface map stays smooth there (on a round disk the corner of
/// the square sits on a smooth boundary, α = π, and arc length would leave E(w) ~ |w|
/// e^(2i arg w), a cone of curvature noise). Along a side from corner A to corner B, at arc
/// length fraction u, the position is the regularized incomplete beta function
///   f(u) = I_{sin²(πu/2)}(a/2, b/2),  a = (π/2)/α_A, b = (π/2)/α_B,
/// which is the Schwarz–Christoffel boundary correspondence of the round disk onto the square
/// for a = b = 1/2 and plain arc length for a = b = 1 (a square's own corners).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "manifold_uv/map/disk_mesh.h"

namespace manifold_uv {

/// corner_angles: as above (the plane map's default); arc_length: plain arc length along every
/// side (the paper's sphere cap, whose boundary spacing the rest of the sphere then shares).
enum class BoundaryPlacement { corner_angles, arc_length };

/// The exponent (π/2)/α at each loop position in `corners` (indices into disk.boundary), α
/// the sum of the disk's triangle angles at that vertex, clamped to [1/4, 2] (degenerate
/// angles; within 1e-6 of 1 it is 1, so that a right angle gives arc length exactly). Cost
/// O(#T).
std::array<double, 4> corner_exponents(const DiskMesh& disk, const std::array<int, 4>& corners);

/// f(u) above for u in [0, 1] and exponents a, b > 0; f(0) = 0, f(1) = 1, increasing. Cost:
/// a fixed 2 × 64-interval Simpson rule (exactly u for a = b = 1).
double side_position(double u, double a, double b);

/// #B by 2: the loop's positions on the perimeter, counter-clockwise from (0,0), corner k of
/// the square ((0,0), (1,0), (1,1), (0,1)) at loop position corners[k] (ascending, corners[0]
/// = 0). arc: #B + 1 cumulative edge lengths along the loop. Cost O(#B + #T).
Eigen::MatrixX2d square_boundary(const DiskMesh& disk, const std::array<int, 4>& corners,
                                 const std::vector<double>& arc,
                                 BoundaryPlacement placement = BoundaryPlacement::corner_angles);

}  // namespace manifold_uv
