// Blends of §6: a partition of unity, C^k across chart boundaries inside the manifold, and
// still well defined (no 0/0) on the manifold's own boundary.
#include "manifold_uv/atlas/blend.h"

#include <gtest/gtest.h>

#include "atlas_fixture.h"

namespace manifold_uv::test {
namespace {

TEST(AtlasBlend, PartitionOfUnity) {
  for (const auto& atlas : all_atlases()) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 50);
    double sum_error = 0.0, jet_sum_error = 0.0, agreement = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      const Eigen::Vector3d P = uniform_point(atlas->kind(), rng);
      const std::vector<double> B = blend(*atlas, P);
      const ManifoldPoint point = atlas->manifold_point(P);
      double sum = 0.0;
      for (int k = 0; k < atlas->chart_count(); ++k) {
        ASSERT_GE(B[k], 0.0);
        if (!atlas->canonical_to_chart(k, P)) ASSERT_EQ(B[k], 0.0) << "chart " << k;
        sum += B[k];
      }
      sum_error = std::max(sum_error, std::abs(sum - 1.0));
      // The same weights seen from one of the charts, whose derivatives sum to 0.
      const ChartPoint& a = point[rng() % point.size()];
      const std::vector<ChartJet<1>> jets = blend_in_chart(*atlas, a.chart, a.st);
      ChartJet<1> total = jets[0];
      for (int k = 1; k < atlas->chart_count(); ++k) {
        total.value += jets[k].value;
        total.d += jets[k].d;
        for (int m = 0; m < 3; ++m) total.dd[m] += jets[k].dd[m];
      }
      jet_sum_error = std::max({jet_sum_error, std::abs(total.value(0) - 1.0), total.d.norm(),
                                total.dd[0].norm(), total.dd[1].norm(), total.dd[2].norm()});
      for (int k = 0; k < atlas->chart_count(); ++k) {
        agreement = std::max(agreement, std::abs(jets[k].value(0) - B[k]));
      }
    }
    report("max |Σ B_k − 1|", *atlas, sum_error);
    report("max |Σ B_k − 1| and |Σ DB_k|, |Σ D²B_k| in a chart", *atlas, jet_sum_error);
    report("max |blend_in_chart − blend|", *atlas, agreement);
    EXPECT_LE(sum_error, 1e-12);
    EXPECT_LE(jet_sum_error, 1e-9);
    EXPECT_LE(agreement, 1e-12);
  }
}

// With b(x) + b(x + ½) = 1, the cylinder's and torus' proto-blends already sum to 1.
TEST(AtlasBlend, CylinderAndTorusProtoBlendsSumToOne) {
  std::vector<std::unique_ptr<Atlas>> atlases;
  atlases.push_back(std::make_unique<CylinderAtlas>());
  atlases.push_back(std::make_unique<TorusAtlas>());
  for (const auto& atlas : atlases) {
    SCOPED_TRACE(name(*atlas));
    std::mt19937_64 rng(kSeed + 51);
    double worst = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      double sum = 0.0;
      for (const ChartPoint& a : atlas->manifold_point(uniform_point(atlas->kind(), rng))) {
        sum += atlas->proto_blend(a.chart, a.st).value(0);
      }
      worst = std::max(worst, std::abs(sum - 1.0));
    }
    EXPECT_LE(worst, 1e-12);
  }
}

