// The n-holed torus atlas (§4.5), n = 2…8: charts, transitions, partition, blends, §5.2.
#include "manifold_uv/atlas/n_torus.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "manifold_uv/error.h"
#include "n_torus_test_support.h"

namespace manifold_uv {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d lift3(Complex z) { return {z.real(), z.imag(), 0.0}; }
Complex flat(const Eigen::Vector3d& P) { return {P.x(), P.y()}; }

// One atlas per genus for the whole run (construction samples every chart).
const NTorusAtlas& shared_atlas(int genus) {
  static std::array<std::unique_ptr<NTorusAtlas>, 9> atlases;
  if (!atlases[genus]) atlases[genus] = std::make_unique<NTorusAtlas>(genus);
  return *atlases[genus];
}

class NTorusTest : public ::testing::TestWithParam<int> {
 protected:
  const NTorusAtlas& atlas = shared_atlas(GetParam());
  const FundamentalPolygon& polygon = atlas.polygon();
  bool square(int c) const { return atlas.chart_shape(c) == ChartShape::square; }
  // Hyperbolic area density of the Poincaré metric.
  static double density(Complex z) { return 4.0 / std::pow(1.0 - std::norm(z), 2); }
  // The same surface point: equal up to a deck transformation, i.e. equal representatives.
  double surface_gap(Complex a, Complex b) const {
    const Complex ra = polygon.reduction(a)(a), rb = polygon.reduction(b)(b);
    double gap = std::abs(ra - rb);
    // Points on the polygon's boundary have several representatives.
    for (int i = 0; i < polygon.edge_count(); ++i) {
      gap = std::min(gap, std::abs(polygon.pairing(i)(ra) - rb));
    }
    for (int i = 0; i < polygon.edge_count(); ++i) {
      if (std::abs(ra - polygon.corner(i)) < 1e-7) {
        for (int j = 0; j < polygon.edge_count(); ++j) {
          gap = std::min(gap, std::abs(rb - polygon.corner(j)));
        }
      }
    }
    return gap;
  }
};

TEST(NTorusAtlasInput, RejectsBadGenusChartsAndPoints) {
  EXPECT_THROW(make_n_torus_atlas(1), InputError);
  EXPECT_THROW(make_n_torus_atlas(0), InputError);
  const auto atlas = make_n_torus_atlas(2);
  EXPECT_EQ(atlas->kind(), ManifoldKind::n_torus);
  EXPECT_EQ(atlas->genus(), 2);
  EXPECT_EQ(atlas->chart_count(), 6);
  EXPECT_THROW(atlas->chart_shape(6), InputError);
  EXPECT_THROW(atlas->chart_shape(-1), InputError);
  EXPECT_THROW(atlas->in_chart(7, {0, 0}), InputError);
  EXPECT_THROW(atlas->chart_to_canonical(0, {0.4, 0.4}), InputError);  // outside the disk
  EXPECT_THROW(atlas->chart_to_canonical(1, {0.6, 0.0}), InputError);  // outside the square
  EXPECT_THROW(atlas->chart_to_canonical(1, {std::nan(""), 0.0}), InputError);
  EXPECT_THROW(atlas->canonical_to_chart(0, {0.1, 0.1, 0.5}), InputError);  // not z = 0
  EXPECT_THROW(atlas->canonical_to_chart(0, {1.0, 0.0, 0.0}), InputError);  // off the disk
  EXPECT_THROW(atlas->canonical_to_chart(9, {0.1, 0.0, 0.0}), InputError);
  EXPECT_THROW(atlas->partition_chart({0.0, std::nan(""), 0.0}), InputError);
  EXPECT_THROW(atlas->adjacent(0, 6), InputError);
  EXPECT_THROW(atlas->transition(0, 6, {0, 0}), InputError);
  const std::array<Eigen::Vector2d, 3> tri{Eigen::Vector2d(0, 0), Eigen::Vector2d(0.1, 0),
                                           Eigen::Vector2d(0, 0.1)};
  EXPECT_THROW(atlas->triangle_point(0, tri, {std::nan(""), 0.5, 0.5}), InputError);
  EXPECT_THROW(atlas->triangle_point(0, tri, {-30.0, 1.0, 30.0}), InputError);  // past the disk
  const std::array<Eigen::Vector2d, 3> off{Eigen::Vector2d(0, 0), Eigen::Vector2d(2.0, 0),
                                           Eigen::Vector2d(0, 0.1)};
  EXPECT_THROW(atlas->triangle_point(1, off, {0.3, 0.3, 0.4}), InputError);
  const std::array<Eigen::Vector2d, 3> flat_tri{Eigen::Vector2d(0, 0), Eigen::Vector2d(0.1, 0),
                                                Eigen::Vector2d(0.2, 0)};
  EXPECT_THROW(atlas->triangle_barycentric(0, flat_tri, {0.05, 0.01}), InputError);
  const NTorusAtlas concrete(2);
  EXPECT_THROW(concrete.chart_edge(0, false), InputError);  // the inside chart has no edge
}

TEST_P(NTorusTest, LayoutFollowsInterfaces) {
  const int n = GetParam();
  ASSERT_EQ(atlas.chart_count(), 2 * n + 2);
  EXPECT_EQ(atlas.chart_shape(0), ChartShape::disk);
  EXPECT_EQ(atlas.chart_shape(2 * n + 1), ChartShape::disk);
  for (int c = 1; c <= 2 * n; ++c) {
    EXPECT_EQ(atlas.chart_shape(c), ChartShape::square);
    const int j = c - 1, k = j / 2;
    EXPECT_EQ(atlas.chart_edge(c, false), 4 * k + j % 2);
    EXPECT_EQ(atlas.chart_edge(c, true), 4 * k + 2 + j % 2);
    EXPECT_EQ(atlas.edge_chart(atlas.chart_edge(c, false)), c);
    EXPECT_EQ(atlas.edge_chart(atlas.chart_edge(c, true)), c);
    // The chart centre is the edge midpoint; (0, ±½) lie on the edge.
    const Complex mid = flat(atlas.chart_to_canonical(c, {0.0, 0.0}).value);
    const Complex a = polygon.edge_midpoint(atlas.chart_edge(c, false));
    const Complex b = polygon.edge_midpoint(atlas.chart_edge(c, true));
    EXPECT_LT(std::min(std::abs(mid - a), std::abs(mid - b)), 1e-12);
    for (double t : {-0.5, -0.2, 0.3, 0.5}) {
      const Complex left = flat(atlas.chart_to_canonical(c, {-1e-300, t}).value);
      const Complex right = flat(atlas.chart_to_canonical(c, {0.0, t}).value);
      const int ea = atlas.chart_edge(c, false), eb = atlas.chart_edge(c, true);
      EXPECT_NEAR(std::abs(left - polygon.edge_circle_centre(ea)), polygon.edge_circle_radius(),
                  1e-12);
      EXPECT_NEAR(std::abs(right - polygon.edge_circle_centre(eb)),
                  polygon.edge_circle_radius(), 1e-12);
      // The two halves glue across the pairing: g_a maps edge b onto edge a.
      EXPECT_NEAR(std::abs(polygon.pairing(ea)(right) - left), 0.0, 1e-12);
    }
  }
  // Corner chart: wedge w (centred at π − wω, clockwise) holds corner C_w, the corner cycle.
  const std::vector<int> cycle = polygon.corner_cycle();
  const double omega = polygon.omega();
  for (int w = 0; w < polygon.edge_count(); ++w) {
    EXPECT_EQ(atlas.wedge_corner(w), cycle[w]);
    const double centre = kPi - w * omega;
    const Eigen::Vector2d st(0.2 * std::cos(centre), 0.2 * std::sin(centre));
    EXPECT_EQ(atlas.wedge(st), w);
    // The wedge's centre ray runs from corner C_w along its bisector, towards the centre.
    const Complex p = flat(atlas.chart_to_canonical(atlas.corner_chart(), st).value);
    const Complex c = polygon.corner(cycle[w]);
    EXPECT_NEAR(std::arg(p / c), 0.0, 1e-12);
    EXPECT_LT(std::abs(p), std::abs(c));
    // Both rays bounding the wedge lie on the corner's two edges.
    for (double side : {-0.5, 0.5}) {
      const double angle = centre + side * omega * (1.0 - 1e-12);
      const Eigen::Vector2d q(0.3 * std::cos(angle), 0.3 * std::sin(angle));
      const Complex z = flat(atlas.chart_to_canonical(atlas.corner_chart(), q).value);
      const int edge = side < 0 ? (cycle[w] + 1) % polygon.edge_count() : cycle[w];
      EXPECT_NEAR(std::abs(z - polygon.edge_circle_centre(edge)), polygon.edge_circle_radius(),
                  1e-9);
    }
  }
  const Complex origin = flat(atlas.chart_to_canonical(atlas.corner_chart(), {0, 0}).value);
  EXPECT_NEAR(std::abs(origin - polygon.corner(cycle[atlas.wedge({0, 0})])), 0.0, 1e-12);
  EXPECT_GT(atlas.partition_half_width(), 0.2);
  EXPECT_LT(atlas.partition_half_width(), 0.45);
}

TEST_P(NTorusTest, CoverageOverlapAndPartition) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto points = testing::polygon_samples(polygon, testing::kSamples);
  const int charts = atlas.chart_count();
  double area = 0.0, covered_twice = 0.0, chart_sum = 0.0;
  std::vector<double> partition_area(charts, 0.0);
  double min_blend_sum = 1e300;
  for (const Complex& z : points) {
    const Eigen::Vector3d P = lift3(z);
    const int part = atlas.partition_chart(P);
    ASSERT_GE(part, 0);
    ASSERT_LT(part, charts);
    const ManifoldPoint mp = atlas.manifold_point(P);
    ASSERT_GE(mp.size(), 1u) << "uncovered point " << z;
    int in_partitions = 0;
    bool holds_partition = false;
    double blend_sum = 0.0;
    for (std::size_t k = 0; k < mp.size(); ++k) {
      if (k) ASSERT_LT(mp[k - 1].chart, mp[k].chart);
      const int c = mp[k].chart;
      holds_partition = holds_partition || c == part;
      if (atlas.in_partition(c, mp[k].st)) ++in_partitions;
      blend_sum += atlas.proto_blend(c, mp[k].st).value(0);
      for (std::size_t l = 0; l < k; ++l) ASSERT_TRUE(atlas.adjacent(mp[l].chart, c));
    }
    ASSERT_TRUE(holds_partition) << "partition chart " << part << " does not hold " << z;
    ASSERT_EQ(in_partitions, 1) << z;
    min_blend_sum = std::min(min_blend_sum, blend_sum);
    const double w = density(z);
    area += w;
    chart_sum += w * mp.size();
    if (mp.size() > 1) covered_twice += w;
    partition_area[part] += w;
  }
  EXPECT_GT(min_blend_sum, 0.0);
  // Every chart's partition region is non-empty.
  for (int c = 0; c < charts; ++c) EXPECT_GT(partition_area[c], 0.0) << c;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[ n = %d ] mean charts per point %.3f (hyperbolic area weighted), area in >= 2 charts "
      "%.3f, min proto-blend sum %.2e, %.2f us/point\n",
      GetParam(), chart_sum / area, covered_twice / area, min_blend_sum,
      1e6 * seconds / points.size());
}

