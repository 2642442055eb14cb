// The n-holed torus's faces that no chart window holds whole (CGAL's 3torus keeps 16 of its 46
// after the chart fit) get a chart all the same: triangle_chart's extended frame, where the
// chart map is one LFT on the whole Poincaré disk (NTorusAtlas::extended_to_canonical). Their
// corners there must lead back to their vertices' canonical points, the triangle must be
// positive there, and its interior points, placed by the Klein step in that frame, must be
// points of the same mesh triangle: locate() finds them back in it.
#include <gtest/gtest.h>

#include <cmath>

#include "manifold_uv/atlas/hyperbolic.h"
#include "manifold_uv/atlas/n_torus.h"
#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/map/n_torus_map.h"
#include "manifold_uv/map/parameterization.h"
#include "map_test_support.h"

namespace manifold_uv {
namespace {

Complex disk(const Eigen::Vector3d& p) { return {p.x(), p.y()}; }

double distance(const NTorusAtlas& atlas, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  // Both reduced into the central polygon first: the same surface point, one representative.
  const Complex a = disk(p), b = disk(q);
  const Complex ra = atlas.polygon().reduction(a)(a), rb = atlas.polygon().reduction(b)(b);
  return std::abs(ra - rb);
}

class ExtendedFrame : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string dir = testing::cgal_meshes_dir();
    ASSERT_FALSE(dir.empty()) << "tests/cgal_data.py could not extract CGAL's meshes";
    result_ = new Parameterization(parameterize(read_mesh(dir + "/3torus.off")));
  }
  static void TearDownTestSuite() { delete result_; }
  static Parameterization* result_;
};
Parameterization* ExtendedFrame::result_ = nullptr;

TEST_F(ExtendedFrame, ThreeTorusFacesInNoWindowGetAChartAndStayCounted) {
  const ComponentMap& m = result_->components.at(0);
  ASSERT_EQ(m.manifold, ManifoldKind::n_torus);
  ASSERT_TRUE(m.bijective) << m.failure;
  const NTorusAtlas atlas(m.genus);
  const int C = m.charts;
  int extended = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const int c = m.triangle_chart[t];
    ASSERT_GE(c, 0) << "triangle " << t << " has no chart";
    const bool ext = in_extended_frame(m, static_cast<int>(t));
    extended += ext;
    int outside = 0;
    for (int k = 0; k < 3; ++k) {
      outside += !atlas.in_chart(c, m.corner_st[t][k]);
      for (int d = 0; d < C; ++d) {
        const double s = m.chart_st[((t * 3 + k) * C + d) * 2];
        if (ext) EXPECT_TRUE(std::isnan(s)) << "no window holds triangle " << t;
        if (!ext && d == c) EXPECT_EQ(s, m.corner_st[t][k].x());
      }
    }
    // Held by a window exactly when all its corners lie in triangle_chart's.
    EXPECT_EQ(ext, outside > 0) << "triangle " << t;
  }
  // The report stays honest: these faces are still counted as held by no chart.
  EXPECT_EQ(extended, m.faces_without_chart);
  EXPECT_GT(extended, 0) << "3torus's faces all fit a window now: pick a coarser mesh";
  std::printf("[ figures  ] 3torus: %d of %zu triangles in an extended frame only\n", extended,
              m.triangles.size());
}

TEST_F(ExtendedFrame, CornersLeadBackToTheirVerticesAndTheTriangleIsPositive) {
  const ComponentMap& m = result_->components.at(0);
  const NTorusAtlas atlas(m.genus);
  std::vector<Eigen::Vector3d> canonical_of(*std::max_element(m.vertex_ids.begin(), m.vertex_ids.end()) + 1);
  for (std::size_t i = 0; i < m.vertex_ids.size(); ++i) canonical_of[m.vertex_ids[i]] = m.vertex_canonical[i];
  double worst = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (!in_extended_frame(m, static_cast<int>(t))) continue;
    const int c = m.triangle_chart[t];
    const double scale = atlas.chart_shape(c) == ChartShape::square ? atlas.edge_scale() : atlas.disk_scale();
    std::array<Complex, 3> w;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d P = atlas.extended_to_canonical(c, m.corner_st[t][k]);
      worst = std::max({worst, distance(atlas, P, canonical_of[m.triangles[t][k]]),
                        distance(atlas, P, m.corner_canonical[t][k])});
      w[k] = scale * to_complex(m.corner_st[t][k]);
    }
    // The frame is the chart's Poincaré disk z = scale · st: a positive geodesic triangle.
    EXPECT_GT(hyperbolic_triangle_area(w[0], w[1], w[2]), 0) << "triangle " << t;
    EXPECT_GT(klein_signed_area2(w[0], w[1], w[2]), 0) << "triangle " << t;
  }
  EXPECT_LT(worst, 1e-9);
  std::printf("[ figures  ] 3torus: extended corners back at their vertices to %.1e\n", worst);
}

