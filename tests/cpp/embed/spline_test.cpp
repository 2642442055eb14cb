// The spline chart embedding: exact on cubics, derivatives that match its values, the
// thin-plate term holding up a square without samples in its middle, and its input checks.
#include <gtest/gtest.h>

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