TEST_P(NTorusTest, RoundTripsCanonicalChartCanonical) {
  const auto points = testing::polygon_samples(polygon, testing::kSamples, 3);
  double worst = 0.0;
  for (const Complex& z : points) {
    for (int c = 0; c < atlas.chart_count(); ++c) {
      const auto jet = atlas.canonical_to_chart(c, lift3(z));
      if (!jet) continue;
      ASSERT_TRUE(atlas.in_chart(c, jet->value));
      const Complex back = flat(atlas.chart_to_canonical(c, jet->value).value);
      const double gap = std::abs(back - z) < 1e-9 ? std::abs(back - z) : surface_gap(back, z);
      worst = std::max(worst, gap);
      ASSERT_LT(gap, 1e-12) << "chart " << c << " at " << z;
    }
  }
  std::printf("[ n = %d ] worst canonical round trip %.2e\n", GetParam(), worst);
}

// A chart that folds maps two chart points to one surface point; canonical_to_chart then
// returns only one of them and the other's round trip fails.
TEST_P(NTorusTest, RoundTripsChartCanonicalChartSoChartsAreInjective) {
  double worst = 0.0;
  for (int c = 0; c < atlas.chart_count(); ++c) {
    for (const Eigen::Vector2d& st : testing::chart_samples(square(c), testing::kSamples / 4, c)) {
      const ChartJet<3> jet = atlas.chart_to_canonical(c, st);
      ASSERT_EQ(jet.value.z(), 0.0);
      ASSERT_TRUE(polygon.contains(flat(jet.value), 1e-9)) << "chart " << c << " at " << st.transpose();
      const auto back = atlas.canonical_to_chart(c, jet.value);
      ASSERT_TRUE(back) << "chart " << c << " at " << st.transpose();
      worst = std::max(worst, (back->value - st).norm());
      ASSERT_LT((back->value - st).norm(), 1e-12) << "chart " << c << " at " << st.transpose();
      // One orientation for every chart: the holomorphic pieces have det = |f'|² > 0.
      ASSERT_GT(jet.d.topRows<2>().determinant(), 0.0);
    }
  }
  std::printf("[ n = %d ] worst chart round trip %.2e\n", GetParam(), worst);
}

