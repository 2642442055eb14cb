#pragma once
/// \file §7.4: lines along the principal curvature directions of the embedded manifold,
/// traced in parameter space (the parameter-space image of the principal direction, stepped
/// with a length measured through the first fundamental form), re-homed to the partition chart
/// after every step so that they cross charts through the transitions. A line stops near an
/// existing line of its family (measured on the surface), at an umbilic, where the surface
/// ends, or when it closes on itself.
#include <vector>

#include "manifold_uv/surface/surface_sample.h"

namespace manifold_uv {

struct LineOptions {
  /// Spacing between lines of one family, in the embedding's length units (> 0).
  double spacing = 0;
  /// Step length on the surface as a fraction of the spacing (0 < step ≤ 1).
  double step = 0.1;
  /// A line stops closer than stop · spacing to another line of its family (0 < stop < 1).
  double stop = 0.5;
  /// Umbilic: |k1 − k2| ≤ umbilic · (|k1| + |k2|), or both below 1e-12.
  double umbilic = 0.01;
  /// Steps per direction from the seed.
  int max_steps = 4000;
};

struct CurvatureLine {
  /// 1: along d1 (the larger principal curvature k1), 2: along d2.
  int family = 1;
  /// #K chart points and surface positions of the polyline, in order.
  std::vector<ChartPoint> chart_points;
  std::vector<Eigen::Vector3d> points;
  /// The line closed on itself (its ends meet within stop · spacing).
  bool closed = false;
};

/// Lines of both families seeded at partition cells half a spacing across, in cell order,
/// wherever no line of the family passes within a spacing. Throws InputError for options out
/// of range. Cost: two surface jets per step (midpoint rule).
std::vector<CurvatureLine> trace_curvature_lines(const Embedding& surface,
                                                 const LineOptions& options);

}  // namespace manifold_uv
