#pragma once
/// \file A point of the embedded manifold as the §7 algorithms carry it: its home chart point,
/// the tuple of every chart that holds it, its position on the smooth surface, and the tangent
/// frame there. Also the moves between chart coordinates and tangent vectors.
#include <Eigen/Core>

#include "manifold_uv/atlas/atlas.h"
#include "manifold_uv/embed/embedding.h"

namespace manifold_uv {

struct SurfaceSample {
  /// The partition chart of the point and its coordinates there (partition regions lie deep
  /// inside their charts, so short steps from here stay in the chart).
  ChartPoint home;
  /// Every chart holding the point (ascending chart order).
  ManifoldPoint charts;
  /// E(home), the canonical point α⁻¹(home), and the jet's E_s, E_t in the home chart.
  Eigen::Vector3d position, canonical;
  Eigen::Matrix<double, 3, 2> tangent;
};

/// The sample at chart point p (any chart holding it: the sample is re-homed to its
/// partition chart). Throws InputError when chart p.chart does not hold p.st.
/// Cost: one canonical round trip and one surface jet.
SurfaceSample surface_sample(const Embedding& surface, const ChartPoint& p);

/// The home-chart parameter step whose image under the tangent map is closest to the 3-vector
/// v (least squares through the first fundamental form).
Eigen::Vector2d parameter_step(const SurfaceSample& s, const Eigen::Vector3d& v);

/// The coordinates of the sample in chart c, or nothing when c does not hold it.
const Eigen::Vector2d* coordinates_in(const SurfaceSample& s, int c);

/// The sample reached from s by the tangent displacement v (a 3-vector near the tangent plane):
/// the parameter step of v in the home chart, halved until it stays inside the chart.
SurfaceSample moved(const Embedding& surface, const SurfaceSample& s, const Eigen::Vector3d& v);

}  // namespace manifold_uv
