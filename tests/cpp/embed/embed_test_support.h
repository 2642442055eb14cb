#pragma once
// Shared by the embedding tests: embed an analytic mesh and measure the smooth surface
// against the analytic truth.
#include <gtest/gtest.h>

#include <cstdio>

#include "analytic_surfaces.h"
#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/mesh/triangulation.h"

namespace manifold_uv::testing {

struct Accuracy {
  double gaussian_rms, mean_rms;  // relative errors
  double area_error;              // relative
  double vertex_error_max;
  int samples;
};

/// Errors over the centroid and three inner points of every triangle; the Gaussian error is
/// relative to the RMS of the true K, or of the true H where K vanishes (the cylinder).
inline Accuracy measure(const ComponentEmbedding& e, const AnalyticSurface& s) {
  double dk = 0, dh = 0, tk = 0, th = 0;
  int n = 0;
  const Eigen::Vector3d points[4] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.2, 0.2}, {0.2, 0.6, 0.2}, {0.2, 0.2, 0.6}};
  for (int t = 0; t < static_cast<int>(e.map.triangles.size()); ++t)
    for (const auto& b : points) {
      const SurfacePoint p = e.evaluate(t, b);
      const Curvature c = s.curvature(p.position);
      dk += (p.gaussian - c.gaussian) * (p.gaussian - c.gaussian);
      dh += (p.mean - c.mean) * (p.mean - c.mean);
      tk += c.gaussian * c.gaussian;
      th += c.mean * c.mean;
      ++n;
    }
  Accuracy a;
  a.gaussian_rms = std::sqrt(dk / (tk > 1e-12 * th ? tk : th));
  a.mean_rms = std::sqrt(dh / th);
  a.area_error = std::abs(e.area - s.area) / s.area;
  a.vertex_error_max = e.vertex_error_max;
  a.samples = n;
  return a;
}

/// The OpenSubdiv limit surface of the same mesh against the same truth, at the feet of the
/// embedding's triangle centroids (issue #6, item 4: both surfaces side by side).
inline Accuracy limit_accuracy(const ComponentEmbedding& e, const AnalyticSurface& s, const LimitSurface& limit) {
  std::vector<Eigen::Vector3d> samples;
  for (int t = 0; t < static_cast<int>(e.map.triangles.size()); ++t)
    samples.push_back(e.evaluate(t, Eigen::Vector3d::Constant(1.0 / 3)).position);
  double dk = 0, dh = 0, tk = 0, th = 0;
  for (const ClosestPoint& foot : limit.closest_points(samples)) {
    const LimitPoint p = limit.evaluate(foot.face, foot.u, foot.v);
    const Curvature c = s.curvature(p.position);
    dk += (p.gaussian - c.gaussian) * (p.gaussian - c.gaussian);
    dh += (p.mean - c.mean) * (p.mean - c.mean);
    tk += c.gaussian * c.gaussian;
    th += c.mean * c.mean;
  }
  Accuracy a{};
  a.gaussian_rms = std::sqrt(dk / (tk > 1e-12 * th ? tk : th));
  a.mean_rms = std::sqrt(dh / th);
  a.samples = static_cast<int>(samples.size());
  return a;
}

inline void print(const char* name, const char* method, const Accuracy& a, const ComponentEmbedding& e) {
  std::printf("[ figures  ] %s %s: K rms %.3e, H rms %.3e, area %.3e, vertex max %.3e (%d samples, %.2f s)\n",
              name, method, a.gaussian_rms, a.mean_rms, a.area_error, a.vertex_error_max, a.samples, e.seconds);
}

/// A map built by hand from each vertex's exact canonical point (the sphere's radial
/// projection, the torus's and cylinder's angles, the disk's (x, y)), to measure the embedding
/// apart from the map builders' distortion.
inline ComponentMap ideal_map(const PolygonMesh& mesh, ManifoldKind kind,
                              const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& canonical) {
  ComponentMap m;
  m.manifold = kind;
  m.genus = kind == ManifoldKind::torus ? 1 : 0;
  const auto atlas = make_atlas(kind, m.genus);
  m.charts = atlas->chart_count();
  m.bijective = true;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    m.vertex_ids.push_back(v);
    m.vertex_canonical.push_back(canonical(mesh.positions[v]));
  }
  for (const auto& tri : triangulate(mesh).triangles) {
    std::array<Eigen::Vector3d, 3> P;
    for (int k = 0; k < 3; ++k) P[k] = m.vertex_canonical[tri[k]];
    int chart = -1;
    std::array<Eigen::Vector2d, 3> st;
    const int preferred = atlas->partition_chart(((P[0] + P[1] + P[2]) / 3).eval());
    for (int pass = 0; pass < 2 && chart < 0; ++pass)
      for (int c = 0; c < m.charts && chart < 0; ++c) {
        if (pass == 0 && c != preferred) continue;
        bool all = true;
        for (int k = 0; k < 3 && all; ++k) {
          const auto jet = atlas->canonical_to_chart(c, P[k]);
          all = jet.has_value();
          if (all) st[k] = jet->value;
        }
        // Periodic charts: the three corners must not straddle a chart's seam.
        if (all && (st[1] - st[0]).norm() + (st[2] - st[0]).norm() < 0.5) chart = c;
      }
    m.triangles.push_back(tri);
    m.triangle_chart.push_back(chart);
    m.corner_st.push_back(st);
    m.corner_canonical.push_back(P);
  }
  return m;
}

inline Eigen::Vector3d sphere_canonical(const Eigen::Vector3d& p) { return p.normalized(); }
inline Eigen::Vector3d torus_canonical(const Eigen::Vector3d& p, double R) {
  const double phi = std::atan2(p.y(), p.x()), th = std::atan2(p.z(), std::hypot(p.x(), p.y()) - R);
  return {(1.5 + std::cos(th)) * std::cos(phi), (1.5 + std::cos(th)) * std::sin(phi), std::sin(th)};
}

inline MeshEmbedding embed_with(const PolygonMesh& mesh, EmbedMethod method) {
  EmbedOptions o;
  o.method = method;
  return embed(mesh, o);
}

}  // namespace manifold_uv::testing
