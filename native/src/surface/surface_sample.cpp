#include "manifold_uv/surface/surface_sample.h"

#include <Eigen/Dense>
#include <sstream>

#include "manifold_uv/error.h"

namespace manifold_uv {

SurfaceSample surface_sample(const Embedding& surface, const ChartPoint& p) {
  const Atlas& atlas = surface.atlas();
  atlas.require_chart(p.chart);
  if (!atlas.in_chart(p.chart, p.st)) {
    std::ostringstream m;
    m << "the point (" << p.st.x() << ", " << p.st.y() << ") is outside chart " << p.chart
      << " of the " << to_string(atlas.kind()) << " atlas";
    throw InputError(m.str());
  }
  SurfaceSample s;
  s.canonical = atlas.chart_to_canonical(p.chart, p.st).value;
  s.home = p;
  const int home = atlas.partition_chart(s.canonical);
  if (home != p.chart) {
    // A point on the partition's border may round just outside its chart: keep p then.
    if (auto a = atlas.canonical_to_chart(home, s.canonical); a && atlas.in_chart(home, a->value))
      s.home = {home, a->value};
  }
  s.charts = atlas.manifold_point(s.canonical);
  const ChartJet<3> jet = surface.jet(s.home.chart, s.home.st);
  s.position = jet.value;
  s.tangent = jet.d;
  return s;
}

Eigen::Vector2d parameter_step(const SurfaceSample& s, const Eigen::Vector3d& v) {
  const Eigen::Matrix2d first = s.tangent.transpose() * s.tangent;
  return first.ldlt().solve(s.tangent.transpose() * v);
}

const Eigen::Vector2d* coordinates_in(const SurfaceSample& s, int c) {
  if (s.home.chart == c) return &s.home.st;
  for (const ChartPoint& p : s.charts)
    if (p.chart == c) return &p.st;
  return nullptr;
}

SurfaceSample moved(const Embedding& surface, const SurfaceSample& s, const Eigen::Vector3d& v) {
  Eigen::Vector2d step = parameter_step(s, v);
  const Atlas& atlas = surface.atlas();
  for (int halving = 0; halving < 30; ++halving, step *= 0.5) {
    const Eigen::Vector2d st = s.home.st + step;
    if (atlas.in_chart(s.home.chart, st)) return surface_sample(surface, {s.home.chart, st});
  }
  return s;
}

}  // namespace manifold_uv
