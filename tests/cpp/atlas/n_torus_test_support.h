#pragma once
// Shared by the n-holed torus tests: deterministic random points in the polygon and charts.
#include <Eigen/Core>
#include <random>
#include <vector>

#include "manifold_uv/atlas/fundamental_polygon.h"

namespace manifold_uv::testing {

inline constexpr int kSamples = 100000;

// Uniform (in the Euclidean sense) points of the closed polygon, by rejection from the box
// [−Ω, Ω]². Fixed seed per genus.
inline std::vector<Complex> polygon_samples(const FundamentalPolygon& polygon, int count,
                                            unsigned seed = 1) {
  std::mt19937_64 rng(seed * 7919u + polygon.genus());
  std::uniform_real_distribution<double> u(-polygon.circumradius(), polygon.circumradius());
  std::vector<Complex> out;
  while (int(out.size()) < count) {
    const Complex z(u(rng), u(rng));
    if (polygon.contains(z, 0.0)) out.push_back(z);
  }
  return out;
}

// Uniform points of a chart co-domain: the square [−½,½]² or the disk of radius ½.
inline std::vector<Eigen::Vector2d> chart_samples(bool square, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Eigen::Vector2d> out;
  while (int(out.size()) < count) {
    const Eigen::Vector2d st(u(rng), u(rng));
    if (square || st.squaredNorm() <= 0.25) out.push_back(st);
  }
  return out;
}

}  // namespace manifold_uv::testing
