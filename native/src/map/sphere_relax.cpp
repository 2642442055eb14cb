#include "manifold_uv/map/sphere_relax.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/map/distortion.h"
#include "manifold_uv/map/repair.h"

namespace manifold_uv {

RelaxStats relax_sphere(const HalfedgeMesh& mesh, const std::vector<double>& weights, int sweeps,
                        std::vector<Eigen::Vector3d>& sphere) {
  if (sweeps < 0)
    throw InputError("relax_sphere needs a non-negative number of sweeps, got " +
                     std::to_string(sweeps));
  if (static_cast<int>(weights.size()) != mesh.halfedge_count() ||
      static_cast<int>(sphere.size()) != mesh.vertex_count())
    throw InputError("relax_sphere needs one weight per halfedge (" +
                     std::to_string(mesh.halfedge_count()) + ") and one point per vertex (" +
                     std::to_string(mesh.vertex_count()) + ")");
  for (int h = 0; h < mesh.halfedge_count(); ++h)
    if (mesh.is_boundary(h))
      throw InputError("relax_sphere needs a closed mesh, halfedge " + std::to_string(h) +
                       " is on a boundary");
  RelaxStats stats;
  std::vector<int> ring;
  for (int sweep = 0; sweep < sweeps; ++sweep)
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      const int first = mesh.vertex_halfedge(v);
      if (first < 0) continue;
      ring.clear();
      Eigen::Vector3d target = Eigen::Vector3d::Zero();
      for (int h = first;;) {
        ring.push_back(h);
        target += weights[h] * sphere[mesh.head(h)];
        h = mesh.rotate(h);
        if (h == first) break;
      }
      if (!(target.norm() > 0)) continue;
      target.normalize();
      const Eigen::Vector3d from = sphere[v];
      if ((target - from).squaredNorm() == 0) continue;
      // Face of h: (v, head(h), head(next(h))).
      auto in_kernel = [&](const Eigen::Vector3d& p) {
        for (int h : ring)
          if (!(sphere_orientation(p, sphere[mesh.head(h)], sphere[mesh.head(mesh.next(h))]) > 0))
            return false;
        return true;
      };
      double t = 1;
      int halvings = 0;
      Eigen::Vector3d p = target;
      while (!in_kernel(p)) {
        if (++halvings > 30) break;
        t /= 2;
        p = (from + t * (target - from)).normalized();
      }
      if (halvings > 30) {
        ++stats.refused;
        continue;
      }
      sphere[v] = p;
      ++stats.moves;
      stats.shortened += halvings > 0;
    }
  return stats;
}

std::vector<double> sphere_stretch_weights(const HalfedgeMesh& mesh,
                                           const std::vector<Eigen::Vector3d>& positions,
                                           const std::vector<double>& weights,
                                           const std::vector<Eigen::Vector3d>& sphere) {
  const int nv = mesh.vertex_count();
  if (static_cast<int>(positions.size()) != nv || static_cast<int>(sphere.size()) != nv ||
      static_cast<int>(weights.size()) != mesh.halfedge_count())
    throw InputError(
        "sphere_stretch_weights needs positions and sphere points per vertex and "
        "weights per halfedge");
  std::vector<double> sum(nv, 0), area(nv, 0);
  for (int f = 0; f < mesh.face_count(); ++f) {
    const int h = mesh.face_halfedge(f);
    const std::array<int, 3> v{mesh.tail(h), mesh.head(h), mesh.head(mesh.next(h))};
    const TriangleDistortion d =
        triangle_distortion({positions[v[0]], positions[v[1]], positions[v[2]]},
                            {sphere[v[0]], sphere[v[1]], sphere[v[2]]});
    if (!(d.mesh_area > 0)) continue;
    double s2 = 1e24;
    if (d.sigma2 > 0)
      s2 = std::min(s2, (1 / (d.sigma1 * d.sigma1) + 1 / (d.sigma2 * d.sigma2)) / 2);
    for (int x : v) sum[x] += d.mesh_area * s2, area[x] += d.mesh_area;
  }
  std::vector<double> out(weights.size());
  for (int h = 0; h < mesh.halfedge_count(); ++h) {
    const int j = mesh.head(h);
    const double s = area[j] > 0 ? std::sqrt(sum[j] / area[j]) : 1.0;
    out[h] = weights[h] / s;
  }
  return out;
}

}  // namespace manifold_uv
