#include "manifold_uv/atlas/fundamental_polygon.h"

#include <cmath>
#include <sstream>

#include "manifold_uv/error.h"

namespace manifold_uv {

namespace {
constexpr double kPi = 3.14159265358979323846;
// Each pairing step lowers the distance to the centre by a fixed group-dependent amount, so
// this bound is only reached for points closer to the unit circle than double precision
// resolves.
constexpr int kMaxReductionSteps = 100000;
}  // namespace

FundamentalPolygon::FundamentalPolygon(int genus) : genus_(genus) {
  if (genus < 2) {
    std::ostringstream out;
    out << "the n-holed torus needs genus n >= 2, got " << genus;
    throw InputError(out.str());
  }
  const int count = edge_count();
  omega_ = 2.0 * kPi / count;
  // Right triangle (centre, edge midpoint, corner) with angles π/4n at the centre and at the
  // corner (half the interior angle 2π/4n): cosh(inradius) = cot(π/4n), cosh ρ = cot²(π/4n).
  const double cot = 1.0 / std::tan(kPi / count);
  const double inradius_h = std::acosh(cot);
  gamma_ = std::tanh(inradius_h / 2.0);
  big_omega_ = std::tanh(std::acosh(cot * cot) / 2.0);
  h_ = (1.0 + gamma_ * gamma_) / (2.0 * gamma_);
  r_ = std::sqrt(h_ * h_ - 1.0);
  // g_i = S(e^{iiω}) T(tanh(2·inradius/2)) S(e^{i(π − p(i)ω)}): turn edge p(i) to angle π,
  // translate along the real axis by twice the inradius (edge π lands on edge 0), turn to i.
  const Lft across = Lft::translation(std::tanh(inradius_h));
  for (int i = 0; i < count; ++i) circle_centres_.push_back(std::polar(h_, i * omega_));
  pairings_.reserve(count);
  for (int i = 0; i < count; ++i) {
    pairings_.push_back(Lft::rotation(i * omega_) * across *
                        Lft::rotation(kPi - partner(i) * omega_));
  }
}

Complex FundamentalPolygon::edge_circle_centre(int edge) const { return circle_centres_[edge]; }

Complex FundamentalPolygon::edge_midpoint(int edge) const {
  return std::polar(gamma_, edge * omega_);
}

Complex FundamentalPolygon::corner(int i) const {
  return std::polar(big_omega_, (i + 0.5) * omega_);
}

double FundamentalPolygon::interior_angle(int i) const {
  const Complex v = corner(i);
  const Complex n0 = v - edge_circle_centre(i);
  const Complex n1 = v - edge_circle_centre((i + 1) % edge_count());
  // The interior lies outside both circles: the angle between the arcs is π minus the angle
  // between their normals at the corner.
  return kPi - std::abs(std::arg(n1 / n0));
}

std::vector<int> FundamentalPolygon::corner_cycle() const {
  const int count = edge_count();
  std::vector<int> cycle{0};
  for (int step = 1; step < count; ++step) {
    const int i = cycle.back();
    const int next_edge = (i + 1) % count;
    // Corner i starts edge i+1; the pairing of edge p(i+1) maps edge i+1 onto p(i+1).
    const Complex image = pairing(partner(next_edge))(corner(i));
    int best = 0;
    for (int j = 1; j < count; ++j) {
      if (std::abs(corner(j) - image) < std::abs(corner(best) - image)) best = j;
    }
    cycle.push_back(best);
  }
  return cycle;
}

bool FundamentalPolygon::contains(Complex z, double tolerance) const {
  if (!(std::norm(z) < 1.0)) return false;
  for (int i = 0; i < edge_count(); ++i) {
    if (std::norm(z - circle_centres_[i]) < r_ * r_ * (1.0 - tolerance)) return false;
  }
  return true;
}

Lft FundamentalPolygon::reduction(Complex z) const {
  if (!std::isfinite(z.real()) || !std::isfinite(z.imag()) || !(std::norm(z) < 1.0)) {
    std::ostringstream out;
    out << "point (" << z.real() << ", " << z.imag()
        << ") is not inside the Poincaré disk (|z| < 1 expected)";
    throw InputError(out.str());
  }
  Lft g;
  // The inscribed disk needs no test of the edges.
  if (std::norm(z) <= gamma_ * gamma_) return g;
  const double limit = r_ * r_ * (1.0 - 1e-12);
  for (int step = 0; step < kMaxReductionSteps; ++step) {
    const Complex w = g(z);
    int worst = -1;
    double worst_norm = limit;
    for (int i = 0; i < edge_count(); ++i) {
      const double q = std::norm(w - circle_centres_[i]);
      if (q < worst_norm) {
        worst_norm = q;
        worst = i;
      }
    }
    if (worst < 0) return g;
    // w lies in the neighbour across edge `worst`; g_worst⁻¹ = g_partner brings it back.
    g = pairing(partner(worst)) * g;
  }
  std::ostringstream out;
  out << "point (" << z.real() << ", " << z.imag()
      << ") is too close to the unit circle to find its representative in the polygon";
  throw InputError(out.str());
}

Lft FundamentalPolygon::group_element(const Lft& g) const {
  // The polygon is the Dirichlet domain of its centre: the only deck transformation taking 0
  // into it is the identity, so the reduction of g(0) is g⁻¹ exactly.
  return reduction(g(0.0)).inverse().normalized();
}

double FundamentalPolygon::area() const { return 4.0 * kPi * (genus_ - 1); }

}  // namespace manifold_uv