// B_k and its first and second derivatives, in the coordinates of a neighbouring chart,
// go to 0 as the point approaches chart k's boundary inside the manifold: at distance ε
// like ε⁴, ε³ and ε² (b is C³ with b ~ 560 x⁴ at its ends).
TEST(AtlasBlend, VanishesWithDerivativesAtInteriorChartBoundaries) {
  std::vector<std::unique_ptr<Atlas>> atlases;
  atlases.push_back(std::make_unique<CylinderAtlas>());
  atlases.push_back(std::make_unique<SphereAtlas>());
  atlases.push_back(std::make_unique<TorusAtlas>());
  const double epsilons[3] = {1e-2, 1e-3, 1e-4};
  for (const auto& atlas : atlases) {
    SCOPED_TRACE(name(*atlas));
    // The cylinder's t sides are its rims, not interior boundaries.
    const int sides = atlas->kind() == ManifoldKind::cylinder ? 2 : 4;
    double largest[3][3] = {};  // [ε][value, |d|, |dd|]
    std::mt19937_64 rng(kSeed + 52);
    for (int e = 0; e < 3; ++e) {
      for (int n = 0; n < 20000; ++n) {
        const int k = static_cast<int>(rng() % atlas->chart_count());
        const int side = static_cast<int>(rng() % sides);
        const double along = 0.02 + 0.96 * uniform(rng);
        const double across = side % 2 == 0 ? epsilons[e] : 1.0 - epsilons[e];
        const Eigen::Vector2d st =
            side < 2 ? Eigen::Vector2d(across, along) : Eigen::Vector2d(along, across);
        const Eigen::Vector3d P = atlas->chart_to_canonical(k, st).value;
        // A chart holding P well inside, from which to look at B_k.
        int viewer = -1;
        Eigen::Vector2d at;
        for (const ChartPoint& a : atlas->manifold_point(P)) {
          const double inside = std::min({a.st.x(), 1 - a.st.x(), a.st.y(), 1 - a.st.y()});
          if (a.chart != k && inside > 0.01) {
            viewer = a.chart;
            at = a.st;
            break;
          }
        }
        ASSERT_GE(viewer, 0) << "no chart holds the boundary point well inside";
        const ChartJet<1> B = blend_in_chart(*atlas, viewer, at)[k];
        largest[e][0] = std::max(largest[e][0], std::abs(B.value(0)));
        largest[e][1] = std::max(largest[e][1], B.d.norm());
        largest[e][2] = std::max({largest[e][2], B.dd[0].norm(), B.dd[1].norm(), B.dd[2].norm()});
      }
    }
    const char* what[3] = {"|B_k|", "|DB_k|", "|D²B_k|"};
    for (int order = 0; order < 3; ++order) {
      for (int e = 0; e < 3; ++e) {
        report(std::string("max ") + what[order] + " at distance " + std::to_string(epsilons[e]),
               *atlas, largest[e][order]);
      }
      // Each tenfold step towards the boundary divides by about 10^(4 - order).
      const double rate = std::pow(10.0, 4 - order);
      EXPECT_LE(largest[1][order], 2.0 * largest[0][order] / rate) << what[order];
      EXPECT_LE(largest[2][order], 2.0 * largest[1][order] / rate) << what[order];
    }
    EXPECT_LE(largest[2][0], 1e-12);
    EXPECT_LE(largest[2][1], 1e-8);
    EXPECT_LE(largest[2][2], 1e-3);
  }
}

// On the manifold's own boundary (the plane's sides and corners, the cylinder's rims) the
// blends are still a partition of unity, with finite derivatives.
TEST(AtlasBlend, DefinedOnTheManifoldsOwnBoundary) {
  std::mt19937_64 rng(kSeed + 53);
  PlaneAtlas plane;
  for (const Eigen::Vector2d& st :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0.3),
        Eigen::Vector2d(0.7, 1), Eigen::Vector2d(1, 0.5), Eigen::Vector2d(0.2, 0)}) {
    EXPECT_EQ(blend(plane, Eigen::Vector3d(st.x(), st.y(), 0))[0], 1.0);
    const ChartJet<1> B = blend_in_chart(plane, 0, st)[0];
    EXPECT_EQ(B.value(0), 1.0);
    EXPECT_EQ(B.d.norm(), 0.0);
  }
  CylinderAtlas cylinder;
  for (int n = 0; n < 10000; ++n) {
    const double theta = 2.0 * M_PI * uniform(rng), y = n % 2 == 0 ? -0.5 : 0.5;
    const Eigen::Vector3d P(std::cos(theta), y, std::sin(theta));
    const std::vector<double> B = blend(cylinder, P);
    EXPECT_NEAR(B[0] + B[1] + B[2], 1.0, 1e-12);
    const ManifoldPoint point = cylinder.manifold_point(P);
    ASSERT_EQ(point.size(), 2u);
    double sum = 0.0;
    for (const ChartJet<1>& jet : blend_in_chart(cylinder, point[0].chart, point[0].st)) {
      ASSERT_TRUE(jet.d.allFinite() && jet.dd[0].allFinite() && jet.dd[2].allFinite());
      sum += jet.value(0);
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace manifold_uv::test
