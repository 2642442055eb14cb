#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "component_builders.h"
#include "manifold_uv/map/convex_sphere_map.h"
#include "manifold_uv/map/symmetric_weights.h"

namespace manifold_uv::detail {

// The sphere with a guarantee: Tutte, Maxwell-Cremona, central projection.
ComponentImage build_sphere(const LocalSurface& s, const Atlas& atlas) {
  ComponentImage b;
  const HalfedgeMesh he = oriented_halfedges(s.mesh);
  const SphereMapResult map = convex_sphere_map(he, symmetric_mean_value_weights(he, s.mesh.positions));
  b.vertex = map.position;
  double solid = 0;
  for (int f = 0; f < s.mesh.face_count(); ++f) {
    std::array<Eigen::Vector3d, 3> p;
    for (int k = 0; k < 3; ++k) p[k] = map.position[s.mesh.corner_vertex[3 * f + k]];
    b.corners.push_back(p);
    // Orientation in difference form, exact enough for tiny triangles.
    if (!(p[0].dot((p[1] - p[0]).cross(p[2] - p[0])) > 0)) ++b.flipped;
    solid += 2 * std::atan2(p[0].dot(p[1].cross(p[2])), 1 + p[0].dot(p[1]) + p[1].dot(p[2]) + p[2].dot(p[0]));
  }
  assign_sphere_charts(atlas, b);
  // On a coarse mesh a triangle's corners can be too far apart for any one chart; a rotation
  // of the sphere keeps the map valid, so try a fixed sequence of them and keep the best.
  auto without_chart = [](const ComponentImage& x) { return std::count(x.triangle_chart.begin(), x.triangle_chart.end(), -1); };
  if (without_chart(b) > 0 && b.corners.size() <= 20000) {
    std::mt19937_64 rng(20030512);
    std::normal_distribution<double> normal;
    ComponentImage best = b;
    const int trials = static_cast<int>(std::clamp<std::size_t>(2000000 / b.corners.size(), 64, 8192));
    for (int trial = 0; trial < trials && without_chart(best) > 0; ++trial) {
      const Eigen::Matrix3d R = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
      ComponentImage r = b;
      for (auto& v : r.vertex) v = R * v;
      for (auto& t : r.corners)
        for (auto& p : t) p = R * p;
      assign_sphere_charts(atlas, r);
      if (without_chart(r) < without_chart(best)) best = std::move(r);
    }
    b = std::move(best);
  }
  b.valid = b.flipped == 0 && std::abs(solid - 4 * M_PI) < 1e-9;
  if (!b.valid)
    b.failure = std::to_string(b.flipped) + " faces fold on the sphere (solid angles sum to " +
                std::to_string(solid / M_PI) + "π); the convex map lost precision (long limbs?)";
  return b;
}

}  // namespace manifold_uv::detail
