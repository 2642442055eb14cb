#pragma once
// Meshes sampled from analytic surfaces, wound outward, with their exact curvatures: the
// ground truth of the embedding's accuracy tests.
#include <cmath>
#include <functional>

#include "generated_meshes.h"
#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv::testing {

/// Gaussian and mean curvature (positive on a sphere with outward normals) of the surface
/// near a point, read at that point's foot on the surface.
struct Curvature {
  double gaussian, mean;
};

struct AnalyticSurface {
  PolygonMesh mesh;
  std::function<Curvature(const Eigen::Vector3d&)> curvature;
  double area;
};

inline AnalyticSurface sphere_surface(double radius, int levels) {
  AnalyticSurface s{icosphere(levels), nullptr, 4 * M_PI * radius * radius};
  for (auto& p : s.mesh.positions) p *= radius;
  s.curvature = [radius](const Eigen::Vector3d&) {
    return Curvature{1 / (radius * radius), 1 / radius};
  };
  return s;
}

/// Radii R > r; nu segments around the axis, nv around the tube.
inline AnalyticSurface torus_surface(double R, double r, int nu, int nv) {
  AnalyticSurface s{{}, nullptr, 4 * M_PI * M_PI * R * r};
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double phi = 2 * M_PI * i / nu, th = 2 * M_PI * j / nv;
      s.mesh.positions.push_back({(R + r * std::cos(th)) * std::cos(phi),
                                  (R + r * std::cos(th)) * std::sin(phi), r * std::sin(th)});
    }
  auto id = [&](int i, int j) { return (j % nv) * nu + (i % nu); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      s.mesh.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  s.curvature = [R, r](const Eigen::Vector3d& p) {
    const double c = std::cos(std::atan2(p.z(), std::hypot(p.x(), p.y()) - R));
    return Curvature{c / (r * (R + r * c)), (R + 2 * r * c) / (2 * r * (R + r * c))};
  };
  return s;
}

/// Open cylinder of radius r around the y axis, y in [0, height].
inline AnalyticSurface cylinder_surface(double r, double height, int nu, int nv) {
  AnalyticSurface s{{}, nullptr, 2 * M_PI * r * height};
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double phi = 2 * M_PI * i / nu;
      s.mesh.positions.push_back({r * std::cos(phi), height * j / nv, r * std::sin(phi)});
    }
  auto id = [&](int i, int j) { return j * nu + (i % nu); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      s.mesh.add_face({id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)});
  s.curvature = [r](const Eigen::Vector3d&) { return Curvature{0.0, 1 / (2 * r)}; };
  return s;
}

/// z = a (x² + y²) over the unit disk: rings k = 0..rings of 6k vertices, wound counter-
/// clockwise seen from above (normals up, so the mean curvature is negative).
inline AnalyticSurface paraboloid_surface(double a, int rings) {
  AnalyticSurface s;
  auto lift = [a](double x, double y) { return Eigen::Vector3d(x, y, a * (x * x + y * y)); };
  s.mesh.positions.push_back(lift(0, 0));
  std::vector<int> start{0};
  for (int k = 1; k <= rings; ++k) {
    start.push_back(s.mesh.vertex_count());
    for (int i = 0; i < 6 * k; ++i) {
      const double th = 2 * M_PI * i / (6 * k), rho = double(k) / rings;
      s.mesh.positions.push_back(lift(rho * std::cos(th), rho * std::sin(th)));
    }
  }
  for (int k = 1; k <= rings; ++k) {
    const int n_in = k == 1 ? 1 : 6 * (k - 1), n_out = 6 * k;
    auto in = [&](int i) { return start[k - 1] + (i % n_in); };
    auto out = [&](int i) { return start[k] + (i % n_out); };
    if (k == 1) {
      for (int i = 0; i < 6; ++i) s.mesh.add_face({0, out(i), out(i + 1)});
      continue;
    }
    // Zipper by angle: advance whichever ring's next vertex comes first.
    int i = 0, o = 0;
    while (i < n_in || o < n_out) {
      const double next_in = double(i + 1) / n_in, next_out = double(o + 1) / n_out;
      if (o < n_out && (i >= n_in || next_out <= next_in)) {
        s.mesh.add_face({in(i), out(o), out(o + 1)});
        ++o;
      } else {
        s.mesh.add_face({in(i), out(o), in(i + 1)});
        ++i;
      }
    }
  }
  const double w = 1 + 4 * a * a;
  s.area = M_PI / (6 * a * a) * (std::pow(w, 1.5) - 1);
  s.curvature = [a](const Eigen::Vector3d& p) {
    const double q = 4 * a * a * (p.x() * p.x() + p.y() * p.y()), w = 1 + q;
    return Curvature{4 * a * a / (w * w), -a * (2 + q) / std::pow(w, 1.5)};
  };
  return s;
}

}  // namespace manifold_uv::testing
