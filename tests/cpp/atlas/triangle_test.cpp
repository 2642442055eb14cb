// Manifold triangles of §5.2: corners reproduce, barycentric coordinates invert the triangle
// point, the sphere's Gnomonic triangle is bounded by great arcs, and a triangle held by two
// charts names the same manifold points from either.
#include <gtest/gtest.h>

#include "atlas_fixture.h"

namespace manifold_uv::test {
namespace {

using Corners = std::array<Eigen::Vector2d, 3>;

// A random triangle of size up to 0.2 around a random point of the unit square, kept 0.1
// inside it (so the sphere's great arcs stay inside the chart), with edges of at least 0.02
// and not too flat: the inverse's rounding error grows like 1e-16 / size.
Corners random_triangle(std::mt19937_64& rng) {
  const Eigen::Vector2d centre = random_st(rng, 0.2);
  for (;;) {
    Corners corners;
    for (auto& corner : corners) {
      corner = centre + 0.1 * Eigen::Vector2d(2 * uniform(rng) - 1, 2 * uniform(rng) - 1);
    }
    const Eigen::Vector2d e1 = corners[1] - corners[0], e2 = corners[2] - corners[0];
    const bool large = std::min({e1.norm(), e2.norm(), (corners[2] - corners[1]).norm()}) > 0.02;
    if (large && std::abs(e1.x() * e2.y() - e1.y() * e2.x()) > 0.1 * e1.norm() * e2.norm()) {
      return corners;
    }
  }
}

// Random barycentric coordinates: uniform in the triangle, then scaled by 1.2 about its
// centroid, so some points lie a little outside it.
Eigen::Vector3d random_bary(std::mt19937_64& rng) {
  double u = uniform(rng), v = uniform(rng);
  if (u + v > 1.0) {
    u = 1.0 - u;
    v = 1.0 - v;
  }
  const Eigen::Vector3d centroid = Eigen::Vector3d::Constant(1.0 / 3.0);
  return centroid + 1.2 * (Eigen::Vector3d(u, v, 1.0 - u - v) - centroid);
}

// For the sphere the inverse's conditioning is that of the Gnomonic triangle: its corners
// must not lie near one great circle. Lines that are straight in a latitude-longitude chart are
// not great arcs, so a well-shaped chart triangle can still be one; keep those whose flat
// triangle's plane passes at least 1/2 from the centre (rounding grows like 1 / that distance).
bool well_shaped_on_sphere(const Atlas& atlas, int c, const Corners& corners) {
  if (atlas.kind() != ManifoldKind::sphere) return true;
  std::array<Eigen::Vector3d, 3> P;
  for (int i = 0; i < 3; ++i) P[i] = atlas.chart_to_canonical(c, corners[i]).value;
  const Eigen::Vector3d n = (P[1] - P[0]).cross(P[2] - P[0]);
  return std::abs(n.dot(P[0])) > 0.5 * n.norm();
}

TEST(AtlasTriangle, CornersAndInverse) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 70);
    double corner_error = 0.0, inverse_error = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      const int c = static_cast<int>(rng() % atlas->chart_count());
      const Corners corners = random_triangle(rng);
      if (!well_shaped_on_sphere(*atlas, c, corners)) continue;
      for (int i = 0; i < 3; ++i) {
        corner_error = std::max(
            corner_error,
            (atlas->triangle_point(c, corners, Eigen::Vector3d::Unit(i)) - corners[i]).norm());
      }
      const Eigen::Vector3d bary = random_bary(rng);
      const Eigen::Vector2d st = atlas->triangle_point(c, corners, bary);
      inverse_error =
          std::max(inverse_error, (atlas->triangle_barycentric(c, corners, st) - bary).norm());
    }
    report("max |triangle_point(corner) − corner|", *atlas, corner_error);
    report("max |triangle_barycentric(triangle_point(β)) − β|", *atlas, inverse_error);
    EXPECT_LE(corner_error, 1e-12);
    EXPECT_LE(inverse_error, 1e-12);
  }
}

