// The spline chart embedding: exact on cubics, derivatives that match its values, the
// thin-plate term holding up a square without samples in its middle, refinement levels that
// follow a densely packed cluster and vanish away from it, and its input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "manifold_uv/embed/spline_embedding.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

Eigen::Vector3d cubic(const Eigen::Vector2d& p) {
  const double s = p.x(), t = p.y();
  return {s * s * s - 2 * s * t + 0.5, t * t * s + t, s * s * t * t - t * t * t};
}

ChartSamples scattered(int n, unsigned seed, bool hole = false) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ChartSamples samples;
  while (static_cast<int>(samples.st.size()) < n) {
    const Eigen::Vector2d p(unit(random), unit(random));
    if (hole && (p - Eigen::Vector2d(0.5, 0.5)).norm() < 0.2) continue;
    samples.st.push_back(p);
    samples.position.push_back(cubic(p));
  }
  samples.st.push_back({0, 0});
  samples.position.push_back(cubic({0, 0}));
  samples.st.push_back({1, 1});
  samples.position.push_back(cubic({1, 1}));
  return samples;
}

TEST(Spline, ReproducesBicubicsWithoutSmoothing) {
  SplineOptions o;
  o.smoothness = 0;
  o.corrections = 0;
  o.intervals = 6;
  const auto fit = fit_spline(scattered(2000, 1), o);
  for (double s : {0.1, 0.37, 0.8})
    for (double t : {0.05, 0.5, 0.93})
      EXPECT_LT((fit->evaluate({s, t}).value - cubic({s, t})).norm(), 1e-9);
}

TEST(Spline, DerivativesMatchFiniteDifferences) {
  const auto fit = fit_spline(scattered(500, 2));
  const Eigen::Vector2d p(0.43, 0.61);
  const double h = 1e-5;
  const ChartJet<3> E = fit->evaluate(p);
  const Eigen::Vector2d es(h, 0), et(0, h);
  EXPECT_LT(
      (E.d.col(0) - (fit->evaluate(p + es).value - fit->evaluate(p - es).value) / (2 * h)).norm(),
      1e-7);
  EXPECT_LT(
      (E.d.col(1) - (fit->evaluate(p + et).value - fit->evaluate(p - et).value) / (2 * h)).norm(),
      1e-7);
  EXPECT_LT((E.dd[0] - (fit->evaluate(p + es).d.col(0) - fit->evaluate(p - es).d.col(0)) / (2 * h))
                .norm(),
            1e-6);
  EXPECT_LT((E.dd[1] - (fit->evaluate(p + et).d.col(0) - fit->evaluate(p - et).d.col(0)) / (2 * h))
                .norm(),
            1e-6);
  EXPECT_LT((E.dd[2] - (fit->evaluate(p + et).d.col(1) - fit->evaluate(p - et).d.col(1)) / (2 * h))
                .norm(),
            1e-6);
}

TEST(Spline, SmoothnessFillsCellsWithoutSamples) {
  // A hole of radius 0.2 and many intervals: the thin-plate term keeps the fit near the cubic.
  SplineOptions o;
  o.intervals = 30;
  o.corrections = 0;
  const auto fit = fit_spline(scattered(3000, 3, true), o);
  EXPECT_LT((fit->evaluate({0.5, 0.5}).value - cubic({0.5, 0.5})).norm(), 1e-2);
  o.smoothness = 0;
  // Without it the system is still solvable (the ridge), but the hole is unconstrained.
  EXPECT_NO_THROW(fit_spline(scattered(3000, 3, true), o));
}

// Uniform samples plus 2000 packed into a disk of radius 0.01 that carry a bump of height 0.3
// and width 0.004: the base grid (one cell ≈ 0.03) cannot follow it, the levels must.
ChartSamples clustered() {
  ChartSamples s = scattered(2000, 6);
  s.area.assign(s.st.size(), 1.0 / 2000);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector2d centre(0.5, 0.5);
  for (int k = 0; k < 2000; ++k) {
    const double r = 0.01 * std::sqrt(unit(random)), a = 2 * M_PI * unit(random);
    const Eigen::Vector2d p = centre + r * Eigen::Vector2d(std::cos(a), std::sin(a));
    s.st.push_back(p);
    s.position.push_back(cubic(p) +
                         Eigen::Vector3d(0, 0, 0.3 * std::exp(-r * r / (2 * 0.004 * 0.004))));
    s.area.push_back(M_PI * 1e-4 / 2000);
  }
  return s;
}

