// LimitSurface against analytic truth: Loop on an icosphere vs the sphere, Catmull-Clark on a
// torus grid vs the torus, a planar grid stays planar; derivatives vs finite differences; the
// documented parameter domains; bad input.
#include "manifold_uv/embed/limit_surface.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>

#include "limit_test_support.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

using testing::icosphere;
using testing::prism;
using testing::quad_grid;
using testing::random_face_point;

TEST(LimitSurface, SchemeFollowsFaceSizes) {
  EXPECT_EQ(LimitSurface(icosphere(1)).scheme(), "loop");
  EXPECT_EQ(LimitSurface(quad_grid(3, 3, false, false)).scheme(), "catmark");
  EXPECT_EQ(LimitSurface(prism(3)).scheme(), "catmark");
  EXPECT_EQ(LimitSurface(prism(5)).face_count(), 7);
}

TEST(LimitSurface, LoopLimitOfIcosphereIsNearlyTheSphere) {
  const PolygonMesh mesh = icosphere(4);  // 5120 triangles
  const LimitSurface limit(mesh);
  std::mt19937 rng(1);
  double radius_error_max = 0, k_unit_sq = 0, k_local_sq = 0, h_unit_sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const int f = std::uniform_int_distribution<int>(0, mesh.face_count() - 1)(rng);
    const Eigen::Vector2d uv = random_face_point("loop", 3, rng);
    const LimitPoint p = limit.evaluate(f, uv[0], uv[1]);
    const double r = p.position.norm();
    radius_error_max = std::max(radius_error_max, std::abs(r - 1));
    EXPECT_GT(p.normal.dot(p.position) / r, 0.999) << "normal not outward on face " << f;
    k_unit_sq += std::pow(p.gaussian - 1, 2);
    k_local_sq += std::pow(p.gaussian * r * r - 1, 2);
    h_unit_sq += std::pow(p.mean - 1, 2);
  }
  const double k_unit = std::sqrt(k_unit_sq / n), k_local = std::sqrt(k_local_sq / n);
  const double h_unit = std::sqrt(h_unit_sq / n);
  std::cout << "Loop limit of the icosphere (5120 faces): max | |S| - 1 | = " << radius_error_max
            << ", K RMS error vs 1 = " << 100 * k_unit << "%, vs 1/|S|^2 = " << 100 * k_local
            << "%, H RMS error vs 1 = " << 100 * h_unit << "%\n";
  EXPECT_LT(radius_error_max, 2e-3);
  EXPECT_LT(k_unit, 0.06);
  EXPECT_LT(k_local, 0.06);
  EXPECT_LT(h_unit, 0.03);
}

TEST(LimitSurface, CatmullClarkLimitOfTorusGridIsNearlyTheTorus) {
  const double R = 1.5, r = 1;  // quad_grid's torus
  const PolygonMesh mesh = quad_grid(96, 64, true, true);
  const LimitSurface limit(mesh);
  EXPECT_EQ(limit.scheme(), "catmark");
  std::mt19937 rng(2);
  double distance_max = 0, k_sq = 0, k_norm_sq = 0, h_sq = 0, h_norm_sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const int f = std::uniform_int_distribution<int>(0, mesh.face_count() - 1)(rng);
    const Eigen::Vector2d uv = random_face_point("catmark", 4, rng);
    const LimitPoint p = limit.evaluate(f, uv[0], uv[1]);
    double theta = 0;
    distance_max =
        std::max(distance_max, std::abs(testing::torus_distance(p.position, R, r, &theta)));
    const double k = std::cos(theta) / (r * (R + r * std::cos(theta)));
    const double h = (R + 2 * r * std::cos(theta)) / (2 * r * (R + r * std::cos(theta)));
    k_sq += std::pow(p.gaussian - k, 2), k_norm_sq += k * k;
    h_sq += std::pow(p.mean - h, 2), h_norm_sq += h * h;
  }
  const double k_rel = std::sqrt(k_sq / k_norm_sq), h_rel = std::sqrt(h_sq / h_norm_sq);
  std::cout << "Catmull-Clark limit of a 96 x 64 torus grid: max distance to the torus = "
            << distance_max << ", K RMS error " << 100 * k_rel << "% of RMS K, H RMS error "
            << 100 * h_rel << "% of RMS H\n";
  EXPECT_LT(distance_max, 5e-3);
  EXPECT_LT(k_rel, 0.005);
  EXPECT_LT(h_rel, 0.01);
}

