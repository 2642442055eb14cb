// Closest points on the limit surface: points on it come back at distance ~0, points pushed
// along the limit normal by delta come back at distance delta with the same foot point, and
// points beside an open surface find its boundary.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "limit_test_support.h"
#include "manifold_uv/embed/limit_surface.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

using testing::icosphere;
using testing::prism;
using testing::quad_grid;
using testing::random_face_point;

struct Sample {
  int face;
  Eigen::Vector2d uv;
  LimitPoint point;
};

std::vector<Sample> random_samples(const PolygonMesh& mesh, const LimitSurface& limit, int n,
                                   std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Sample> samples;
  for (int i = 0; i < n; ++i) {
    const int f = std::uniform_int_distribution<int>(0, mesh.face_count() - 1)(rng);
    const Eigen::Vector2d uv = random_face_point(limit.scheme(), mesh.face_size(f), rng);
    samples.push_back({f, uv, limit.evaluate(f, uv[0], uv[1])});
  }
  return samples;
}

// delta: offsets along the normal, relative to the mesh's bounding diagonal.
void expect_offsets_recovered(const PolygonMesh& mesh, const std::vector<double>& deltas,
                              std::uint32_t seed, const char* name) {
  const LimitSurface limit(mesh);
  const double diagonal = bounding_diagonal(mesh);
  const std::vector<Sample> samples = random_samples(mesh, limit, 400, seed);
  double distance_error = 0, foot_error = 0;
  const auto start = std::chrono::steady_clock::now();
  std::size_t queries = 0;
  for (double delta : deltas) {
    std::vector<Eigen::Vector3d> points;
    for (const Sample& s : samples)
      points.push_back(s.point.position + delta * diagonal * s.point.normal);
    const std::vector<ClosestPoint> feet = limit.closest_points(points);
    queries += points.size();
    ASSERT_EQ(feet.size(), points.size());
    for (std::size_t i = 0; i < feet.size(); ++i) {
      const Eigen::Vector3d foot = limit.evaluate(feet[i].face, feet[i].u, feet[i].v).position;
      const double de = std::abs(feet[i].distance - std::abs(delta) * diagonal) / diagonal;
      const double fe = (foot - samples[i].point.position).norm() / diagonal;
      EXPECT_LT(de, 1e-9) << name << ": sample " << i << " offset " << delta;
      EXPECT_LT(fe, 1e-6) << name << ": sample " << i << " offset " << delta << " on face "
                          << samples[i].face << ", found face " << feet[i].face;
      EXPECT_NEAR((points[i] - foot).norm(), feet[i].distance, 1e-12 * diagonal);
      distance_error = std::max(distance_error, de);
      foot_error = std::max(foot_error, fe);
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << name << " (" << limit.scheme() << ", " << mesh.face_count()
            << " faces): max distance error " << distance_error << ", max foot error " << foot_error
            << " (relative to the diagonal), " << queries << " queries in " << seconds
            << " s including the index\n";
}

TEST(LimitClosestPoint, PointsOnTheSurfaceHaveDistanceZero) {
  expect_offsets_recovered(icosphere(3), {0.0}, 11, "icosphere");
  expect_offsets_recovered(prism(5), {0.0}, 12, "pentagonal prism");
  expect_offsets_recovered(quad_grid(24, 16, true, true), {0.0}, 13, "torus");
}

TEST(LimitClosestPoint, NormalOffsetsComeBackWithTheSameFootPoint) {
  // Offsets that stay closer to their foot than to any other part of the surface: the
  // sphere's limit has radius 0.998 against a diagonal of 3.46; the torus (diagonal 7.35) has a
  // tube of radius 1 and a hole of radius 0.5.
  expect_offsets_recovered(icosphere(3), {0.01, -0.01, 0.05, -0.1, 0.3}, 21, "icosphere");
  expect_offsets_recovered(quad_grid(24, 16, true, true), {0.02, -0.02, 0.05, -0.1}, 22, "torus");
  expect_offsets_recovered(prism(6), {0.01, 0.05}, 23, "hexagonal prism");
  expect_offsets_recovered(quad_grid(7, 5, false, false), {0.2, -0.3}, 24, "planar grid");
}

TEST(LimitClosestPoint, PointsBesideAnOpenGridFindItsBoundary) {
  // The limit of a uniform planar grid is [0,1]^2 itself (linear precision, corners kept).
  const PolygonMesh mesh = quad_grid(5, 4, false, false);
  const LimitSurface limit(mesh);
  const std::vector<Eigen::Vector3d> points = {
      {1.5, 0.55, 0.3}, {-0.2, 0.31, -0.1}, {0.37, 1.25, 0.0}, {1.2, 1.4, 0.5}, {-1, -1, 0}};
  const std::vector<Eigen::Vector3d> expected = {
      {1, 0.55, 0}, {0, 0.31, 0}, {0.37, 1, 0}, {1, 1, 0}, {0, 0, 0}};
  const std::vector<ClosestPoint> feet = limit.closest_points(points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d foot = limit.evaluate(feet[i].face, feet[i].u, feet[i].v).position;
    EXPECT_NEAR((foot - expected[i]).norm(), 0, 1e-9) << "query " << i;
    EXPECT_NEAR(feet[i].distance, (points[i] - expected[i]).norm(), 1e-9) << "query " << i;
  }
}

TEST(LimitClosestPoint, FarPointsFindTheGlobalMinimum) {
  // Queries at radius 3 against a brute-force minimum over dense samples of every face.
  const PolygonMesh mesh = icosphere(3);
  const LimitSurface limit(mesh);
  std::vector<Eigen::Vector3d> dense;
  const int n = 10;
  for (int f = 0; f < mesh.face_count(); ++f)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i + j <= n; ++i)
        dense.push_back(limit.evaluate(f, double(i) / n, double(j) / n).position);
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 200; ++i)
    points.push_back(Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized() * 3.0);
  const std::vector<ClosestPoint> feet = limit.closest_points(points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const LimitPoint foot = limit.evaluate(feet[i].face, feet[i].u, feet[i].v);
    double brute = INFINITY;
    for (const Eigen::Vector3d& d : dense) brute = std::min(brute, (points[i] - d).norm());
    EXPECT_LE(feet[i].distance, brute + 1e-12) << "query " << i;
    EXPECT_GT(feet[i].distance, brute - 1e-3) << "query " << i;  // dense spacing ~ 0.01
    // At an interior minimum the offset is along the normal.
    EXPECT_GT((points[i] - foot.position).normalized().dot(foot.normal), 1 - 1e-9);
  }
}

