// The evaluation of the blended surface at mesh points (ComponentEmbedding::evaluate, whose
// Embedding::jet takes the translation shortcut on the plane, cylinder and torus) against a
// reference written here from the paper's formulas alone (issue #6, item 6): every chart k
// the atlas's own Atlas::transition reaches (through the canonical surface, no shortcut),
// its proto-blend and chart embedding pulled back by a chain rule on full Hessians, weights
// B_k / Σ B normalised by the product rule, then I, II and the shape operator I⁻¹ II with
// Eigen's eigen-solver. The two share only the chart embeddings and the atlas's maps, and
// agree to the round-off of the transitions and of the two curvature formulas (measured, largest
// over each mesh's points: positions 1.5e-15 of the size, normals 4.7e-15, curvatures 2.1e-12
// relative on the sphere and at most 1.2e-13 elsewhere, area elements 2.7e-15).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cstdio>
#include <random>
#include <vector>

#include "embed_test_support.h"
#include "manifold_uv/embed/corner_charts.h"
#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"
#include "map/map_test_support.h"

namespace manifold_uv {
namespace {

// A map R² → R^n near a point: value, gradient (n × 2) and one Hessian per component.
struct Taylor {
  Eigen::VectorXd value;
  Eigen::MatrixXd gradient;
  std::vector<Eigen::Matrix2d> hessian;
};

template <int N>
Taylor taylor(const ChartJet<N>& j) {
  Taylor t{j.value, j.d, {}};
  for (int i = 0; i < N; ++i) {
    Eigen::Matrix2d h;
    h << j.dd[0](i), j.dd[1](i), j.dd[1](i), j.dd[2](i);
    t.hessian.push_back(h);
  }
  return t;
}

// f ∘ ψ: ∇ = ∇f J, H_i = Jᵀ H_i J + Σ_r ∂_r f_i Hψ_r.
Taylor pull_back(const Taylor& f, const Taylor& psi) {
  Taylor r{f.value, f.gradient * psi.gradient, {}};
  for (std::size_t i = 0; i < f.hessian.size(); ++i) {
    Eigen::Matrix2d h = psi.gradient.transpose() * f.hessian[i] * psi.gradient;
    for (int k = 0; k < 2; ++k) h += f.gradient(i, k) * psi.hessian[k];
    r.hessian.push_back(h);
  }
  return r;
}

// Scalar a times vector-valued f (product rule).
Taylor scale(const Taylor& a, const Taylor& f) {
  const double w = a.value(0);
  const Eigen::RowVector2d g = a.gradient.row(0);
  Taylor r{w * f.value, w * f.gradient + f.value * g, {}};
  for (std::size_t i = 0; i < f.hessian.size(); ++i) {
    const Eigen::RowVector2d fi = f.gradient.row(i);
    r.hessian.push_back(w * f.hessian[i] + f.value(i) * a.hessian[0] + g.transpose() * fi +
                        fi.transpose() * g);
  }
  return r;
}

// 1 / a for a scalar a > 0.
Taylor reciprocal(const Taylor& a) {
  const double v = a.value(0);
  const Eigen::RowVector2d g = a.gradient.row(0);
  Taylor r{Eigen::VectorXd::Constant(1, 1 / v), -g / (v * v), {}};
  r.hessian.push_back(2 * g.transpose() * g / (v * v * v) - a.hessian[0] / (v * v));
  return r;
}

void accumulate(Taylor& sum, const Taylor& x) {
  if (sum.value.size() == 0) {
    sum = x;
    return;
  }
  sum.value += x.value;
  sum.gradient += x.gradient;
  for (std::size_t i = 0; i < x.hessian.size(); ++i) sum.hessian[i] += x.hessian[i];
}

struct Reference {
  Eigen::Vector3d position, normal, d1;
  double gaussian, mean, k1, k2, area_element;
};

// The surface from its jet in some chart: I, II (sign: a sphere with outward normals is
// positive) and the eigen-decomposition of I⁻¹ II.
Reference geometry(const Taylor& E, int orientation) {
  Reference r;
  r.position = E.value;
  const Eigen::Vector3d Es = E.gradient.col(0), Et = E.gradient.col(1);
  r.area_element = Es.cross(Et).norm();
  r.normal = orientation * Es.cross(Et).normalized();
  Eigen::Matrix2d I, II;
  I << Es.dot(Es), Es.dot(Et), Es.dot(Et), Et.dot(Et);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      II(a, b) = -(r.normal.x() * E.hessian[0](a, b) + r.normal.y() * E.hessian[1](a, b) +
                   r.normal.z() * E.hessian[2](a, b));
  const Eigen::Matrix2d S = I.inverse() * II;
  r.gaussian = S.determinant();
  r.mean = S.trace() / 2;
  Eigen::EigenSolver<Eigen::Matrix2d> solver(S);
  Eigen::Vector2d k = solver.eigenvalues().real();
  const int top = k(0) >= k(1) ? 0 : 1;
  r.k1 = k(top);
  r.k2 = k(1 - top);
  const Eigen::Vector2d v = solver.eigenvectors().col(top).real();
  r.d1 = (v(0) * Es + v(1) * Et).normalized();
  return r;
}

// Eq. 52 in chart c at st, every chart's share through Atlas::transition.
Reference reference_point(const Embedding& surface, int c, const Eigen::Vector2d& st) {
  const Atlas& atlas = surface.atlas();
  const ChartEmbedding* own = surface.chart_embedding(c);
  bool alone = own != nullptr;
  for (int k = 0; k < atlas.chart_count(); ++k)
    if (k != c && atlas.adjacent(c, k)) alone = false;
  if (alone)
    if (const std::optional<RegularJet> regular = own->regular_jet(st)) {
      Reference r = geometry(taylor(regular->jet), surface.orientation());
      r.area_element *= std::abs(regular->jacobian);
      return r;
    }
  std::vector<Taylor> blends, charts;
  Taylor total;
  for (int k = 0; k < atlas.chart_count(); ++k) {
    if (!surface.chart_embedding(k)) continue;
    ChartJet<2> psi;
    if (k == c) {
      psi.value = st;
      psi.d.setIdentity();
      for (auto& h : psi.dd) h.setZero();
    } else {
      const std::optional<ChartJet<2>> moved = atlas.transition(c, k, st);
      if (!moved) continue;
      psi = *moved;
    }
    const Taylor p = taylor(psi);
    const Taylor b = pull_back(taylor(atlas.proto_blend(k, psi.value)), p);
    if (!(b.value(0) > 0)) continue;
    blends.push_back(b);
    charts.push_back(pull_back(taylor(surface.chart_embedding(k)->evaluate(psi.value)), p));
    accumulate(total, b);
  }
  EXPECT_FALSE(blends.empty());
  const Taylor inverse = reciprocal(total);
  Taylor E;
  for (std::size_t i = 0; i < blends.size(); ++i) {
    const Taylor weight = scale(inverse, blends[i]);  // B_k / Σ B
    accumulate(E, scale(weight, charts[i]));
  }
  return geometry(E, surface.orientation());
}

struct Agreement {
  double position = 0, normal = 0, curvature = 0, area = 0;  // largest relative differences
  int points = 0, regular = 0;
};

Agreement compare_with_reference(const ComponentEmbedding& e, int count) {
  const Embedding& surface = *e.surface;
  const ComponentMap& map = e.map;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Agreement a;
  double size = 0;
  for (int trial = 0; a.points < count && trial < 4 * count; ++trial) {
    const int t = static_cast<int>(random() % map.triangles.size());
    if (map.triangle_chart[t] < 0) continue;
    double u = unit(random), v = unit(random);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3d bary(1 - u - v, u, v);
    const SurfacePoint fast = e.evaluate(t, bary);
    const ChartPoint home = e.chart_point(t, bary);
    const Reference ref = reference_point(surface, home.chart, home.st);
    if (surface.chart_embedding(home.chart)->regular_jet(home.st)) ++a.regular;
    size = std::max(size, ref.position.norm());
    // Curvatures relative to the point's own scale (K to its square).
    const double bend = std::max(std::abs(ref.k1) + std::abs(ref.k2), 1e-3);
    a.position = std::max(a.position, (fast.position - ref.position).norm());
    a.normal = std::max(a.normal, (fast.normal - ref.normal).norm());
    for (double d : {(fast.gaussian - ref.gaussian) / bend, fast.mean - ref.mean, fast.k1 - ref.k1,
                     fast.k2 - ref.k2})
      a.curvature = std::max(a.curvature, std::abs(d) / bend);
    a.area = std::max(a.area, std::abs(fast.area_element - ref.area_element) / ref.area_element);
    // d1 is defined up to sign, and not at umbilics.
    if (ref.k1 - ref.k2 > 1e-3 * bend) EXPECT_GT(std::abs(fast.d1.dot(ref.d1)), 1 - 1e-9);
    EXPECT_NEAR(fast.d2.dot(fast.d1), 0.0, 1e-12);
    ++a.points;
  }
  a.position /= size;
  return a;
}

void expect_agreement(const char* name, const ComponentEmbedding& e, int count) {
  ASSERT_TRUE(e.surface) << e.failure;
  const Agreement a = compare_with_reference(e, count);
  std::printf(
      "[ figures  ] %s (%s, %d charts): %d points (%d in a regular corner chart), largest "
      "differences: position %.2e of the size, normal %.2e, curvature %.2e relative, area "
      "element %.2e\n",
      name, to_string(e.map.manifold).c_str(), e.map.charts, a.points, a.regular, a.position,
      a.normal, a.curvature, a.area);
  EXPECT_EQ(a.points, count);
  EXPECT_LT(a.position, 1e-13);
  EXPECT_LT(a.normal, 1e-13);
  EXPECT_LT(a.curvature, 1e-10);
  EXPECT_LT(a.area, 1e-13);
}

TEST(EvaluationReference, Sphere) {
  const MeshEmbedding m = testing::embed_with(testing::icosphere(3), EmbedMethod::spline);
  expect_agreement("icosphere(3)", m.components.at(0), 3000);
}

TEST(EvaluationReference, Torus) {
  const MeshEmbedding m =
      testing::embed_with(testing::torus_surface(3.0, 1.0, 64, 32).mesh, EmbedMethod::spline);
  ASSERT_EQ(m.components.at(0).map.manifold, ManifoldKind::torus);
  expect_agreement("torus 64x32", m.components.at(0), 3000);
}

TEST(EvaluationReference, CylinderRbf) {
  const MeshEmbedding m =
      testing::embed_with(testing::cylinder_surface(1.0, 1.0, 32, 8).mesh, EmbedMethod::rbf);
  ASSERT_EQ(m.components.at(0).map.manifold, ManifoldKind::cylinder);
  expect_agreement("cylinder 32x8 (rbf)", m.components.at(0), 2000);
}

TEST(EvaluationReference, DiskWithCornerCharts) {
  const testing::AnalyticSurface disk = testing::paraboloid_surface(0.5, 40);
  const MeshEmbedding m = testing::embed_with(disk.mesh, EmbedMethod::spline);
  const ComponentEmbedding& e = m.components.at(0);
  ASSERT_TRUE(e.surface) << e.failure;
  ASSERT_NE(dynamic_cast<const CorneredEmbedding*>(e.surface->chart_embedding(0)), nullptr);
  expect_agreement("paraboloid disk", e, 4000);
  // Points near the corners, where the corner charts carry the surface.
  const Agreement a = compare_with_reference(e, 4000);
  EXPECT_GT(a.regular, 20);
}

TEST(EvaluationReference, NTorusEight) {
  const std::string dir = testing::cgal_meshes_dir();
  ASSERT_FALSE(dir.empty()) << "tests/cgal_data.py could not extract CGAL's meshes";
  const MeshEmbedding m = testing::embed_with(read_mesh(dir + "/eight.off"), EmbedMethod::spline);
  ASSERT_EQ(m.components.at(0).map.manifold, ManifoldKind::n_torus);
  expect_agreement("eight.off", m.components.at(0), 2000);
}

TEST(EvaluationReference, PointsOutsideTheChartOrAChartOutOfRangeAreRefused) {
  const MeshEmbedding m =
      testing::embed_with(testing::torus_surface(3.0, 1.0, 24, 12).mesh, EmbedMethod::spline);
  const Embedding& surface = *m.components.at(0).surface;
  EXPECT_THROW(surface.jet(0, Eigen::Vector2d(1.25, 0.5)), InputError);
  EXPECT_THROW(surface.point(0, Eigen::Vector2d(0.5, -0.01)), InputError);
  EXPECT_THROW(surface.jet(9, Eigen::Vector2d(0.5, 0.5)), InputError);
  EXPECT_THROW(surface.jet(-1, Eigen::Vector2d(0.5, 0.5)), InputError);
  EXPECT_NO_THROW(surface.jet(0, Eigen::Vector2d(0.5, 0.5)));
}

}  // namespace
}  // namespace manifold_uv
