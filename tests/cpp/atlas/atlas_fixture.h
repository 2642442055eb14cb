#pragma once
// Shared by the atlas tests: the four atlases, area-uniform canonical points with a fixed
// seed, outward normals, and a printer for the measured figures.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "manifold_uv/atlas/atlas.h"
#include "manifold_uv/atlas/cylinder.h"
#include "manifold_uv/atlas/plane.h"
#include "manifold_uv/atlas/sphere.h"
#include "manifold_uv/atlas/torus.h"

namespace manifold_uv::test {

inline constexpr int kSamples = 100000;
inline constexpr std::uint64_t kSeed = 0x6d616e69666f6c64ULL;  // "manifold"
inline constexpr double kMajorRadius = 1.5;

inline std::vector<std::unique_ptr<Atlas>> all_atlases() {
  std::vector<std::unique_ptr<Atlas>> atlases;
  atlases.push_back(std::make_unique<PlaneAtlas>());
  atlases.push_back(std::make_unique<CylinderAtlas>());
  atlases.push_back(std::make_unique<SphereAtlas>());
  atlases.push_back(std::make_unique<TorusAtlas>());
  return atlases;
}

inline std::string name(const Atlas& atlas) { return to_string(atlas.kind()); }

inline double uniform(std::mt19937_64& rng) {
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

/// A canonical point, uniformly distributed by area.
inline Eigen::Vector3d uniform_point(ManifoldKind kind, std::mt19937_64& rng) {
  switch (kind) {
    case ManifoldKind::plane:
      return {uniform(rng), uniform(rng), 0.0};
    case ManifoldKind::cylinder: {
      const double theta = 2.0 * M_PI * uniform(rng);
      return {std::cos(theta), uniform(rng) - 0.5, std::sin(theta)};
    }
    case ManifoldKind::sphere: {
      std::normal_distribution<double> normal;
      Eigen::Vector3d P;
      do {
        P = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
      } while (P.norm() < 1e-3);
      return P.normalized();
    }
    case ManifoldKind::torus: {
      // The area element is (3/2 + cos θ) dθ dφ: rejection sampling in θ.
      double theta;
      do {
        theta = 2.0 * M_PI * uniform(rng);
      } while (uniform(rng) * (kMajorRadius + 1.0) > kMajorRadius + std::cos(theta));
      const double phi = 2.0 * M_PI * uniform(rng);
      const double ring = kMajorRadius + std::cos(theta);
      return {ring * std::cos(phi), ring * std::sin(phi), std::sin(theta)};
    }
    case ManifoldKind::n_torus:
      break;
  }
  return Eigen::Vector3d::Constant(std::nan(""));
}

/// The outward unit normal of the canonical surface at P (+z for the plane).
inline Eigen::Vector3d outward_normal(ManifoldKind kind, const Eigen::Vector3d& P) {
  switch (kind) {
    case ManifoldKind::plane:
      return Eigen::Vector3d::UnitZ();
    case ManifoldKind::cylinder:
      return Eigen::Vector3d(P.x(), 0.0, P.z()).normalized();
    case ManifoldKind::sphere:
      return P.normalized();
    case ManifoldKind::torus: {
      const Eigen::Vector3d axis_point =
          kMajorRadius * Eigen::Vector3d(P.x(), P.y(), 0.0).normalized();
      return (P - axis_point).normalized();
    }
    case ManifoldKind::n_torus:
      break;
  }
  return Eigen::Vector3d::Constant(std::nan(""));
}

/// A uniformly random point of the unit square, at least `margin` inside it.
inline Eigen::Vector2d random_st(std::mt19937_64& rng, double margin = 0.0) {
  return Eigen::Vector2d(margin + (1.0 - 2.0 * margin) * uniform(rng),
                         margin + (1.0 - 2.0 * margin) * uniform(rng));
}

/// Prints one measured figure to the test log.
inline void report(const std::string& what, const Atlas& atlas, double value) {
  std::cout << "[ figure   ] " << name(atlas) << ": " << what << " = " << value << std::endl;
}

}  // namespace manifold_uv::test