TEST(LimitSurface, CatmullClarkLimitOfOpenCylinderGridIsNearlyTheCylinder) {
  // quad_grid's cylinder: radius 1 around y, |y| <= 1/2, wound so that normals point inwards.
  const PolygonMesh mesh = quad_grid(64, 16, true, false);
  const LimitSurface limit(mesh);
  std::mt19937 rng(7);
  double distance_max = 0, k_sq = 0, h_sq = 0, rim_distance_max = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const int f = std::uniform_int_distribution<int>(0, mesh.face_count() - 1)(rng);
    const Eigen::Vector2d uv = random_face_point("catmark", 4, rng);
    const LimitPoint p = limit.evaluate(f, uv[0], uv[1]);
    const double radial = std::hypot(p.position.x(), p.position.z());
    distance_max = std::max(distance_max, std::abs(radial - 1));
    EXPECT_LT(p.normal.dot(Eigen::Vector3d(p.position.x(), 0, p.position.z())) / radial, -0.999);
    k_sq += p.gaussian * p.gaussian;
    h_sq += std::pow(p.mean + 0.5, 2);
  }
  // The rim (v = 0 of the first row) is the cubic B-spline of the boundary polygon.
  for (int f = 0; f < 64; ++f) {
    const LimitPoint p = limit.evaluate(f, 0.5, 0);
    EXPECT_NEAR(p.position.y(), -0.5, 1e-14);
    rim_distance_max =
        std::max(rim_distance_max, std::abs(std::hypot(p.position.x(), p.position.z()) - 1));
  }
  const double k_rms = std::sqrt(k_sq / n), h_rel = std::sqrt(h_sq / n) / 0.5;
  std::cout << "Catmull-Clark limit of a 64 x 16 open cylinder grid: max distance to the cylinder "
            << distance_max << " (rim " << rim_distance_max << "), K RMS " << k_rms
            << " (truth 0; K r^2), H RMS error " << 100 * h_rel << "% of 1/2r\n";
  EXPECT_LT(distance_max, 2e-3);
  EXPECT_LT(k_rms, 1e-10);  // a B-spline circle swept along y: developable
  EXPECT_LT(h_rel, 0.01);
}

TEST(LimitSurface, PlanarGridLimitIsPlanarWithZeroCurvature) {
  const PolygonMesh mesh = quad_grid(6, 5, false, false);
  const LimitSurface limit(mesh);
  std::mt19937 rng(3);
  for (int i = 0; i < 2000; ++i) {
    const int f = std::uniform_int_distribution<int>(0, mesh.face_count() - 1)(rng);
    const Eigen::Vector2d uv = random_face_point("catmark", 4, rng);
    const LimitPoint p = limit.evaluate(f, uv[0], uv[1]);
    EXPECT_NEAR(p.position.z(), 0, 1e-14);
    EXPECT_NEAR(p.normal.z(), 1, 1e-14);  // counter-clockwise in the xy plane
    EXPECT_NEAR(p.gaussian, 0, 1e-12);
    EXPECT_NEAR(p.mean, 0, 1e-12);
    // A uniform grid has linear precision: the limit is the identity on [0,1]^2.
    const int row = f / 6, col = f % 6;
    EXPECT_NEAR(p.position.x(), (col + uv[0]) / 6, 1e-12);
    EXPECT_NEAR(p.position.y(), (row + uv[1]) / 5, 1e-12);
  }
  // Corners are interpolated (VTX_BOUNDARY_EDGE_AND_CORNER).
  EXPECT_NEAR((limit.evaluate(0, 0, 0).position - Eigen::Vector3d(0, 0, 0)).norm(), 0, 1e-14);
  EXPECT_NEAR((limit.evaluate(29, 1, 1).position - Eigen::Vector3d(1, 1, 0)).norm(), 0, 1e-14);
}

