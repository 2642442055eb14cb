#include "manifold_uv/map/chart_fit_relax.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "generated_meshes.h"
#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/map/n_torus_map.h"
#include "map_test_support.h"

namespace manifold_uv {
namespace {

using testing::triangle_list;

// A map before the chart fit: the equivariant harmonic map of unit weights, from the lifts of
// n_torus_map's result (the minimiser does not depend on the start, nor on the chart fit that
// n_torus_map ran on its own weights).
struct Problem {
  int genus = 0;
  std::vector<std::array<int, 3>> triangles;
  std::vector<LiftedEdge> edges;
  std::vector<std::array<Lft, 2>> corner_lift;
  std::vector<Complex> p;
};

Problem harmonic_problem(const std::vector<Eigen::Vector3d>& positions,
                         const std::vector<std::array<int, 3>>& triangles) {
  Problem pr;
  pr.triangles = triangles;
  const NTorusMap map = n_torus_map(positions, triangles);
  pr.genus = map.schema.genus;
  pr.p.assign(map.vertex.begin(), map.vertex.begin() + positions.size());
  pr.corner_lift = map.corner_lift;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Lft l[3] = {Lft{}, pr.corner_lift[t][0], pr.corner_lift[t][1]};
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3, a = triangles[t][k], b = triangles[t][j];
      if (a < b) pr.edges.push_back({a, b, (l[k].inverse() * l[j]).normalized(), 1.0});
    }
  }
  const FundamentalPolygon polygon(pr.genus);
  HyperbolicHarmonicOptions options;
  options.reduce = [&polygon](Complex w) { return polygon.reduction(w); };
  const HyperbolicHarmonicReport r = hyperbolic_harmonic_map(pr.edges, pr.p, options);
  pr.edges = r.edges;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int j = 0; j < 2; ++j)
      pr.corner_lift[t][j] = snap_lift(
          (r.moved[triangles[t][0]] * pr.corner_lift[t][j] * r.moved[triangles[t][j + 1]].inverse())
              .normalized(),
          options.reduce);
  return pr;
}

std::array<Complex, 3> copy_of(const Problem& pr, int t) {
  const auto& v = pr.triangles[t];
  return {pr.p[v[0]], pr.corner_lift[t][0](pr.p[v[1]]), pr.corner_lift[t][1](pr.p[v[2]])};
}

// Faces no chart holds, folded faces and the area sum, measured afresh.
struct Census {
  int without_chart = 0, folded = 0;
  double area = 0;
};

Census census(const NTorusAtlas& atlas, const Problem& pr) {
  Census c;
  for (std::size_t t = 0; t < pr.triangles.size(); ++t) {
    const auto z = copy_of(pr, static_cast<int>(t));
    const double a = hyperbolic_triangle_area(z[0], z[1], z[2]);
    c.folded += !(klein_signed_area2(z[0], z[1], z[2]) > 0 && a > 0);
    c.area += a;
    c.without_chart += !(n_torus_chart_excess(atlas, z) <= 0);
  }
  return c;
}

// The coarse genus-2 slab (its quads split once): the unit-weight harmonic map stretches
// triangles across the polygon's edges beyond every chart window.
Problem coarse_slab() {
  const PolygonMesh m = testing::subdivided_slab(2, 0);
  return harmonic_problem(m.positions, triangle_list(m));
}

TEST(ChartFitRelax, FitsEveryFaceOfACoarseSlabWithoutFolding) {
  Problem pr = coarse_slab();
  const NTorusAtlas atlas(pr.genus);
  const Census before = census(atlas, pr);
  ASSERT_EQ(before.folded, 0);
  ASSERT_GT(before.without_chart, 0) << "the case must need the fit";
  const ChartFitReport r = chart_fit_relax(atlas, pr.triangles, pr.edges, pr.corner_lift, pr.p);
  const Census after = census(atlas, pr);
  EXPECT_EQ(r.without_chart_before, before.without_chart);
  EXPECT_EQ(r.without_chart, after.without_chart);
  EXPECT_EQ(after.without_chart, 0) << "from " << before.without_chart;
  EXPECT_EQ(after.folded, 0);
  // Positive triangles with the cut's lifts: a degree-1 cover, the polygon's area.
  EXPECT_NEAR(after.area, atlas.polygon().area(), 1e-9 * atlas.polygon().area());
  // The edges' lifts still carry each triangle's corners next to each other.
  for (std::size_t t = 0; t < pr.triangles.size(); ++t) {
    const auto z = copy_of(pr, static_cast<int>(t));
    const Lft l[3] = {Lft{}, pr.corner_lift[t][0], pr.corner_lift[t][1]};
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3, a = pr.triangles[t][k], b = pr.triangles[t][j];
      if (a > b) continue;
      for (const LiftedEdge& e : pr.edges)
        if (e.a == a && e.b == b) {
          EXPECT_LT(std::abs(l[k](e.lift(pr.p[b])) - z[j]), 1e-9) << "triangle " << t;
          EXPECT_GT(e.weight, 0);
        }
    }
  }
  std::printf("coarse slab: %zu triangles, without chart %d -> %d, rounds %d of %d, moves %d\n",
              pr.triangles.size(), before.without_chart, after.without_chart, r.rounds_kept,
              r.rounds_tried, r.vertex_moves);
}

