#include "manifold_uv/map/sphere_stretch.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/map/convex_sphere_map.h"
#include "manifold_uv/map/distortion.h"
#include "manifold_uv/map/repair.h"

namespace manifold_uv {
namespace {

// Squared L2 stretch of the image → mesh map of one triangle, with its mesh area.
double triangle_stretch2(const std::array<Eigen::Vector3d, 3>& mesh,
                         const std::array<Eigen::Vector3d, 3>& image, double& mesh_area) {
  const TriangleDistortion d = triangle_distortion(mesh, image);
  mesh_area = d.mesh_area;
  if (!(d.sigma2 > 0)) return 1e24;
  return std::min(1e24, (1 / (d.sigma1 * d.sigma1) + 1 / (d.sigma2 * d.sigma2)) / 2);
}

void check_sizes(const std::vector<std::array<int, 3>>& triangles, std::size_t positions,
                 std::size_t sphere, const char* who) {
  if (positions != sphere)
    throw InputError(std::string(who) +
                     " needs one sphere point per vertex: " + std::to_string(positions) +
                     " positions, " + std::to_string(sphere) + " sphere points");
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int v : triangles[t])
      if (v < 0 || static_cast<std::size_t>(v) >= positions)
        throw InputError(std::string(who) + ": triangle " + std::to_string(t) + " names vertex " +
                         std::to_string(v) + ", out of range for " + std::to_string(positions) +
                         " vertices");
}

std::vector<std::array<int, 3>> mesh_triangles(const HalfedgeMesh& m) {
  std::vector<std::array<int, 3>> t(m.face_count());
  for (int f = 0; f < m.face_count(); ++f) {
    const int h = m.face_halfedge(f);
    t[f] = {m.tail(h), m.head(h), m.head(m.next(h))};
  }
  return t;
}

}  // namespace

std::vector<double> sphere_vertex_stretch(const std::vector<std::array<int, 3>>& triangles,
                                          const std::vector<Eigen::Vector3d>& positions,
                                          const std::vector<Eigen::Vector3d>& sphere) {
  check_sizes(triangles, positions.size(), sphere.size(), "sphere_vertex_stretch");
  std::vector<double> sum(positions.size(), 0), area(positions.size(), 0);
  for (const auto& t : triangles) {
    double a = 0;
    const double s2 = triangle_stretch2({positions[t[0]], positions[t[1]], positions[t[2]]},
                                        {sphere[t[0]], sphere[t[1]], sphere[t[2]]}, a);
    if (!(a > 0)) continue;
    for (int v : t) sum[v] += a * s2, area[v] += a;
  }
  std::vector<double> out(positions.size(), 1.0);
  for (std::size_t v = 0; v < out.size(); ++v)
    if (area[v] > 0) out[v] = std::sqrt(sum[v] / area[v]);
  return out;
}

double sphere_stretch_l2(const std::vector<std::array<int, 3>>& triangles,
                         const std::vector<Eigen::Vector3d>& positions,
                         const std::vector<Eigen::Vector3d>& sphere) {
  check_sizes(triangles, positions.size(), sphere.size(), "sphere_stretch_l2");
  double mesh_total = 0, image_total = 0, sum = 0;
  for (const auto& t : triangles) {
    double a = 0;
    const std::array<Eigen::Vector3d, 3> image{sphere[t[0]], sphere[t[1]], sphere[t[2]]};
    const double s2 =
        triangle_stretch2({positions[t[0]], positions[t[1]], positions[t[2]]}, image, a);
    if (!(a > 0)) continue;
    mesh_total += a;
    image_total += 0.5 * (image[1] - image[0]).cross(image[2] - image[0]).norm();
    sum += a * s2;
  }
  if (!(mesh_total > 0 && image_total > 0)) return INFINITY;
  return std::sqrt(image_total / mesh_total) * std::sqrt(sum / mesh_total);
}

bool sphere_map_valid(const std::vector<std::array<int, 3>>& triangles,
                      const std::vector<Eigen::Vector3d>& sphere) {
  double solid = 0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d &a = sphere[t[0]], &b = sphere[t[1]], &c = sphere[t[2]];
    if (!(sphere_orientation(a, b, c) > 0)) return false;
    solid += 2 * std::atan2(a.dot(b.cross(c)), 1 + a.dot(b) + b.dot(c) + c.dot(a));
  }
  return std::abs(solid - 4 * M_PI) < 1e-9;
}

