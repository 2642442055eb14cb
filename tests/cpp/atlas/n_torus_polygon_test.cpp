// The regular hyperbolic 4n-gon and its side pairings (§4.5), n = 2…8.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "manifold_uv/atlas/fundamental_polygon.h"
#include "manifold_uv/error.h"
#include "n_torus_test_support.h"

namespace manifold_uv {
namespace {

constexpr double kPi = 3.14159265358979323846;

class PolygonTest : public ::testing::TestWithParam<int> {
 protected:
  FundamentalPolygon polygon{GetParam()};
};

// Points on edge i's arc, from corner i−1 (u = 0) to corner i (u = 1), by the hyperbolic
// geodesic through the two corners (Klein chord).
Complex on_edge(const FundamentalPolygon& polygon, int edge, double u) {
  const int n = polygon.edge_count();
  const Complex a = poincare_to_klein(polygon.corner((edge + n - 1) % n));
  const Complex b = poincare_to_klein(polygon.corner(edge));
  return klein_to_poincare((1.0 - u) * a + u * b);
}

TEST(PolygonGeometry, CornerRadiiMatchTheNotes) {
  EXPECT_NEAR(FundamentalPolygon(2).circumradius(), 0.8409, 5e-5);
  EXPECT_NEAR(FundamentalPolygon(3).circumradius(), 0.9306, 5e-5);
  EXPECT_NEAR(FundamentalPolygon(4).circumradius(), 0.9612, 5e-5);
}

TEST(PolygonGeometry, RejectsGenusBelowTwo) {
  EXPECT_THROW(FundamentalPolygon(1), InputError);
  EXPECT_THROW(FundamentalPolygon(0), InputError);
  EXPECT_THROW(FundamentalPolygon(-3), InputError);
}

TEST_P(PolygonTest, EdgesAreOrthogonalArcsThroughTheCorners) {
  const double h = polygon.edge_circle_distance(), r = polygon.edge_circle_radius();
  EXPECT_NEAR(h * h, r * r + 1.0, 1e-12);  // orthogonal to the unit circle
  for (int i = 0; i < polygon.edge_count(); ++i) {
    const int prev = (i + polygon.edge_count() - 1) % polygon.edge_count();
    EXPECT_NEAR(std::abs(polygon.corner(i) - polygon.edge_circle_centre(i)), r, 1e-12);
    EXPECT_NEAR(std::abs(polygon.corner(prev) - polygon.edge_circle_centre(i)), r, 1e-12);
    EXPECT_NEAR(std::abs(polygon.edge_midpoint(i) - polygon.edge_circle_centre(i)), r, 1e-12);
    // The geodesic between the corners is this arc.
    for (double u : {0.1, 0.37, 0.5, 0.9}) {
      EXPECT_NEAR(std::abs(on_edge(polygon, i, u) - polygon.edge_circle_centre(i)), r, 1e-12);
    }
  }
}

TEST_P(PolygonTest, AnglesSumToTwoPiAndAreaIsGaussBonnet) {
  double sum = 0.0;
  for (int i = 0; i < polygon.edge_count(); ++i) sum += polygon.interior_angle(i);
  EXPECT_NEAR(sum, 2.0 * kPi, 1e-10);
  // Gauss–Bonnet for a geodesic polygon: area = (N − 2)π − Σ angles.
  EXPECT_NEAR((polygon.edge_count() - 2) * kPi - sum, 4.0 * kPi * (GetParam() - 1), 1e-10);
  EXPECT_NEAR(polygon.area(), 4.0 * kPi * (GetParam() - 1), 1e-12);
  // Monte Carlo area of the hyperbolic metric 4 / (1 − |z|²)² over the box [−Ω, Ω]². The
  // density peaks near the corners, so sample in the polar coordinates where it is flat:
  // hyperbolic radius ρ, area element sinh ρ dρ dθ.
  const double rho_max = 2.0 * std::atanh(polygon.circumradius());
  std::mt19937_64 rng(42 + GetParam());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int samples = n_torus_testing::kSamples;
  double total = 0.0, total2 = 0.0;
  const double box = 2.0 * kPi * (std::cosh(rho_max) - 1.0);  // hyperbolic disk of radius ρ
  for (int k = 0; k < samples; ++k) {
    // Uniform in hyperbolic area: cosh ρ uniform in [1, cosh ρ_max].
    const double rho = std::acosh(1.0 + u(rng) * (std::cosh(rho_max) - 1.0));
    const Complex z = std::polar(std::tanh(rho / 2.0), 2.0 * kPi * u(rng));
    const double hit = polygon.contains(z, 0.0) ? 1.0 : 0.0;
    total += hit;
    total2 += hit * hit;
  }
  const double mean = total / samples;
  const double sigma = std::sqrt((total2 / samples - mean * mean) / samples);
  EXPECT_NEAR(mean * box, polygon.area(), 5.0 * sigma * box);
}

TEST_P(PolygonTest, PairingsAreIsometriesOfTheDisk) {
  std::mt19937_64 rng(3 + GetParam());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < n_torus_testing::kSamples; ++k) {
    // Pairs of points within hyperbolic distance 6 of the centre.
    auto point = [&] { return std::polar(std::tanh(3.0 * u(rng)), 2.0 * kPi * u(rng)); };
    const Complex z = point(), w = point();
    const Lft& g = polygon.pairing(k % polygon.edge_count());
    ASSERT_LT(std::abs(g(z)), 1.0);
    const double d = hyperbolic_distance(z, w);
    ASSERT_NEAR(hyperbolic_distance(g(z), g(w)), d, 1e-8 * (1.0 + d));
  }
}

TEST_P(PolygonTest, PairingMapsThePartnerEdgeOntoTheEdgeReversed) {
  const int n = polygon.edge_count();
  const double r = polygon.edge_circle_radius();
  for (int i = 0; i < n; ++i) {
    const int p = polygon.partner(i);
    ASSERT_NE(p, i);
    ASSERT_EQ(polygon.partner(p), i);
    const Lft& g = polygon.pairing(i);
    // Start of edge p onto the end of edge i, end of p onto the start of i.
    EXPECT_NEAR(std::abs(g(polygon.corner((p + n - 1) % n)) - polygon.corner(i)), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(g(polygon.corner(p)) - polygon.corner((i + n - 1) % n)), 0.0, 1e-12);
    for (int k = 0; k <= 200; ++k) {
      const double t = k / 200.0;
      const Complex image = g(on_edge(polygon, p, t));
      EXPECT_NEAR(std::abs(image - polygon.edge_circle_centre(i)), r, 1e-12);
      // Isometric along the edge, reversed: distances to the corners swap.
      EXPECT_NEAR(std::abs(image - on_edge(polygon, i, 1.0 - t)), 0.0, 1e-10);
    }
    // The polygon goes to its neighbour across edge i: the centre lands beyond edge i.
    const Complex centre = g(0.0);
    EXPECT_LT(std::abs(centre - polygon.edge_circle_centre(i)), r);
    EXPECT_NEAR(std::arg(centre / polygon.edge_midpoint(i)), 0.0, 1e-12);
    // g_i⁻¹ = g_partner(i).
    const Lft id = polygon.pairing(p) * g;
    for (Complex z : {Complex(0.1, 0.2), Complex(-0.5, 0.3), Complex(0.0, -0.7)}) {
      EXPECT_NEAR(std::abs(id(z) - z), 0.0, 1e-12);
    }
  }
}

TEST_P(PolygonTest, LeavingThroughAnEdgeReentersThroughItsPartner) {
  const int n = polygon.edge_count();
  std::mt19937_64 rng(5 + GetParam());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < n_torus_testing::kSamples; ++k) {
    const int a = k % n, b = polygon.partner(a);
    // y just inside edge b; g_a(y) lies just outside edge a, in the neighbour across a.
    const Complex on_b = on_edge(polygon, b, 0.05 + 0.9 * u(rng));
    const Complex y = on_b * (1.0 - 1e-3 * u(rng) - 1e-9);
    const Complex z = polygon.pairing(a)(y);
    ASSERT_FALSE(polygon.contains(z, 0.0));
    ASSERT_LT(std::abs(z - polygon.edge_circle_centre(a)), polygon.edge_circle_radius());
    const Lft back = polygon.reduction(z);
    ASSERT_NEAR(std::abs(back(z) - y), 0.0, 1e-11);
  }
}

