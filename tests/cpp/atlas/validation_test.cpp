// Bad input: every validation of the atlas stage fed something it must refuse, with a
// message that names what is wrong.
#include <gtest/gtest.h>

#include "atlas_fixture.h"
#include "manifold_uv/atlas/blend.h"
#include "manifold_uv/error.h"

namespace manifold_uv::test {
namespace {

// Runs f, expecting an InputError whose message contains `needle`.
template <typename F>
void expect_input_error(const F& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no InputError (expected one mentioning \"" << needle << "\")";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
  }
}

TEST(AtlasValidation, ChartIndexOutOfRange) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    const int C = atlas->chart_count();
    const std::string range = "charts 0 to " + std::to_string(C - 1);
    const Eigen::Vector2d st(0.5, 0.5);
    const Eigen::Vector3d P = atlas->chart_to_canonical(0, st).value;
    const std::array<Eigen::Vector2d, 3> corners = {
        Eigen::Vector2d(0.4, 0.4), Eigen::Vector2d(0.6, 0.4), Eigen::Vector2d(0.5, 0.6)};
    for (int bad : {-1, C}) {
      const std::string chart = "chart " + std::to_string(bad) + " is out of range";
      expect_input_error([&] { atlas->require_chart(bad); }, range);
      expect_input_error([&] { atlas->chart_shape(bad); }, chart);
      expect_input_error([&] { atlas->in_chart(bad, st); }, chart);
      expect_input_error([&] { atlas->chart_to_canonical(bad, st); }, chart);
      expect_input_error([&] { atlas->canonical_to_chart(bad, P); }, chart);
      expect_input_error([&] { atlas->in_partition(bad, st); }, chart);
      expect_input_error([&] { atlas->adjacent(bad, 0); }, chart);
      expect_input_error([&] { atlas->adjacent(0, bad); }, chart);
      expect_input_error([&] { atlas->proto_blend(bad, st); }, chart);
      expect_input_error([&] { atlas->transition(bad, 0, st); }, chart);
      expect_input_error([&] { atlas->transition(0, bad, st); }, chart);
      expect_input_error([&] { atlas->triangle_point(bad, corners, {1, 0, 0}); }, chart);
      expect_input_error([&] { atlas->triangle_barycentric(bad, corners, st); }, chart);
      expect_input_error([&] { blend_in_chart(*atlas, bad, st); }, chart);
    }
  }
}

TEST(AtlasValidation, ChartPointOutsideTheChart) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    for (const Eigen::Vector2d& st : {Eigen::Vector2d(-0.01, 0.5), Eigen::Vector2d(0.5, 1.01),
                                      Eigen::Vector2d(std::nan(""), 0.5)}) {
      EXPECT_FALSE(atlas->in_chart(0, st));
      EXPECT_FALSE(atlas->transition(0, 0, st).has_value());
      expect_input_error([&] { atlas->chart_to_canonical(0, st); }, "lies outside chart 0");
      expect_input_error([&] { blend_in_chart(*atlas, 0, st); }, "lies outside chart 0");
    }
  }
}

TEST(AtlasValidation, PointsOffTheCanonicalSurface) {
  const Eigen::Vector3d nan_point(std::nan(""), 0, 0);
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    for (int c = 0; c < atlas->chart_count(); ++c) {
      EXPECT_FALSE(atlas->canonical_to_chart(c, nan_point).has_value());
    }
    EXPECT_THROW(atlas->partition_chart(nan_point), InputError);
  }
  PlaneAtlas plane;
  expect_input_error([&] { plane.partition_chart({2, 0.5, 0}); }, "not on the plane");
  expect_input_error([&] { blend(plane, {0.5, -1, 0}); }, "off the canonical surface");
  CylinderAtlas cylinder;
  expect_input_error([&] { cylinder.partition_chart({1, 3, 0}); }, "held by no chart");
  expect_input_error([&] { blend(cylinder, {0, -0.7, 1}); }, "off the canonical surface");
  SphereAtlas sphere;
  expect_input_error([&] { sphere.partition_chart({0, 0, 0}); }, "no direction");
  TorusAtlas torus;
  expect_input_error([&] { torus.partition_chart({0, 0, 0.5}); }, "held by no chart");
}