TEST(ChartFitRelax, VertexMovesAloneLowerTheCountWithoutFolding) {
  // Stage 2 without stage 1: fewer faces out, every triangle positive, the lifts untouched.
  Problem pr = coarse_slab();
  const NTorusAtlas atlas(pr.genus);
  const Census before = census(atlas, pr);
  const auto lifts = pr.corner_lift;
  ChartFitOptions options;
  options.stiffen_rounds = 0;
  const ChartFitReport r =
      chart_fit_relax(atlas, pr.triangles, pr.edges, pr.corner_lift, pr.p, options);
  const Census after = census(atlas, pr);
  EXPECT_EQ(r.rounds_tried, 0);
  EXPECT_GT(r.vertex_moves, 0);
  EXPECT_LT(after.without_chart, before.without_chart);
  EXPECT_EQ(r.without_chart, after.without_chart);
  EXPECT_EQ(after.folded, 0);
  EXPECT_NEAR(after.area, atlas.polygon().area(), 1e-9 * atlas.polygon().area());
  for (std::size_t t = 0; t < lifts.size(); ++t)
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(pr.corner_lift[t][j].a, lifts[t][j].a);
      EXPECT_EQ(pr.corner_lift[t][j].b, lifts[t][j].b);
    }
  std::printf("coarse slab, moves only: without chart %d -> %d, moves %d\n", before.without_chart,
              after.without_chart, r.vertex_moves);
}

TEST(ChartFitRelax, LeavesAMapEveryChartHoldsAlone) {
  // The twice-subdivided slab's harmonic map has every face in a chart: nothing to do.
  const PolygonMesh m = testing::subdivided_slab(2, 2);
  Problem pr = harmonic_problem(m.positions, triangle_list(m));
  const NTorusAtlas atlas(pr.genus);
  ASSERT_EQ(census(atlas, pr).without_chart, 0);
  const std::vector<Complex> start = pr.p;
  const ChartFitReport r = chart_fit_relax(atlas, pr.triangles, pr.edges, pr.corner_lift, pr.p);
  EXPECT_EQ(r.without_chart_before, 0);
  EXPECT_EQ(r.rounds_tried, 0);
  EXPECT_EQ(r.vertex_moves, 0);
  EXPECT_EQ(pr.p, start);
}

TEST(ChartFitRelax, ExcessIsTheDistancePastTheWindow) {
  // The inside chart (0) is the hyperbolic disk of radius 2 artanh(μ/2) about the centre
  // (z = μ st): a triangle's excess there is its farthest corner's distance from 0 less that.
  const NTorusAtlas atlas(2);
  const double mu = atlas.disk_scale(), radius = 2 * std::atanh(mu / 2);
  auto triangle = [](double x) {
    return std::array<Complex, 3>{Complex(x, 0), Complex(x - 0.01, 0.01), Complex(x - 0.01, -0.01)};
  };
  std::array<Eigen::Vector2d, 3> st;
  EXPECT_NEAR(n_torus_chart_excess(atlas, triangle(0.0), 0, st),
              2 * std::atanh(std::sqrt(2e-4)) - radius, 1e-12);
  EXPECT_NEAR(st[1].x(), -0.01 / mu, 1e-12);
  const double x = 0.5 * mu + 0.004;  // corner 0 just past the rim, the centroid inside
  EXPECT_NEAR(n_torus_chart_excess(atlas, triangle(x), 0, st), 2 * std::atanh(x) - radius, 1e-12);
  EXPECT_GT(n_torus_chart_excess(atlas, triangle(x), 0, st), 0);
  int chart = -2;
  EXPECT_LE(n_torus_chart_excess(atlas, triangle(x), &chart), 0);  // an edge chart holds it
  EXPECT_GE(chart, 1);
  EXPECT_LT(chart, atlas.corner_chart());
  // A centroid the chart does not reach: +∞.
  EXPECT_EQ(n_torus_chart_excess(atlas, triangle(0.0), atlas.corner_chart(), st), INFINITY);
}

