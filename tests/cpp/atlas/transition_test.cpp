// The transition laws of §3: ψ_ii = id, ψ_ji ∘ ψ_ij = id, ψ_jk ∘ ψ_ij = ψ_ik wherever the
// charts hold the point; transitions exist exactly on the overlaps; adjacent() tells the truth.
#include <gtest/gtest.h>

#include "atlas_fixture.h"

namespace manifold_uv::test {
namespace {

TEST(AtlasTransition, ReflexiveSymmetricTransitive) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 10);
    double reflexive = 0.0, symmetric = 0.0, transitive = 0.0;
    long long triples = 0;
    for (int n = 0; n < kSamples; ++n) {
      const ManifoldPoint point = atlas->manifold_point(uniform_point(atlas->kind(), rng));
      ASSERT_FALSE(point.empty());
      for (const ChartPoint& a : point) {
        const auto self = atlas->transition(a.chart, a.chart, a.st);
        ASSERT_TRUE(self.has_value());
        reflexive = std::max(reflexive, (self->value - a.st).norm());
        for (const ChartPoint& b : point) {
          const auto ab = atlas->transition(a.chart, b.chart, a.st);
          ASSERT_TRUE(ab.has_value());
          EXPECT_LE((ab->value - b.st).norm(), 1e-12);
          const auto ba = atlas->transition(b.chart, a.chart, ab->value);
          ASSERT_TRUE(ba.has_value());
          symmetric = std::max(symmetric, (ba->value - a.st).norm());
          for (const ChartPoint& c : point) {
            const auto bc = atlas->transition(b.chart, c.chart, ab->value);
            const auto ac = atlas->transition(a.chart, c.chart, a.st);
            ASSERT_TRUE(bc.has_value() && ac.has_value());
            transitive = std::max(transitive, (bc->value - ac->value).norm());
            ++triples;
          }
        }
      }
      // Outside the overlap there is no transition.
      for (int j = 0; j < atlas->chart_count(); ++j) {
        bool holds = false;
        for (const ChartPoint& a : point) holds = holds || a.chart == j;
        if (!holds) EXPECT_FALSE(atlas->transition(point[0].chart, j, point[0].st).has_value());
      }
    }
    report("max |ψ_ii − id|", *atlas, reflexive);
    report("max |ψ_ji ∘ ψ_ij − id|", *atlas, symmetric);
    report("max |ψ_jk ∘ ψ_ij − ψ_ik|", *atlas, transitive);
    report("chart triples checked", *atlas, static_cast<double>(triples));
    EXPECT_LE(reflexive, 1e-12);
    EXPECT_LE(symmetric, 1e-12);
    EXPECT_LE(transitive, 1e-12);
  }
}

TEST(AtlasTransition, AdjacentMatchesObservedOverlaps) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    const int C = atlas->chart_count();
    std::vector<char> seen(C * C, 0);
    std::mt19937_64 rng(kSeed + 11);
    for (int n = 0; n < kSamples; ++n) {
      const ManifoldPoint point = atlas->manifold_point(uniform_point(atlas->kind(), rng));
      for (const ChartPoint& a : point)
        for (const ChartPoint& b : point) seen[a.chart * C + b.chart] = 1;
    }
    for (int i = 0; i < C; ++i)
      for (int j = 0; j < C; ++j)
        if (i != j) EXPECT_EQ(atlas->adjacent(i, j), seen[i * C + j] != 0) << i << ", " << j;
  }
}

// §4.3/§4.4 with the notes: the torus and cylinder transitions are translations, by ½ of a
// chart (a third of a period, which a chart spans 2/3 of), not by ¼ as printed.
TEST(AtlasTransition, TorusAndCylinderTransitionsAreHalfChartTranslations) {
  std::vector<std::unique_ptr<Atlas>> atlases;
  atlases.push_back(std::make_unique<CylinderAtlas>());
  atlases.push_back(std::make_unique<TorusAtlas>());
  for (const auto& atlas : atlases) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 12);
    double jacobian = 0.0, hessian = 0.0, shift = 0.0;
    bool saw_half = false;
    for (int n = 0; n < kSamples; ++n) {
      const ManifoldPoint point = atlas->manifold_point(uniform_point(atlas->kind(), rng));
      for (const ChartPoint& a : point) {
        for (const ChartPoint& b : point) {
          const auto psi = atlas->transition(a.chart, b.chart, a.st);
          ASSERT_TRUE(psi.has_value());
          jacobian = std::max(jacobian, (psi->d - Eigen::Matrix2d::Identity()).norm());
          for (const auto& dd : psi->dd) hessian = std::max(hessian, dd.norm());
          const Eigen::Vector2d delta = psi->value - a.st;
          for (int k = 0; k < 2; ++k) {
            const double nearest = std::round(2.0 * delta(k)) / 2.0;
            shift = std::max(shift, std::abs(delta(k) - nearest));
            EXPECT_LE(std::abs(nearest), 0.5);
            saw_half = saw_half || std::abs(nearest) == 0.5;
          }
        }
      }
    }
    report("max |Dψ − I|", *atlas, jacobian);
    report("max |D²ψ|", *atlas, hessian);
    report("max distance of the shift from {0, ±1/2}", *atlas, shift);
    EXPECT_LE(jacobian, 1e-9);
    EXPECT_LE(hessian, 1e-9);
    EXPECT_LE(shift, 1e-12);
    EXPECT_TRUE(saw_half);
  }
}

}  // namespace
}  // namespace manifold_uv::test
