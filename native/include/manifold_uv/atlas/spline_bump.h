#pragma once
/// \file The one-dimensional spline bump b(x) from which the square charts' proto-blends of §6
/// are built as tensor products.

namespace manifold_uv {

/// b(x) and its first two derivatives.
struct BumpJet {
  double value;
  double d;
  double dd;
};

/// b(x) = S(2x) on [0, ½], S(2 − 2x) on [½, 1] and 0 elsewhere, where S(x) = 35x⁴ − 84x⁵ +
/// 70x⁶ − 20x⁷ is the septic smoothstep. b is C³ (S', S'', S''' vanish at 0 and 1), positive
/// exactly on (0, 1) with b(½) = 1, and b(x) + b(x + ½) = 1 on [0, ½]: charts offset by half
/// a chart, as on the cylinder and the torus, then already form a partition of unity. O(1).
BumpJet spline_bump(double x);

}  // namespace manifold_uv