TEST(ChartFitRelax, RefusesBadInput) {
  const Problem good = coarse_slab();
  const NTorusAtlas atlas(good.genus);
  auto refused = [&](Problem pr, const std::string& words) {
    try {
      chart_fit_relax(atlas, pr.triangles, pr.edges, pr.corner_lift, pr.p);
      ADD_FAILURE() << "accepted input expected to fail with: " << words;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  Problem pr = good;
  pr.corner_lift.pop_back();
  refused(pr, "one pair of corner lifts per triangle");
  pr = good;
  pr.p[3] = Complex(1.0, 0.0);
  refused(pr, "vertex 3 is not");
  pr = good;
  pr.p[2] = Complex(NAN, 0.0);
  refused(pr, "vertex 2 is not");
  pr = good;
  pr.triangles[4][1] = static_cast<int>(pr.p.size());
  refused(pr, "triangle 4 names a vertex out of range");
  pr = good;
  std::swap(pr.edges[0], pr.edges[1]);
  refused(pr, "edge 0 should join");
  pr = good;
  pr.edges.push_back(pr.edges.back());
  refused(pr, "edges, the triangles have");
  pr = good;
  pr.triangles.pop_back();
  pr.corner_lift.pop_back();
  refused(pr, "not closed");
}

TEST(ChartFitRelax, ALeftFoldIsLeftToTheVerdict) {
  // A start that folds a triangle is not the fit's to mend: it returns it unchanged.
  Problem pr = coarse_slab();
  const NTorusAtlas atlas(pr.genus);
  const auto& v = pr.triangles[0];
  std::swap(pr.p[v[1]], pr.p[v[2]]);
  const std::vector<Complex> start = pr.p;
  const ChartFitReport r = chart_fit_relax(atlas, pr.triangles, pr.edges, pr.corner_lift, pr.p);
  EXPECT_EQ(r.rounds_tried, 0);
  EXPECT_EQ(r.vertex_moves, 0);
  EXPECT_EQ(pr.p, start);
}

// CGAL's coarse n-tori through the whole map: every face in a chart, still a bijection.
TEST(ChartFitRelax, CgalCoarseNToriGetEveryFaceAChart) {
  const std::string dir = testing::cgal_meshes_dir();
  ASSERT_FALSE(dir.empty()) << "tests/cgal_data.py could not extract CGAL's meshes";
  // (3torus, 46 triangles for genus 3, keeps 16 faces out: a strict xfail in
  // tests/python/test_map_n_torus.py.)
  for (const std::string name : {"joint.off", "helmet.off", "anchor.off"}) {
    const PolygonMesh m = read_mesh(dir + "/" + name);
    const NTorusMap map = n_torus_map(m.positions, triangle_list(testing::triangulated(m)));
    const NTorusAtlas atlas(map.schema.genus);
    int without = 0;
    for (const auto& z : map.corners) without += !(n_torus_chart_excess(atlas, z) <= 0);
    EXPECT_GT(map.chart_fit.without_chart_before, 0) << name;
    EXPECT_EQ(without, 0) << name << ": from " << map.chart_fit.without_chart_before;
    EXPECT_EQ(map.chart_fit.without_chart, without) << name;
    EXPECT_EQ(map.flipped, 0) << name;
    EXPECT_NEAR(map.area, atlas.polygon().area(), 1e-8 * atlas.polygon().area()) << name;
    EXPECT_LT(map.seam_error, 1e-9) << name;
    std::printf("%s: without chart %d -> %d, rounds %d of %d, moves %d\n", name.c_str(),
                map.chart_fit.without_chart_before, without, map.chart_fit.rounds_kept,
                map.chart_fit.rounds_tried, map.chart_fit.vertex_moves);
  }
}

}  // namespace
}  // namespace manifold_uv
