#include "manifold_uv/embed/surface_area.h"

#include <cmath>

#include "manifold_uv/embed/mesh_point.h"

namespace manifold_uv {
namespace {

// Dunavant's 7-point rule, exact to degree 5: (u, v) with bary (1 − u − v, u, v), weights
// summing to 1 (times the reference area ½).
struct Node {
  double u, v, w;
};
constexpr double a1 = 0.059715871789770, b1 = 0.470142064105115, w1 = 0.132394152788506;
constexpr double a2 = 0.797426985353087, b2 = 0.101286507323456, w2 = 0.125939180544827;
constexpr Node kRule[7] = {{1.0 / 3, 1.0 / 3, 0.225}, {b1, b1, w1}, {a1, b1, w1}, {b1, a1, w1},
                           {b2, b2, w2},              {a2, b2, w2}, {b2, a2, w2}};

}  // namespace

double surface_area(const Embedding& surface, const ComponentMap& map) {
  const Atlas& atlas = surface.atlas();
  constexpr double h = 1e-6;
  double area = 0;
  for (std::size_t t = 0; t < map.triangles.size(); ++t) {
    if (map.triangle_chart[t] < 0) continue;
    double triangle = 0;
    for (const Node& q : kRule) {
      const MeshPointChart p = mesh_point_chart(atlas, map, static_cast<int>(t), {1 - q.u - q.v, q.u, q.v});
      const int c = p.chart;
      auto at = [&](double u, double v) { return atlas.triangle_point(c, p.corners, {1 - u - v, u, v}); };
      const Eigen::Vector2d& st = p.st;
      const Eigen::Vector2d du = (at(q.u + h, q.v) - at(q.u - h, q.v)) / (2 * h);
      const Eigen::Vector2d dv = (at(q.u, q.v + h) - at(q.u, q.v - h)) / (2 * h);
      const double jacobian = std::abs(du.x() * dv.y() - du.y() * dv.x());
      triangle += q.w * surface.point(c, st).area_element * jacobian;
    }
    area += 0.5 * triangle;
  }
  return area;
}

}  // namespace manifold_uv