// Away from the corners of each piece: within 2^-6 of an extraordinary corner Bfr evaluates
// Gregory patches whose derivatives OpenSubdiv only approximates (see limit_surface.cpp).
void expect_derivatives_match_finite_differences(const PolygonMesh& mesh, std::uint32_t seed) {
  const LimitSurface limit(mesh);
  std::mt19937 rng(seed);
  const double h = 1e-5;
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    const int f = std::uniform_int_distribution<int>(0, mesh.face_count() - 1)(rng);
    const Eigen::Vector2d uv = random_face_point(limit.scheme(), mesh.face_size(f), rng, 0.01);
    if (testing::near_piece_corner(limit.scheme(), mesh.face_size(f), uv, 1.0 / 32)) continue;
    const double u = uv[0], v = uv[1];
    const LimitPoint p = limit.evaluate(f, u, v);
    const LimitPoint pu0 = limit.evaluate(f, u - h, v), pu1 = limit.evaluate(f, u + h, v);
    const LimitPoint pv0 = limit.evaluate(f, u, v - h), pv1 = limit.evaluate(f, u, v + h);
    const double scale = p.du.norm() + p.dv.norm();
    const double second = p.duu.norm() + p.duv.norm() + p.dvv.norm() + scale;
    const double errors[] = {(p.du - (pu1.position - pu0.position) / (2 * h)).norm() / scale,
                             (p.dv - (pv1.position - pv0.position) / (2 * h)).norm() / scale,
                             (p.duu - (pu1.du - pu0.du) / (2 * h)).norm() / second,
                             (p.duv - (pv1.du - pv0.du) / (2 * h)).norm() / second,
                             (p.duv - (pu1.dv - pu0.dv) / (2 * h)).norm() / second,
                             (p.dvv - (pv1.dv - pv0.dv) / (2 * h)).norm() / second};
    for (int k = 0; k < 6; ++k) {
      const double e = errors[k];
      EXPECT_LT(e, 1e-6) << "face " << f << " derivative " << k << " at (" << u << ", " << v << ")";
      worst = std::max(worst, e);
    }
  }
  std::cout << limit.scheme() << " mesh of " << mesh.face_count()
            << " faces: worst relative finite-difference mismatch " << worst << "\n";
}

// On the icosphere this also guards the sign correction of OpenSubdiv's rotated Loop
// sub-triangles (without it, second derivatives there are off by 200%).
TEST(LimitSurface, DerivativesMatchFiniteDifferences) {
  expect_derivatives_match_finite_differences(icosphere(2), 4);
  expect_derivatives_match_finite_differences(prism(5), 5);  // quads, pentagons
  expect_derivatives_match_finite_differences(prism(3), 6);  // quads, triangles as sub-faces
}

TEST(LimitSurface, NormalsPointOutwardOnClosedPolygonMeshes) {
  for (int n : {3, 5, 6}) {
    const PolygonMesh mesh = prism(n);
    const LimitSurface limit(mesh);
    std::mt19937 rng(n);
    for (int i = 0; i < 500; ++i) {
      const int f = std::uniform_int_distribution<int>(0, mesh.face_count() - 1)(rng);
      const Eigen::Vector2d uv = random_face_point("catmark", mesh.face_size(f), rng);
      ASSERT_TRUE(limit.in_domain(f, uv[0], uv[1]));
      const LimitPoint p = limit.evaluate(f, uv[0], uv[1]);
      EXPECT_GT(p.normal.dot(p.position), 0) << "prism " << n << ", face " << f;
    }
  }
}

TEST(LimitSurface, ReorientedFaceFollowsItsComponent) {
  PolygonMesh mesh = prism(5);
  PolygonMesh flipped = mesh;
  std::reverse(flipped.corner_vertex.begin() + flipped.face_start[3],
               flipped.corner_vertex.begin() + flipped.face_start[4]);
  const LimitSurface a(mesh), b(flipped);
  for (int f = 0; f < mesh.face_count(); ++f) {
    // The face centre does not depend on the corner order.
    const double c = mesh.face_size(f) == 4 ? 0.5 : 0;
    const LimitPoint pa = a.evaluate(f, c, c), pb = b.evaluate(f, c, c);
    if (mesh.face_size(f) != 4) continue;  // an n-gon's tile origin is a corner, not the centre
    EXPECT_NEAR((pa.position - pb.position).norm(), 0, 1e-12) << "face " << f;
    EXPECT_NEAR((pa.normal - pb.normal).norm(), 0, 1e-12) << "face " << f;
    EXPECT_GT(pb.normal.dot(pb.position), 0);
  }
}

