#include "manifold_uv/atlas/spline_bump.h"

namespace manifold_uv {
namespace {

// The septic smoothstep and its derivatives on [0, 1].
BumpJet smoothstep7(double x) {
  const double x2 = x * x, x3 = x2 * x, x4 = x3 * x;
  return {x4 * (35.0 - 84.0 * x + 70.0 * x2 - 20.0 * x3),
          140.0 * x3 * (1.0 - x) * (1.0 - x) * (1.0 - x),
          420.0 * x2 * (1.0 - x) * (1.0 - x) * (1.0 - 2.0 * x)};
}

}  // namespace

BumpJet spline_bump(double x) {
  if (!(x > 0.0 && x < 1.0)) return {0.0, 0.0, 0.0};
  if (x <= 0.5) {
    const BumpJet s = smoothstep7(2.0 * x);
    return {s.value, 2.0 * s.d, 4.0 * s.dd};
  }
  const BumpJet s = smoothstep7(2.0 - 2.0 * x);
  return {s.value, -2.0 * s.d, 4.0 * s.dd};
}

}  // namespace manifold_uv
