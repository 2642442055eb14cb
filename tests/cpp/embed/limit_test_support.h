#pragma once
// Meshes and domain sampling shared by the limit-surface tests.
#include <cmath>
#include <random>
#include <vector>

#include "generated_meshes.h"
#include "manifold_uv/embed/limit_surface.h"

namespace manifold_uv::testing {

/// A closed prism over a regular n-gon (radius 1, height 1), wound outwards: two n-gons and n
/// quads, so Catmull-Clark meets n-gons (and triangles for n = 3) beside quads.
inline PolygonMesh prism(int n) {
  PolygonMesh m;
  for (int z = 0; z < 2; ++z)
    for (int i = 0; i < n; ++i)
      m.positions.push_back({std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), z - 0.5});
  std::vector<int> bottom, top;
  for (int i = 0; i < n; ++i) bottom.push_back(n - 1 - i), top.push_back(n + i);
  m.add_face(bottom);
  m.add_face(top);
  for (int i = 0; i < n; ++i) m.add_face({i, (i + 1) % n, n + (i + 1) % n, n + i});
  return m;
}

/// A uniformly random (u, v) in the Bfr domain of a face with `corners` corners under `scheme`,
/// laid out as the header documents (sub-face tiles for Catmull-Clark non-quads). `margin`
/// keeps the point that far inside its piece.
inline Eigen::Vector2d random_face_point(const std::string& scheme, int corners, std::mt19937& rng,
                                         double margin = 0) {
  std::uniform_real_distribution<double> unit(margin, 1 - margin);
  double a = unit(rng), b = unit(rng);
  if (scheme == "loop") {
    if (a + b > 1) a = 1 - a, b = 1 - b;
    return {a, b};
  }
  if (corners == 4) return {a, b};
  const int width = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(corners))));
  const int sub = std::uniform_int_distribution<int>(0, corners - 1)(rng);
  return {sub % width + 0.5 * a, sub / width + 0.5 * b};
}

/// Whether a (u, v) from random_face_point lies within `eps` (in the piece's own unit
/// coordinates, max norm) of a corner of its quad, triangle or sub-face tile: where Bfr puts
/// Gregory patches around extraordinary vertices and n-gon centres.
inline bool near_piece_corner(const std::string& scheme, int corners, Eigen::Vector2d uv,
                              double eps) {
  std::vector<Eigen::Vector2d> tips;
  if (scheme == "loop") {
    tips = {{0, 0}, {1, 0}, {0, 1}};
  } else {
    if (corners != 4) uv = 2 * (uv - Eigen::Vector2d(std::floor(uv[0]), std::floor(uv[1])));
    tips = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  }
  for (const Eigen::Vector2d& t : tips)
    if ((uv - t).lpNorm<Eigen::Infinity>() < eps) return true;
  return false;
}

/// Distance from p to the torus of radii R (around z) and r, and the angle theta of the tube.
inline double torus_distance(const Eigen::Vector3d& p, double R, double r, double* theta) {
  const double rho = std::hypot(p.x(), p.y());
  *theta = std::atan2(p.z(), rho - R);
  return std::hypot(rho - R, p.z()) - r;
}

}  // namespace manifold_uv::testing