TEST_P(NTorusTest, TransitionLaws) {
  const int charts = atlas.chart_count();
  std::mt19937_64 rng(17 + GetParam());
  std::uniform_int_distribution<int> pick(0, charts - 1);
  int composed = 0, defined = 0;
  double worst = 0.0;
  const int per_chart = testing::kSamples / charts + 1;
  for (int i = 0; i < charts; ++i) {
    for (const Eigen::Vector2d& st : testing::chart_samples(square(i), per_chart, 100 + i)) {
      const auto id = atlas.transition(i, i, st);
      ASSERT_TRUE(id);
      ASSERT_LT((id->value - st).norm(), 1e-12);
      ASSERT_NEAR(id->d(0, 0), 1.0, 1e-10);
      ASSERT_NEAR(id->d(1, 0), 0.0, 1e-10);
      const int j = pick(rng), k = pick(rng);
      const auto ij = atlas.transition(i, j, st);
      const Eigen::Vector3d P = atlas.chart_to_canonical(i, st).value;
      const auto direct = atlas.canonical_to_chart(j, P);
      ASSERT_EQ(bool(ij), bool(direct)) << i << " -> " << j << " at " << st.transpose();
      if (!ij) continue;
      ++defined;
      ASSERT_TRUE(i == j || atlas.adjacent(i, j));
      ASSERT_LT((ij->value - direct->value).norm(), 1e-12);
      ASSERT_GT(ij->d.determinant(), 0.0);
      const auto ji = atlas.transition(j, i, ij->value);
      ASSERT_TRUE(ji);
      worst = std::max(worst, (ji->value - st).norm());
      ASSERT_LT((ji->value - st).norm(), 1e-12);
      // Chain rule: Dψ_ji · Dψ_ij = I.
      ASSERT_LT((ji->d * ij->d - Eigen::Matrix2d::Identity()).norm(), 1e-9);
      const auto jk = atlas.transition(j, k, ij->value);
      const auto ik = atlas.transition(i, k, st);
      if (jk && ik) {
        ++composed;
        ASSERT_LT((jk->value - ik->value).norm(), 1e-12);
      }
    }
  }
  EXPECT_GT(defined, testing::kSamples / 20);
  EXPECT_GT(composed, testing::kSamples / 100);
  std::printf("[ n = %d ] %d transitions, %d compositions checked, worst ψ_ji∘ψ_ij %.2e\n",
              GetParam(), defined, composed, worst);
}