TEST(LimitSurface, SubFaceTilesAreTheDocumentedDomain) {
  const LimitSurface limit(prism(5));  // faces 0, 1: pentagons, a 3-wide grid of tiles
  EXPECT_TRUE(limit.in_domain(0, 0.25, 0.25));
  EXPECT_TRUE(limit.in_domain(0, 2.5, 0.5));    // tile 2's centre corner
  EXPECT_TRUE(limit.in_domain(0, 1.1, 1.4));    // tile 4
  EXPECT_FALSE(limit.in_domain(0, 2.2, 1.2));   // tile 5 does not exist
  EXPECT_FALSE(limit.in_domain(0, 0.75, 0.2));  // between tiles
  EXPECT_FALSE(limit.in_domain(0, -0.1, 0.2));
  EXPECT_TRUE(limit.in_domain(2, 1, 1));
  EXPECT_FALSE(limit.in_domain(2, 1.01, 0.5));
  // Tile i's origin is corner i: the limit there is the same as the neighbouring quad's corner.
  const PolygonMesh mesh = prism(5);
  const LimitSurface m(mesh);
  // Face 1 (top) corner i is vertex 5 + i; side quad 2 + i has vertex 5 + i at its corner 3.
  for (int i = 0; i < 5; ++i) {
    const double uv[2] = {static_cast<double>(i % 3), static_cast<double>(i / 3)};
    const Eigen::Vector3d tile = m.evaluate(1, uv[0], uv[1]).position;
    const Eigen::Vector3d quad = m.evaluate(2 + i, 0, 1).position;
    EXPECT_NEAR((tile - quad).norm(), 0, 1e-12) << "corner " << i;
  }
  // A Loop triangle's corners sit at (0,0), (1,0), (0,1).
  const PolygonMesh ico = icosphere(1);
  const LimitSurface loop(ico);
  const Eigen::Vector3d c1 = loop.evaluate(0, 1, 0).position;
  int shared = 0;
  for (int f = 1; f < ico.face_count(); ++f)
    for (int k = 0; k < 3; ++k)
      if (ico.corner_vertex[ico.face_start[f] + k] == ico.corner_vertex[1]) {
        const double uv[3][2] = {{0, 0}, {1, 0}, {0, 1}};
        EXPECT_NEAR((loop.evaluate(f, uv[k][0], uv[k][1]).position - c1).norm(), 0, 1e-12);
        ++shared;
      }
  int valence = 0;
  for (int v : ico.corner_vertex) valence += v == ico.corner_vertex[1];
  EXPECT_EQ(shared, valence - 1);
}

TEST(LimitSurface, UnreferencedVerticesDoNotChangeTheLimit) {
  const PolygonMesh mesh = prism(5);
  PolygonMesh extra = mesh;
  extra.positions.push_back({7, 8, 9});
  const LimitSurface a(mesh), b(extra);
  for (int f = 0; f < mesh.face_count(); ++f) {
    const LimitPoint p = a.evaluate(f, 0.3, 0.2), q = b.evaluate(f, 0.3, 0.2);
    EXPECT_EQ(p.position, q.position) << "face " << f;
    EXPECT_EQ(p.mean, q.mean) << "face " << f;
  }
}

TEST(LimitSurface, EvaluationIsDeterministic) {
  const PolygonMesh mesh = prism(6);
  const LimitSurface a(mesh), b(mesh);
  const LimitPoint p = a.evaluate(0, 1.2, 0.3), q = b.evaluate(0, 1.2, 0.3);
  EXPECT_EQ(p.position, q.position);
  EXPECT_EQ(p.gaussian, q.gaussian);
  EXPECT_EQ(p.mean, q.mean);
}

TEST(LimitSurface, RejectsBadFaceIndicesAndCoordinates) {
  const LimitSurface limit(icosphere(1));
  EXPECT_THROW(limit.evaluate(-1, 0.2, 0.2), InputError);
  EXPECT_THROW(limit.evaluate(80, 0.2, 0.2), InputError);
  EXPECT_THROW(limit.evaluate(0, 0.8, 0.8), InputError);  // outside the triangle
  EXPECT_THROW(limit.evaluate(0, NAN, 0.2), InputError);
  try {
    limit.evaluate(80, 0.2, 0.2);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face 80"), std::string::npos) << e.what();
  }
  const LimitSurface quads(prism(5));
  EXPECT_THROW(quads.evaluate(0, 2.2, 1.2), InputError);  // no sub-face 5 in a pentagon
  EXPECT_THROW(quads.evaluate(3, 1.5, 0.5), InputError);
}

TEST(LimitSurface, RejectsNonManifoldNonOrientableAndMalformedMeshes) {
  PolygonMesh fin;  // three triangles on one edge
  fin.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fin.add_face({0, 1, 2});
  fin.add_face({1, 0, 3});
  fin.add_face({0, 1, 4});
  EXPECT_THROW(LimitSurface{fin}, InputError);
  PolygonMesh bowtie;  // two triangles sharing only a vertex
  bowtie.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  bowtie.add_face({0, 1, 2});
  bowtie.add_face({0, 3, 4});
  EXPECT_THROW(LimitSurface{bowtie}, InputError);
  EXPECT_THROW(LimitSurface{quad_grid(12, 3, true, false, true)}, InputError);  // Möbius band
  EXPECT_THROW(LimitSurface{PolygonMesh{}}, InputError);
  PolygonMesh out_of_range = prism(4);
  out_of_range.corner_vertex[2] = 99;
  EXPECT_THROW(LimitSurface{out_of_range}, InputError);
}

}  // namespace
}  // namespace manifold_uv
