#include "manifold_uv/embed/surface_area.h"

#include <cmath>

#include "manifold_uv/embed/mesh_point.h"
#include "triangle_rule.h"

namespace manifold_uv {

double surface_area(const Embedding& surface, const ComponentMap& map) {
  const Atlas& atlas = surface.atlas();
  constexpr double h = 1e-6;
  double area = 0;
  for (std::size_t t = 0; t < map.triangles.size(); ++t) {
    if (map.triangle_chart[t] < 0) continue;
    double triangle = 0;
    for (const TriangleRuleNode& q : kTriangleRule7) {
      const MeshPointChart p =
          mesh_point_chart(atlas, map, static_cast<int>(t), {1 - q.u - q.v, q.u, q.v});
      const int c = p.chart;
      auto at = [&](double u, double v) {
        return mesh_point_st(atlas, p, {1 - u - v, u, v});
      };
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