TEST_P(PolygonTest, CornersFormOneCycleUnderThePairings) {
  const int n = polygon.edge_count();
  const std::vector<int> cycle = polygon.corner_cycle();
  ASSERT_EQ(int(cycle.size()), n);
  std::vector<int> sorted = cycle;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i) EXPECT_EQ(sorted[i], i);
  // The combinatorial rule of the notes: corner i is followed by corner p(i + 1), and the
  // cycle closes.
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(cycle[(k + 1) % n], polygon.partner((cycle[k] + 1) % n));
  }
  if (GetParam() == 2) EXPECT_EQ(cycle, (std::vector<int>{0, 3, 6, 5, 4, 7, 2, 1}));
  // The angles around the glued vertex fill 2π exactly once.
  double around = 0.0;
  for (int c : cycle) around += polygon.interior_angle(c);
  EXPECT_NEAR(around, 2.0 * kPi, 1e-10);
}

TEST_P(PolygonTest, ReductionFindsTheRepresentative) {
  std::mt19937_64 rng(11 + GetParam());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto inside = n_torus_testing::polygon_samples(polygon, n_torus_testing::kSamples / 10, 2);
  for (const Complex& y : inside) {
    // A random word of up to 4 pairings moves y into another copy of the polygon; each
    // letter moves it farther out (a backtracking word would only measure the rounding of
    // its cancelling factors).
    Lft g;
    const int length = int(5 * u(rng));
    for (int l = 0; l < length; ++l) {
      const Lft next = polygon.pairing(int(u(rng) * polygon.edge_count())) * g;
      if (std::abs(next(y)) > std::abs(g(y))) g = next;
    }
    const Complex z = g(y);
    const Lft back = polygon.reduction(z);
    const Complex rep = back(z);
    // A word reaching z has condition ~ 4 / (1 − |z|²) (the conformal factor), and the
    // error of going out and back grows with its square: far copies lose digits.
    const double resolution = 1e-14 / std::pow(1.0 - std::norm(z), 2);
    ASSERT_TRUE(polygon.contains(rep, 1e-9));
    ASSERT_NEAR(hyperbolic_distance(back(0.0), rep), hyperbolic_distance(0.0, z), resolution);
    // An interior point has exactly one representative: y itself.
    ASSERT_NEAR(std::abs(rep - y), 0.0, resolution);
  }
}