SphereStretchStats minimise_sphere_stretch(const HalfedgeMesh& mesh,
                                           const std::vector<Eigen::Vector3d>& positions,
                                           const std::vector<double>& weights, int outer_face,
                                           const SphereStretchOptions& options,
                                           std::vector<Eigen::Vector3d>& sphere) {
  const int nv = mesh.vertex_count(), nh = mesh.halfedge_count();
  if (static_cast<int>(positions.size()) != nv || static_cast<int>(sphere.size()) != nv ||
      static_cast<int>(weights.size()) != nh)
    throw InputError(
        "minimise_sphere_stretch needs one position and one sphere point per vertex (" +
        std::to_string(nv) + ") and one weight per halfedge (" + std::to_string(nh) + ")");
  if (outer_face < 0 || outer_face >= mesh.face_count())
    throw InputError("minimise_sphere_stretch: outer face " + std::to_string(outer_face) +
                     " is out of range for " + std::to_string(mesh.face_count()) + " faces");
  if (options.rounds < 0 || options.retries < 0 || options.smoothing < 0 ||
      !(options.exponent > 0) || !(options.min_gain >= 0) || !(options.clamp > 1))
    throw InputError(
        "minimise_sphere_stretch needs rounds, retries and smoothing >= 0, exponent > 0, "
        "min_gain >= 0 and clamp > 1");
  for (int h = 0; h < nh; ++h) {
    if (mesh.is_boundary(h))
      throw InputError("minimise_sphere_stretch needs a closed mesh, halfedge " +
                       std::to_string(h) + " is on a boundary");
    if (!(weights[h] > 0) || weights[h] != weights[mesh.twin(h)])
      throw InputError("minimise_sphere_stretch needs positive symmetric weights, halfedge " +
                       std::to_string(h) + " has " + std::to_string(weights[h]) +
                       " against its twin's " + std::to_string(weights[mesh.twin(h)]));
  }
  const std::vector<std::array<int, 3>> triangles = mesh_triangles(mesh);
  SphereStretchStats stats;
  stats.stretch_before = stats.stretch_after = sphere_stretch_l2(triangles, positions, sphere);

  std::vector<double> best_weights = weights, trial(nh);
  std::vector<double> sigma = sphere_vertex_stretch(triangles, positions, sphere);
  double exponent = options.exponent;
  int retries = 0;
  while (stats.rounds < options.rounds) {
    ++stats.rounds;
    std::vector<double> log_sigma(nv), ring_sum(nv), ring_count(nv);
    for (int v = 0; v < nv; ++v) log_sigma[v] = std::log(sigma[v]);
    for (int pass = 0; pass < options.smoothing; ++pass) {
      std::fill(ring_sum.begin(), ring_sum.end(), 0.0);
      std::fill(ring_count.begin(), ring_count.end(), 0.0);
      for (int h = 0; h < nh; ++h)
        ring_sum[mesh.tail(h)] += log_sigma[mesh.head(h)], ++ring_count[mesh.tail(h)];
      for (int v = 0; v < nv; ++v)
        if (ring_count[v] > 0) log_sigma[v] = (log_sigma[v] + ring_sum[v] / ring_count[v]) / 2;
    }
    // Normalised by the geometric mean, so the weights keep their overall scale.
    double log_mean = 0;
    for (double l : log_sigma) log_mean += l;
    log_mean /= nv;
    const double bound = std::log(options.clamp);
    for (int h = 0; h < nh; ++h) {
      // Floating-point addition commutes, so h and twin(h) get the very same factor.
      const double lf =
          exponent * (log_sigma[mesh.tail(h)] + log_sigma[mesh.head(h)] - 2 * log_mean);
      trial[h] = best_weights[h] * std::exp(-std::clamp(lf, -bound, bound));
    }
    std::vector<Eigen::Vector3d> next = convex_sphere_map(mesh, trial, outer_face).position;
    const double s = sphere_map_valid(triangles, next)
                         ? sphere_stretch_l2(triangles, positions, next)
                         : INFINITY;
    if (s < stats.stretch_after) {
      const double gain = 1 - s / stats.stretch_after;
      sphere = std::move(next);
      best_weights.swap(trial);
      stats.stretch_after = s;
      ++stats.kept;
      if (gain < options.min_gain) break;
      sigma = sphere_vertex_stretch(triangles, positions, sphere);
    } else {
      if (++retries > options.retries) break;
      exponent /= 2;
    }
  }
  stats.weights = std::move(best_weights);
  return stats;
}

}  // namespace manifold_uv