TEST(LimitClosestPoint, CollapsedPatchesGiveTheDistanceToTheirPoint) {
  // Every vertex at one point: the limit is that point, its derivatives vanish.
  PolygonMesh mesh = quad_grid(2, 2, false, false);
  for (auto& p : mesh.positions) p = Eigen::Vector3d(1, 1, 1);
  const LimitSurface limit(mesh);
  const auto feet = limit.closest_points({{0, 0, 0}, {1, 1, 3}});
  EXPECT_NEAR(feet[0].distance, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(feet[1].distance, 2, 1e-12);
  const LimitPoint p = limit.evaluate(feet[0].face, feet[0].u, feet[0].v);
  EXPECT_EQ(p.normal, Eigen::Vector3d::Zero());
  EXPECT_EQ(p.gaussian, 0);
}

TEST(LimitClosestPoint, IsDeterministic) {
  const PolygonMesh mesh = prism(5);
  const LimitSurface a(mesh), b(mesh);
  const std::vector<Eigen::Vector3d> points = {{0.3, 0.2, 0.9}, {2, 0, 0}, {0, 0, 0.1}};
  const auto fa = a.closest_points(points), fb = b.closest_points(points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(fa[i].face, fb[i].face);
    EXPECT_EQ(fa[i].u, fb[i].u);
    EXPECT_EQ(fa[i].v, fb[i].v);
    EXPECT_EQ(fa[i].distance, fb[i].distance);
  }
}

TEST(LimitClosestPoint, RejectsNonFiniteQueries) {
  const LimitSurface limit(icosphere(1));
  EXPECT_THROW(limit.closest_points({{0, 0, 2}, {NAN, 0, 0}}), InputError);
  EXPECT_THROW(limit.closest_points({{INFINITY, 0, 0}}), InputError);
  EXPECT_TRUE(limit.closest_points({}).empty());
}

}  // namespace
}  // namespace manifold_uv