TEST(AtlasValidation, ManifoldKindWords) {
  for (ManifoldKind kind : {ManifoldKind::plane, ManifoldKind::cylinder, ManifoldKind::sphere,
                            ManifoldKind::torus, ManifoldKind::n_torus}) {
    EXPECT_EQ(manifold_kind_from_string(to_string(kind)), kind);
  }
  expect_input_error([] { manifold_kind_from_string("donut"); },
                     "\"donut\": expected one of plane, cylinder, sphere, torus, n_torus");
  expect_input_error([] { manifold_kind_from_string("Sphere"); }, "unknown manifold kind");
}

TEST(AtlasValidation, DegenerateTriangles) {
  const std::array<Eigen::Vector2d, 3> collinear = {
      Eigen::Vector2d(0.2, 0.2), Eigen::Vector2d(0.4, 0.4), Eigen::Vector2d(0.6, 0.6)};
  for (const auto& atlas : all_atlases()) {
    if (atlas->kind() == ManifoldKind::sphere) continue;
    SCOPED_TRACE(name(*atlas));
    expect_input_error(
        [&] {
          atlas->triangle_barycentric(0, collinear, {0.3, 0.3});
        },
        "degenerate");
  }
  SphereAtlas sphere;
  // Three points of chart 0's equator t = ½ lie on one great circle: the plane through them
  // contains the centre, and the Gnomonic triangle is a great arc.
  const std::array<Eigen::Vector2d, 3> on_great_circle = {
      Eigen::Vector2d(0.2, 0.5), Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.8, 0.5)};
  expect_input_error(
      [&] {
        sphere.triangle_barycentric(0, on_great_circle, {0.5, 0.6});
      },
      "passes through the sphere's centre");
  // A corner outside the chart.
  const std::array<Eigen::Vector2d, 3> outside = {
      Eigen::Vector2d(0.2, 0.2), Eigen::Vector2d(1.4, 0.4), Eigen::Vector2d(0.3, 0.6)};
  expect_input_error([&] { sphere.triangle_point(0, outside, {1, 0, 0}); }, "outside chart 0");
  expect_input_error(
      [&] {
        sphere.triangle_barycentric(0, outside, {0.3, 0.3});
      },
      "outside chart 0");
  // Barycentric weights summing to 0 put the flat point at the centre.
  const std::array<Eigen::Vector2d, 3> small = {
      Eigen::Vector2d(0.4, 0.4), Eigen::Vector2d(0.6, 0.4), Eigen::Vector2d(0.5, 0.6)};
  expect_input_error([&] { sphere.triangle_point(0, small, {0, 0, 0}); }, "sphere's centre");
}

// A point facing away from the triangle (its ray misses the triangle's plane) has no
// barycentric coordinates: NaN, not a false "inside".
TEST(AtlasValidation, SphereBarycentricOfAPointBehindTheTriangle) {
  SphereAtlas sphere;
  const std::array<Eigen::Vector2d, 3> small = {
      Eigen::Vector2d(0.45, 0.45), Eigen::Vector2d(0.55, 0.45), Eigen::Vector2d(0.5, 0.55)};
  // Chart 0 at (0.5, 0.5) is +y; chart 0 at (0.01, 0.5) is near +x, 90 degrees away: the ray
  // still meets the plane (far out). The point −y is reached through the extended chart: s = −½.
  const Eigen::Vector3d away = sphere.triangle_barycentric(0, small, {0.01, 0.5});
  EXPECT_TRUE(away.allFinite());
  EXPECT_LT(away.minCoeff(), 0.0);
  const Eigen::Vector3d behind = sphere.triangle_barycentric(0, small, {-0.5 + 1e-9, 0.5});
  EXPECT_TRUE(behind.array().isNaN().all());
}

}  // namespace
}  // namespace manifold_uv::test