TEST_P(PolygonTest, ReductionRejectsPointsOffTheDisk) {
  EXPECT_THROW(polygon.reduction(Complex(1.0, 0.0)), InputError);
  EXPECT_THROW(polygon.reduction(Complex(0.8, 0.8)), InputError);
  EXPECT_THROW(polygon.reduction(Complex(std::nan(""), 0.0)), InputError);
  EXPECT_THROW(polygon.reduction(Complex(0.0, INFINITY)), InputError);
}

TEST_P(PolygonTest, GroupElementRebuildsAProductThatRanFarOut) {
  // u runs up to 6 letters out (each moving the centre farther, until its entries pass 1e4,
  // within group_element's reach), then comes back by u⁻¹ and ends on a short word s: the
  // plain product keeps eps·|u|² of round-off, the rebuilt one is s.
  std::mt19937_64 rng(29 + GetParam());
  std::uniform_int_distribution<int> letter(0, polygon.edge_count() - 1);
  double plain_worst = 0, rebuilt_worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<int> out;
    Lft u;
    while (out.size() < 6 && std::abs(u.a) < 1e4) {
      const int l = letter(rng);
      const Lft next = u * polygon.pairing(l);
      if (std::abs(next(0.0)) > std::abs(u(0.0))) u = next, out.push_back(l);
    }
    const int s0 = letter(rng), s1 = letter(rng);
    const Lft s = polygon.pairing(s0) * polygon.pairing(s1);
    Lft plain = u;
    for (auto l = out.rbegin(); l != out.rend(); ++l)
      plain = plain * polygon.pairing(polygon.partner(*l));
    plain = plain * polygon.pairing(s0) * polygon.pairing(s1);
    const Lft rebuilt = polygon.group_element(plain);
    const Complex z(0.3, -0.2);
    plain_worst = std::max(plain_worst, std::abs(plain(z) - s(z)));
    rebuilt_worst = std::max(rebuilt_worst, std::abs(rebuilt(z) - s(z)));
    ASSERT_LT(std::abs(rebuilt(z) - s(z)), 1e-12) << "trial " << trial;
    ASSERT_LT(std::abs(rebuilt(0.9 * polygon.corner(1)) - s(0.9 * polygon.corner(1))), 1e-12);
  }
  std::printf("genus %d: out-and-back words, error plain %.2e, rebuilt %.2e\n", GetParam(),
              plain_worst, rebuilt_worst);
  // The identity stays the identity; a map that takes the centre off the disk is refused.
  EXPECT_LT(std::abs(polygon.group_element(Lft{})(Complex(0.4, 0.1)) - Complex(0.4, 0.1)), 1e-15);
  EXPECT_THROW(polygon.group_element(Lft{1.0, 2.0, 0.0, 1.0}), InputError);
}

INSTANTIATE_TEST_SUITE_P(Genus, PolygonTest, ::testing::Range(2, 9));

}  // namespace
}  // namespace manifold_uv