TEST_F(ExtendedFrame, InteriorPointsReduceIntoTheirTriangleAndLocateFindsThem) {
  const ComponentMap& m = result_->components.at(0);
  const NTorusAtlas atlas(m.genus);
  constexpr int k = 8;
  int points = 0, missed = 0;
  double worst = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (!in_extended_frame(m, static_cast<int>(t))) continue;
    const int c = m.triangle_chart[t];
    for (int j = 1; j < k - 1; ++j)
      for (int i = 1; i + j < k; ++i) {
        const Eigen::Vector3d bary(double(k - i - j) / k, double(i) / k, double(j) / k);
        const Eigen::Vector2d st = atlas.triangle_point(c, m.corner_st[t], bary);
        const Eigen::Vector3d P = atlas.extended_to_canonical(c, st);
        const auto [found, b] = m.inverse->locate(P);
        ++points;
        if (found < 0) {
          ++missed;
          continue;
        }
        ASSERT_EQ(found, static_cast<int>(t)) << "bary " << bary.transpose() << " of triangle " << t;
        EXPECT_GT(b.minCoeff(), 0) << "triangle " << t;
        // locate's coordinates are Klein barycentrics of the triangle's own connected copy:
        // they must give the same surface point back.
        Complex kz = 0;
        for (int q = 0; q < 3; ++q) kz += b[q] * poincare_to_klein(disk(m.corner_canonical[t][q]));
        const Complex z = klein_to_poincare(kz);
        worst = std::max(worst, distance(atlas, {z.real(), z.imag(), 0}, P));
      }
  }
  EXPECT_GT(points - missed, points / 2);
  EXPECT_LT(worst, 1e-9);
  // A known gap of the inverse map (fails the day it closes): on 3torus's huge triangles
  // locate returns -1 for some points of the central polygon, whatever frame placed them
  // (238 of 14,059 uniform samples of |z| < 0.85, measured; none is in another triangle).
  EXPECT_GT(missed, 0) << "locate finds every point now: make this a plain check";
  std::printf("[ figures  ] 3torus: %d interior points of extended triangles, %d found back in "
              "theirs to %.1e, %d not found by locate\n",
              points, points - missed, worst, missed);
}

TEST_F(ExtendedFrame, ExtendedFrameRefusesPointsPastItAndBadCharts) {
  const NTorusAtlas atlas(3);
  const double inside = 1 / atlas.disk_scale(), edge = 1 / atlas.edge_scale();
  EXPECT_THROW(atlas.extended_to_canonical(0, {inside, 0}), InputError);
  EXPECT_THROW(atlas.extended_to_canonical(1, {0.8 * edge, 0.8 * edge}), InputError);
  EXPECT_THROW(atlas.extended_to_canonical(0, {NAN, 0}), InputError);
  EXPECT_THROW(atlas.extended_to_canonical(-1, {0, 0}), InputError);
  EXPECT_THROW(atlas.extended_to_canonical(atlas.chart_count(), {0, 0}), InputError);
  EXPECT_THROW(atlas.extended_to_chart(0, {0.9 * inside, 0}, atlas.chart_count()), InputError);
  EXPECT_THROW(atlas.extended_to_chart(0, {inside, 0}, 1), InputError);
  // Inside the window the extended frame is the chart itself; past it, the LFT into another
  // chart agrees with that chart's own coordinates of the same point.
  const Eigen::Vector2d st(0.3, -0.2);
  EXPECT_LT((atlas.extended_to_canonical(0, st) - atlas.chart_to_canonical(0, st).value).norm(),
            1e-14);
  const Eigen::Vector2d far(0.6, 0.1);  // past the inside chart's window, inside its frame
  ASSERT_FALSE(atlas.in_chart(0, far));
  const Eigen::Vector3d P = atlas.extended_to_canonical(0, far);
  const int d = atlas.partition_chart(P);
  const std::optional<Lft> to_d = atlas.extended_to_chart(0, far, d);
  ASSERT_TRUE(to_d);
  const Eigen::Vector2d in_d = to_vector((*to_d)(to_complex(far)));
  EXPECT_LT((in_d - atlas.canonical_to_chart(d, P)->value).norm(), 1e-12);
  // Exactly the charts whose windows hold the point give an LFT, and it agrees with them.
  int missing = 0;
  for (int c = 0; c < atlas.chart_count(); ++c) {
    const auto jet = atlas.canonical_to_chart(c, P);
    const std::optional<Lft> to_c = atlas.extended_to_chart(0, far, c);
    EXPECT_EQ(jet.has_value(), to_c.has_value()) << "chart " << c;
    if (jet && to_c) EXPECT_LT((to_vector((*to_c)(to_complex(far))) - jet->value).norm(), 1e-12);
    missing += !jet;
  }
  EXPECT_GT(missing, 0);
}

}  // namespace
}  // namespace manifold_uv
