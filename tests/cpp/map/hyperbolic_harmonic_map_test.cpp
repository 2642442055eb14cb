#include "manifold_uv/map/hyperbolic_harmonic_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "generated_meshes.h"
#include "manifold_uv/atlas/fundamental_polygon.h"
#include "manifold_uv/error.h"
#include "manifold_uv/map/n_torus_map.h"

namespace manifold_uv {
namespace {

using testing::triangle_list;

// The lifted edges of a generated genus-2 surface's n-torus map (its corner lifts), with unit
// weights, and the map's canonical points as a start.
struct Problem {
  std::vector<LiftedEdge> edges;
  std::vector<Complex> start;
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::array<Lft, 2>> corner_lift;  // corner 0 -> corners 1, 2
};

Problem genus2_problem() {
  const PolygonMesh m = testing::subdivided_slab(2, 1);
  Problem pr;
  pr.triangles = triangle_list(m);
  const NTorusMap map = n_torus_map(m.positions, pr.triangles);
  pr.start.assign(map.vertex.begin(), map.vertex.begin() + m.vertex_count());
  pr.corner_lift = map.corner_lift;
  for (std::size_t t = 0; t < pr.triangles.size(); ++t) {
    const Lft l[3] = {Lft{}, pr.corner_lift[t][0], pr.corner_lift[t][1]};
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3, a = pr.triangles[t][k], b = pr.triangles[t][j];
      if (a < b) pr.edges.push_back({a, b, (l[k].inverse() * l[j]).normalized(), 1.0});
    }
  }
  return pr;
}

// Σ_e w sinh d · (unit direction to the neighbour) at each vertex, seen from the vertex moved
// to the origin: zero at the minimiser (the balance that makes it an embedding).
double largest_imbalance(const std::vector<LiftedEdge>& edges, const std::vector<Complex>& p) {
  std::vector<Complex> force(p.size(), Complex(0.0));
  auto pull = [&](int a, Complex q) {  // q the neighbour's copy
    const Lft m{1.0, -p[a], -std::conj(p[a]), 1.0};
    const Complex u = m(q);
    const double d = 2 * std::atanh(std::abs(u));
    force[a] += std::sinh(d) * u / std::abs(u);
  };
  for (const LiftedEdge& e : edges) {
    pull(e.a, e.lift(p[e.b]));
    pull(e.b, e.lift.inverse()(p[e.a]));
  }
  double worst = 0;
  for (const Complex& f : force) worst = std::max(worst, std::abs(f));
  return worst;
}

TEST(HyperbolicHarmonicMap, ReachesTheBalancedUniqueMinimum) {
  const Problem pr = genus2_problem();
  // Two starts: the map's points (already relaxed) each moved by its own isometry of size up to
  // 0.3, in two patterns.
  auto pushed = [&](double turn) {
    std::vector<Complex> q = pr.start;
    for (std::size_t v = 0; v < q.size(); ++v) {
      const Complex shift = 0.3 * std::polar(1.0, turn * v) * std::fmod(0.618 * v, 1.0);
      q[v] = Lft{1.0, shift, std::conj(shift), 1.0}(q[v]);
    }
    return q;
  };
  std::vector<Complex> a = pushed(2.399), b = pushed(1.1);
  const double imbalance_start = largest_imbalance(pr.edges, a);
  const HyperbolicHarmonicReport ra = hyperbolic_harmonic_map(pr.edges, a);
  EXPECT_TRUE(ra.converged);
  EXPECT_LT(ra.energy, ra.energy_start);
  EXPECT_LT(ra.iterations, 30);
  const double imbalance = largest_imbalance(pr.edges, a);
  EXPECT_LT(imbalance, 1e-6 * imbalance_start);
  // The minimum is unique: the other start comes to the same points.
  const HyperbolicHarmonicReport rb = hyperbolic_harmonic_map(pr.edges, b);
  EXPECT_TRUE(rb.converged);
  double gap = 0;
  for (std::size_t v = 0; v < a.size(); ++v) gap = std::max(gap, hyperbolic_distance(a[v], b[v]));
  EXPECT_LT(gap, 1e-7);
  EXPECT_NEAR(rb.energy, ra.energy, 1e-10 * ra.energy);
  // At the minimum every triangle is positive in the universal cover, and the triangles tile
  // the surface once (Gauss–Bonnet: areas sum to 4π(n − 1)).
  int flipped = 0;
  double area = 0;
  for (std::size_t t = 0; t < pr.triangles.size(); ++t) {
    const auto& v = pr.triangles[t];
    const Complex c0 = a[v[0]], c1 = pr.corner_lift[t][0](a[v[1]]),
                  c2 = pr.corner_lift[t][1](a[v[2]]);
    flipped += !(klein_signed_area2(c0, c1, c2) > 0);
    area += hyperbolic_triangle_area(c0, c1, c2);
  }
  EXPECT_EQ(flipped, 0);
  EXPECT_NEAR(area, 4 * M_PI, 1e-9 * 4 * M_PI);
}

TEST(HyperbolicHarmonicMap, IsEquivariant) {
  // Moving every point by an isometry M and conjugating the lifts by M moves the minimiser
  // by M.
  const Problem pr = genus2_problem();
  const Lft M = (Lft::rotation(0.7) * Lft::translation(0.4)).normalized();
  std::vector<LiftedEdge> moved = pr.edges;
  for (LiftedEdge& e : moved) e.lift = (M * e.lift * M.inverse()).normalized();
  std::vector<Complex> a = pr.start, b = pr.start;
  for (Complex& z : b) z = M(z);
  hyperbolic_harmonic_map(pr.edges, a);
  hyperbolic_harmonic_map(moved, b);
  for (std::size_t v = 0; v < a.size(); ++v) ASSERT_LT(hyperbolic_distance(M(a[v]), b[v]), 1e-7);
}

TEST(HyperbolicHarmonicMap, KeepsPointsInTheDomainWithTheSameMinimiser) {
  // With the polygon's reduction every point ends in the central polygon, each moved by a deck
  // transformation from the plain minimiser, and the returned lifts (conjugated by the moves)
  // give the same energy. A start pushed far out (every point a full tile or more away) comes
  // back in.
  const Problem pr = genus2_problem();
  const FundamentalPolygon polygon(2);
  HyperbolicHarmonicOptions options;
  options.reduce = [&polygon](Complex z) { return polygon.reduction(z); };
  const Lft far = (polygon.pairing(0) * polygon.pairing(1)).normalized();
  std::vector<Complex> plain = pr.start, reduced = pr.start;
  for (Complex& z : reduced) z = far(z);
  std::vector<LiftedEdge> far_edges = pr.edges;
  for (LiftedEdge& e : far_edges) e.lift = (far * e.lift * far.inverse()).normalized();
  const HyperbolicHarmonicReport rp = hyperbolic_harmonic_map(pr.edges, plain);
  const HyperbolicHarmonicReport rr = hyperbolic_harmonic_map(far_edges, reduced, options);
  EXPECT_TRUE(rr.converged);
  EXPECT_GE(rr.moves, static_cast<int>(reduced.size()));
  EXPECT_NEAR(rr.energy, rp.energy, 1e-9 * rp.energy);
  ASSERT_EQ(rr.moved.size(), reduced.size());
  for (std::size_t v = 0; v < reduced.size(); ++v) {
    ASSERT_TRUE(polygon.contains(reduced[v], 1e-9)) << v;
    // moved ∘ far takes the plain minimiser's point to the reduced one.
    ASSERT_LT(hyperbolic_distance((rr.moved[v] * far)(plain[v]), reduced[v]), 1e-7) << v;
  }
  EXPECT_NEAR(hyperbolic_harmonic_energy(rr.edges, reduced), rp.energy, 1e-9 * rp.energy);
  EXPECT_LT(largest_imbalance(rr.edges, reduced), 1e-6);
}

TEST(HyperbolicHarmonicMap, SnapsALiftToItsGroupElement) {
  const FundamentalPolygon polygon(3);
  const auto reduce = [&polygon](Complex z) { return polygon.reduction(z); };
  const Lft g = (polygon.pairing(0) * polygon.pairing(5) * polygon.pairing(2)).normalized();
  // Entries off by 1e-9 relative: snapped back to g's own entries (up to the sign of SU(1,1)).
  Lft noisy = g;
  noisy.a *= 1 + 1e-9;
  noisy.b += 1e-9 * std::abs(g.b);
  const Lft s = snap_lift(noisy.normalized(), reduce);
  const double sign = std::real(s.a / g.a) > 0 ? 1 : -1;
  for (const auto& [x, y] : {std::pair{s.a, g.a}, {s.b, g.b}, {s.c, g.c}, {s.d, g.d}})
    EXPECT_LT(std::abs(x - sign * y), 1e-12 * std::abs(g.a));
  // Not a group element (g(0) halfway between two tile centres): returned as given.
  const Lft off = (g * Lft::translation(0.3)).normalized();
  const Lft kept = snap_lift(off, reduce);
  EXPECT_EQ(kept.a, off.a);
  EXPECT_EQ(kept.b, off.b);
  // Not finite: returned as given, not reduced.
  Lft broken = g;
  broken.a = Complex(std::nan(""), 0);
  EXPECT_TRUE(std::isnan(snap_lift(broken, reduce).a.real()));
}

TEST(HyperbolicHarmonicMap, RefusesBadEdgesAndStarts) {
  std::vector<Complex> p{0.0, 0.1, Complex(0, 0.1)};
  auto refuses = [&](std::vector<LiftedEdge> edges, std::vector<Complex> start) {
    EXPECT_THROW(hyperbolic_harmonic_map(edges, start), InputError);
  };
  refuses({{0, 3, Lft{}, 1.0}}, p);   // vertex out of range
  refuses({{-1, 1, Lft{}, 1.0}}, p);  // negative index
  refuses({{1, 1, Lft{}, 1.0}}, p);   // an edge from a vertex to itself
  refuses({{0, 1, Lft{}, 0.0}}, p);   // weight not positive
  refuses({{0, 1, Lft{}, std::nan("")}}, p);
  refuses({{0, 1, Lft{}, 1.0}}, {0.0, 1.0, 0.2});  // a start on the unit circle
  refuses({{0, 1, Lft{}, 1.0}}, {0.0, Complex(std::nan(""), 0), 0.2});  // a start not finite
  // A lift whose product overflowed (couplingdown's cut, before the refined harmonic map).
  Lft overflowed;
  overflowed.b = Complex(INFINITY, 0);
  refuses({{0, 1, overflowed, 1.0}}, p);
  try {
    std::vector<Complex> q = p;
    hyperbolic_harmonic_map({{0, 1, Lft{}, 1.0}, {1, 2, overflowed, 1.0}}, q);
    ADD_FAILURE() << "a non-finite lift was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("edge 1 (vertices 1 and 2)"), std::string::npos)
        << e.what();
  }
  try {
    std::vector<Complex> q = p;
    hyperbolic_harmonic_map({{0, 1, Lft{}, 1.0}, {0, 7, Lft{}, 1.0}}, q);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("edge 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace manifold_uv
