// The thin-plate RBF chart embeddings of eq. 54: interpolation, linear precision, derivatives,
// the reduced variant, and the refusals.
#include <gtest/gtest.h>

#include <random>

#include "manifold_uv/embed/rbf_embedding.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

Eigen::Vector3d smooth(const Eigen::Vector2d& p) {
  return {std::sin(2 * p.x()) + p.y(), std::cos(p.x() + 3 * p.y()), p.x() * p.y()};
}

ChartSamples scattered(int n, unsigned seed, bool linear = false) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ChartSamples samples;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p(unit(random), unit(random));
    samples.st.push_back(p);
    samples.position.push_back(linear ? Eigen::Vector3d(1 + 2 * p.x(), p.y() - p.x(), 3.0) : smooth(p));
  }
  return samples;
}

TEST(Rbf, ExactInterpolates) {
  const ChartSamples s = scattered(400, 1);
  const auto fit = fit_rbf_exact(s);
  double worst = 0;
  for (std::size_t i = 0; i < s.st.size(); ++i) worst = std::max(worst, (fit->evaluate(s.st[i]).value - s.position[i]).norm());
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT((fit->evaluate({0.5, 0.5}).value - smooth({0.5, 0.5})).norm(), 1e-3);
}

TEST(Rbf, LinearPrecision) {
  const auto fit = fit_rbf_exact(scattered(50, 2, true));
  const ChartJet<3> E = fit->evaluate({0.3, 0.9});
  EXPECT_LT((E.value - Eigen::Vector3d(1.6, 0.6, 3.0)).norm(), 1e-9);
  EXPECT_LT((E.d.col(0) - Eigen::Vector3d(2, -1, 0)).norm(), 1e-8);
  EXPECT_LT(E.dd[1].norm(), 1e-7);
}

TEST(Rbf, DerivativesMatchFiniteDifferences) {
  const auto fit = fit_rbf_exact(scattered(100, 3));
  const Eigen::Vector2d p(0.431, 0.617), es(1e-5, 0), et(0, 1e-5);
  const ChartJet<3> E = fit->evaluate(p);
  EXPECT_LT((E.d.col(0) - (fit->evaluate(p + es).value - fit->evaluate(p - es).value) / 2e-5).norm(), 1e-6);
  EXPECT_LT((E.dd[0] - (fit->evaluate(p + es).d.col(0) - fit->evaluate(p - es).d.col(0)) / 2e-5).norm(), 1e-4);
  EXPECT_LT((E.dd[1] - (fit->evaluate(p + et).d.col(0) - fit->evaluate(p - et).d.col(0)) / 2e-5).norm(), 1e-4);
  EXPECT_LT((E.dd[2] - (fit->evaluate(p + et).d.col(1) - fit->evaluate(p - et).d.col(1)) / 2e-5).norm(), 1e-4);
}

TEST(Rbf, ReducedStaysCloseAndEqualsExactWhenSmall) {
  const ChartSamples s = scattered(2000, 4);
  const auto reduced = fit_rbf_reduced(s, 200);
  EXPECT_EQ(reduced->centre_count(), 200);
  double worst = 0;
  for (std::size_t i = 0; i < s.st.size(); ++i) worst = std::max(worst, (reduced->evaluate(s.st[i]).value - s.position[i]).norm());
  EXPECT_LT(worst, 2e-2);  // measured 6.6e-3, at the square's border
  const ChartSamples small = scattered(100, 5);
  const auto a = fit_rbf_reduced(small, 200), b = fit_rbf_exact(small);
  EXPECT_LT((a->evaluate({0.2, 0.7}).value - b->evaluate({0.2, 0.7}).value).norm(), 1e-12);
}

TEST(Rbf, Refusals) {
  EXPECT_THROW(fit_rbf_exact(scattered(kRbfExactMaxCentres + 1, 6)), InputError);
  EXPECT_THROW(fit_rbf_exact(scattered(2, 6)), InputError);
  ChartSamples line;
  for (int i = 0; i < 10; ++i) {
    line.st.push_back({0.1 * i, 0.2 * i});
    line.position.push_back({double(i), 0, 0});
  }
  EXPECT_THROW(fit_rbf_exact(line), InputError);
  EXPECT_THROW(fit_rbf_reduced(scattered(100, 7), 2), InputError);
  ChartSamples bad = scattered(10, 8);
  bad.position[2].z() = INFINITY;
  EXPECT_THROW(fit_rbf_exact(bad), InputError);
}

}  // namespace
}  // namespace manifold_uv