double worst_residual(const SplineEmbedding& fit, const ChartSamples& s) {
  double worst = 0;
  for (std::size_t k = 0; k < s.st.size(); ++k)
    worst = std::max(worst, (fit.evaluate(s.st[k]).value - s.position[k]).norm());
  return worst;
}

TEST(Spline, RefinementFollowsADenseCluster) {
  const ChartSamples s = clustered();
  SplineOptions o;
  o.reference_length = 1.0;
  o.corrections = 0;  // both fits on the same base
  const auto refined = fit_spline(s, o);
  o.tolerance = 0;
  const auto plain = fit_spline(s, o);
  ASSERT_FALSE(refined->levels().empty());
  EXPECT_TRUE(plain->levels().empty());
  const double before = worst_residual(*plain, s), after = worst_residual(*refined, s);
  std::printf("[ figures  ] cluster: worst residual %.3e without levels, %.3e with %zu\n", before,
              after, refined->levels().size());
  EXPECT_GT(before, 0.05);
  EXPECT_LT(after, o.slip_tolerance);  // the guard's bound (off the surface: o.tolerance)
  EXPECT_LT(after, before / 10);
  // Away from the cluster the levels vanish: the refined fit is the plain one there.
  for (const Eigen::Vector2d p : {Eigen::Vector2d(0.2, 0.8), Eigen::Vector2d(0.9, 0.1)})
    EXPECT_LT((refined->evaluate(p).value - plain->evaluate(p).value).norm(), 1e-12);
  // The levels keep the surface C2: derivatives still match finite differences in the cluster.
  const Eigen::Vector2d p(0.503, 0.498), es(1e-6, 0);
  const ChartJet<3> E = refined->evaluate(p);
  EXPECT_LT(
      (E.d.col(0) - (refined->evaluate(p + es).value - refined->evaluate(p - es).value) / 2e-6)
          .norm(),
      1e-4 * E.d.col(0).norm() + 1e-6);
  EXPECT_LT(
      (E.dd[0] - (refined->evaluate(p + es).d.col(0) - refined->evaluate(p - es).d.col(0)) / 2e-6)
          .norm(),
      1e-3 * E.dd[0].norm() + 1e-3);
}

TEST(Spline, RejectsBadLevelsAndDensities) {
  SplineEmbedding e({0, 0}, 1.0, 2, std::vector<Eigen::Vector3d>(25, Eigen::Vector3d::Zero()));
  EXPECT_THROW(e.add_level(3, {}), InputError);                               // not a multiple of 2
  EXPECT_THROW(e.add_level(4, {{49, Eigen::Vector3d::Zero()}}), InputError);  // 7² keys
  EXPECT_THROW(e.add_level(4, {{3, Eigen::Vector3d(NAN, 0, 0)}}), InputError);
  EXPECT_NO_THROW(e.add_level(4, {{48, Eigen::Vector3d::Ones()}}));
  ChartSamples s = scattered(10, 4);
  s.area.assign(s.st.size(), 1.0);
  s.area[2] = -1;
  EXPECT_THROW(fit_spline(s), InputError);
  s.area.pop_back();
  EXPECT_THROW(fit_spline(s), InputError);
  s = scattered(10, 4);
  s.triangles.push_back({0, 1, 12});
  EXPECT_THROW(fit_spline(s), InputError);
  SplineOptions o;
  o.sagitta = -0.1;
  EXPECT_THROW(fit_spline(scattered(10, 4), o), InputError);
  o.sagitta = 0.1;
  o.flat_far = NAN;
  EXPECT_THROW(fit_spline(scattered(10, 4), o), InputError);
}

TEST(Spline, RejectsBadSamples) {
  EXPECT_THROW(fit_spline(ChartSamples{}), InputError);
  ChartSamples s = scattered(10, 4);
  s.position.pop_back();
  EXPECT_THROW(fit_spline(s), InputError);
  s = scattered(10, 4);
  s.st[3].x() = NAN;
  EXPECT_THROW(fit_spline(s), InputError);
  EXPECT_THROW(SplineEmbedding({0, 0}, 1.0, 2, std::vector<Eigen::Vector3d>(3)), InputError);
}

}  // namespace
}  // namespace manifold_uv