// The Gnomonic point lies on the sphere, inside the triangle bounded by the great circles
// through its corners, and on the great circle of an edge when one β is 0.
TEST(AtlasTriangle, SphereTrianglesAreBoundedByGreatArcs) {
  SphereAtlas sphere;
  std::mt19937_64 rng(kSeed + 71);
  double outside = 0.0, off_edge = 0.0;
  for (int n = 0; n < kSamples; ++n) {
    const int c = static_cast<int>(rng() % 6);
    Corners corners = random_triangle(rng);
    std::array<Eigen::Vector3d, 3> P;
    for (int i = 0; i < 3; ++i) P[i] = sphere.chart_to_canonical(c, corners[i]).value;
    if (P[0].dot(P[1].cross(P[2])) < 0) {  // orient it, so "inside" is one side of each arc
      std::swap(corners[1], corners[2]);
      std::swap(P[1], P[2]);
    }
    Eigen::Vector3d bary(uniform(rng), uniform(rng), uniform(rng));
    bary /= bary.sum();
    const Eigen::Vector3d Q =
        sphere.chart_to_canonical(c, sphere.triangle_point(c, corners, bary)).value;
    for (int i = 0; i < 3; ++i) {
      outside = std::max(outside, -P[i].cross(P[(i + 1) % 3]).normalized().dot(Q));
    }
    // On the edge P0 P1 (β2 = 0), Q is on their great circle.
    const double w = uniform(rng);
    const Eigen::Vector3d E =
        sphere.chart_to_canonical(c, sphere.triangle_point(c, corners, {1 - w, w, 0})).value;
    off_edge = std::max(off_edge, std::abs(P[0].cross(P[1]).normalized().dot(E)));
  }
  report("max distance outside the great-arc triangle", sphere, outside);
  report("max distance of an edge point from its great circle", sphere, off_edge);
  EXPECT_LE(outside, 1e-12);
  EXPECT_LE(off_edge, 1e-12);
}

// A triangle inside the overlap of two charts gives the same manifold point whichever of
// them evaluates it (eq. 46: the transitions are translations; on the sphere the triangle
// lives on the canonical surface).
TEST(AtlasTriangle, SamePointFromEitherSharedChart) {
  std::vector<std::unique_ptr<Atlas>> atlases;
  atlases.push_back(std::make_unique<CylinderAtlas>());
  atlases.push_back(std::make_unique<SphereAtlas>());
  atlases.push_back(std::make_unique<TorusAtlas>());
  for (const auto& atlas : atlases) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 72);
    double worst = 0.0;
    long long checked = 0;
    for (int n = 0; n < kSamples; ++n) {
      const ManifoldPoint point = atlas->manifold_point(uniform_point(atlas->kind(), rng));
      // Two charts that both hold the point 0.15 inside their squares.
      std::vector<ChartPoint> deep;
      for (const ChartPoint& a : point) {
        if (std::min({a.st.x(), 1 - a.st.x(), a.st.y(), 1 - a.st.y()}) > 0.15) deep.push_back(a);
      }
      if (deep.size() < 2) continue;
      const ChartPoint a = deep[0], b = deep[1];
      Corners in_a, in_b;
      for (int i = 0; i < 3; ++i) {
        in_a[i] = a.st + 0.05 * Eigen::Vector2d(2 * uniform(rng) - 1, 2 * uniform(rng) - 1);
        in_b[i] = atlas->transition(a.chart, b.chart, in_a[i])->value;
      }
      const Eigen::Vector3d bary = random_bary(rng);
      const Eigen::Vector3d Pa =
          atlas->chart_to_canonical(a.chart, atlas->triangle_point(a.chart, in_a, bary)).value;
      const Eigen::Vector3d Pb =
          atlas->chart_to_canonical(b.chart, atlas->triangle_point(b.chart, in_b, bary)).value;
      worst = std::max(worst, (Pa - Pb).norm());
      ++checked;
    }
    report("max distance between the two charts' triangle points", *atlas, worst);
    report("triangles checked", *atlas, static_cast<double>(checked));
    EXPECT_LE(worst, 1e-12);
    EXPECT_GT(checked, kSamples / 10);
  }
}

}  // namespace
}  // namespace manifold_uv::test