// Central differences: first derivatives from values, second derivatives from the analytic
// first derivatives. Samples straddling a piece boundary (a jump of the representative,
// detected by the difference blowing up) are skipped.
TEST_P(NTorusTest, DerivativesMatchFiniteDifferences) {
  const double h = 1e-6;
  int checked = 0;
  double worst1 = 0.0, worst2 = 0.0;
  const int charts = atlas.chart_count();
  const int per_chart = testing::kSamples / charts + 1;
  for (int c = 0; c < charts; ++c) {
    for (const Eigen::Vector2d& raw : testing::chart_samples(square(c), per_chart, 200 + c)) {
      const Eigen::Vector2d st = raw * 0.999;
      const ChartJet<3> jet = atlas.chart_to_canonical(c, st);
      std::array<ChartJet<3>, 2> plus, minus;
      bool smooth = true;
      for (int a = 0; a < 2; ++a) {
        const Eigen::Vector2d e = h * Eigen::Vector2d::Unit(a);
        plus[a] = atlas.chart_to_canonical(c, st + e);
        minus[a] = atlas.chart_to_canonical(c, st - e);
        smooth = smooth && (plus[a].value - minus[a].value).norm() < 10 * h;
      }
      if (!smooth) continue;
      for (int a = 0; a < 2; ++a) {
        const double e1 = ((plus[a].value - minus[a].value) / (2 * h) - jet.d.col(a)).norm();
        // ∂/∂a of ∂/∂s is dd[a] (ss, st); ∂/∂t of ∂/∂t is dd[2].
        const double e2 = ((plus[a].d.col(0) - minus[a].d.col(0)) / (2 * h) - jet.dd[a]).norm();
        const double e3 = ((plus[1].d.col(1) - minus[1].d.col(1)) / (2 * h) - jet.dd[2]).norm();
        worst1 = std::max(worst1, e1);
        worst2 = std::max({worst2, e2, e3});
        ASSERT_LT(e1, 1e-8) << "chart " << c << " at " << st.transpose();
        ASSERT_LT(std::max(e2, e3), 1e-7) << "chart " << c << " at " << st.transpose();
      }
      // canonical_to_chart: derivatives with respect to x, y; those along z are zero.
      const auto inv = atlas.canonical_to_chart(c, jet.value);
      ASSERT_TRUE(inv);
      ASSERT_EQ(inv->d.col(2).norm() + inv->dd[0].col(2).norm() + inv->dd[1].col(2).norm(), 0.0);
      // On the surface its Jacobian inverts the chart's.
      ASSERT_LT((inv->d.leftCols<2>() * jet.d.topRows<2>() - Eigen::Matrix2d::Identity()).norm(),
                1e-9);
      for (int a = 0; a < 2; ++a) {
        const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(a);
        const auto p = atlas.canonical_to_chart(c, jet.value + e);
        const auto m = atlas.canonical_to_chart(c, jet.value - e);
        if (!p || !m || (p->value - m->value).norm() > 1e3 * h) continue;
        const Eigen::Vector2d fd1 = (p->value - m->value) / (2 * h);
        ASSERT_LT((fd1 - inv->d.col(a)).norm(), 1e-7 * (1.0 + fd1.norm()));
        for (int k = 0; k < 2; ++k) {
          const Eigen::Vector3d fd2 = (p->d.row(k) - m->d.row(k)).transpose() / (2 * h);
          ASSERT_LT((fd2 - inv->dd[k].col(a)).norm(), 1e-6 * (1.0 + fd2.norm()));
        }
      }
      // Proto-blend.
      const ChartJet<1> b = atlas.proto_blend(c, st);
      for (int a = 0; a < 2; ++a) {
        const Eigen::Vector2d e = h * Eigen::Vector2d::Unit(a);
        const ChartJet<1> p = atlas.proto_blend(c, st + e), m = atlas.proto_blend(c, st - e);
        ASSERT_NEAR((p.value(0) - m.value(0)) / (2 * h), b.d(0, a), 1e-8);
        ASSERT_NEAR((p.d(0, 0) - m.d(0, 0)) / (2 * h), b.dd[a](0), 1e-6);
        if (a == 1) ASSERT_NEAR((p.d(0, 1) - m.d(0, 1)) / (2 * h), b.dd[2](0), 1e-6);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, testing::kSamples * 9 / 10);
  std::printf("[ n = %d ] %d points, worst first derivative error %.2e, second %.2e\n",
              GetParam(), checked, worst1, worst2);
}

TEST_P(NTorusTest, TransitionDerivativesMatchFiniteDifferences) {
  const double h = 1e-6;
  const int charts = atlas.chart_count();
  int checked = 0;
  for (int i = 0; i < charts; ++i) {
    for (const Eigen::Vector2d& raw : testing::chart_samples(square(i), 2000, 300 + i)) {
      const Eigen::Vector2d st = raw * 0.999;
      for (int j = 0; j < charts; ++j) {
        const auto jet = atlas.transition(i, j, st);
        if (!jet) continue;
        for (int a = 0; a < 2; ++a) {
          const Eigen::Vector2d e = Eigen::Vector2d::Unit(a);
          const auto p = atlas.transition(i, j, st + h * e);
          const auto m = atlas.transition(i, j, st - h * e);
          if (!p || !m || (p->value - m->value).norm() > 100 * h) continue;
          ASSERT_LT(((p->value - m->value) / (2 * h) - jet->d.col(a)).norm(), 1e-7);
          ASSERT_LT(((p->d.col(a) - m->d.col(a)) / (2 * h) - jet->dd[2 * a]).norm(), 1e-6);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST_P(NTorusTest, ProtoBlendsVanishOnTheChartBoundary) {
  for (int c = 0; c < atlas.chart_count(); ++c) {
    for (const Eigen::Vector2d& st : testing::chart_samples(square(c), 2000, 400 + c)) {
      const Eigen::Vector2d inner = st * 0.999;
      ASSERT_GT(atlas.proto_blend(c, inner).value(0), 0.0);
      // Onto the boundary along the ray: value, gradient and Hessian go to zero.
      Eigen::Vector2d edge = st / (square(c) ? 2.0 * st.cwiseAbs().maxCoeff() : 2.0 * st.norm());
      const ChartJet<1> b = atlas.proto_blend(c, edge);
      ASSERT_NEAR(b.value(0), 0.0, 1e-14);
      ASSERT_LT(b.d.norm(), 1e-12);
      for (const auto& m : b.dd) ASSERT_LT(std::abs(m(0)), 1e-10);
      ASSERT_EQ(atlas.proto_blend(c, edge * 1.01).value(0), 0.0);
    }
  }
}

TEST_P(NTorusTest, KleinTriangleRoundTrip) {
  std::mt19937_64 rng(23 + GetParam());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int charts = atlas.chart_count();
  double worst = 0.0;
  for (int k = 0; k < testing::kSamples; ++k) {
    const int c = k % charts;
    const auto corners_raw = testing::chart_samples(square(c), 3, 1000 + k);
    const std::array<Eigen::Vector2d, 3> corners{corners_raw[0], corners_raw[1], corners_raw[2]};
    double b0 = u(rng), b1 = u(rng);
    if (b0 + b1 > 1.0) b0 = 1.0 - b0, b1 = 1.0 - b1;
    const Eigen::Vector3d bary(b0, b1, 1.0 - b0 - b1);
    const Eigen::Vector2d st = atlas.triangle_point(c, corners, bary);
    const Eigen::Vector3d back = atlas.triangle_barycentric(c, corners, st);
    const double area = std::abs((corners[1] - corners[0]).x() * (corners[2] - corners[0]).y() -
                                 (corners[1] - corners[0]).y() * (corners[2] - corners[0]).x());
    if (area < 1e-4) continue;  // near-degenerate triangles amplify rounding
    worst = std::max(worst, (back - bary).norm());
    ASSERT_LT((back - bary).norm(), 1e-9);
    if (k % 100 == 0) {
      for (int v = 0; v < 3; ++v) {
        ASSERT_LT((atlas.triangle_point(c, corners, Eigen::Vector3d::Unit(v)) - corners[v]).norm(),
                  1e-14);
      }
      // Edges are geodesics: the point at t on edge (0, 1) lies on the geodesic between them.
      const double scale = square(c) ? atlas.edge_scale() : atlas.disk_scale();
      const Eigen::Vector2d e = atlas.triangle_point(c, corners, {1.0 - b0, b0, 0.0});
      const Complex a = scale * to_complex(corners[0]), b = scale * to_complex(corners[1]);
      const Complex m = scale * to_complex(e);
      ASSERT_NEAR(hyperbolic_distance(a, m) + hyperbolic_distance(m, b), hyperbolic_distance(a, b),
                  1e-9);
    }
  }
  std::printf("[ n = %d ] worst Klein barycentric round trip %.2e\n", GetParam(), worst);
}

INSTANTIATE_TEST_SUITE_P(Genus, NTorusTest, ::testing::Range(2, 9));

}  // namespace
}  // namespace manifold_uv
