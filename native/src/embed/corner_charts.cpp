#include "manifold_uv/embed/corner_charts.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <complex>

#include "jet_ops.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

using Complex = std::complex<double>;

// e^(−ikπ/2), exactly: turns corner k's quarter-plane of the square onto the first quadrant.
Complex corner_turn(int k) {
  static const Complex turn[4] = {{1, 0}, {0, -1}, {-1, 0}, {0, 1}};
  return turn[k];
}

Eigen::Vector2d real_pair(Complex c) { return {c.real(), c.imag()}; }

// The corner chart's weight b(ρ), ρ = |w − corner|²: 1 inside ρ0, 0 outside ρ1, between
// 1 − S((ρ − ρ0)/(ρ1 − ρ0)) with the quintic S = 10x³ − 15x⁴ + 6x⁵ (C² at both ends).
ChartJet<1> corner_weight(const Eigen::Vector2d& offset, double rho0, double rho1) {
  ChartJet<1> b = detail::zero_jet<1>();
  const double rho = offset.squaredNorm();
  if (rho <= rho0) {
    b.value(0) = 1;
    return b;
  }
  if (rho >= rho1) return b;
  const double span = rho1 - rho0, x = (rho - rho0) / span;
  const double S = x * x * x * (10 - 15 * x + 6 * x * x);
  const double S1 = 30 * x * x * (1 - x) * (1 - x) / span;
  const double S2 = 60 * x * (1 - x) * (1 - 2 * x) / (span * span);
  // ρ_s = 2 Δs, ρ_t = 2 Δt, ρ_ss = ρ_tt = 2, ρ_st = 0.
  const Eigen::Vector2d g = 2 * offset;
  b.value(0) = 1 - S;
  b.d(0, 0) = -S1 * g.x();
  b.d(0, 1) = -S1 * g.y();
  b.dd[0](0) = -S2 * g.x() * g.x() - 2 * S1;
  b.dd[1](0) = -S2 * g.x() * g.y();
  b.dd[2](0) = -S2 * g.y() * g.y() - 2 * S1;
  return b;
}

// The corner fit's coordinates (Re z, 2 Im z): the corner's samples fill a half-disk in z,
// which then fills the spline's square instead of half of it (a linear map: still regular).
ChartJet<2> fit_coordinate(int k, double p, const Eigen::Vector2d& st) {
  ChartJet<2> z = corner_coordinate(k, p, st);
  z.value.y() *= 2;
  z.d.row(1) *= 2;
  for (auto& x : z.dd) x.y() *= 2;
  return z;
}

}  // namespace

Eigen::Vector2d square_corner(int k) {
  if (k < 0 || k > 3)
    throw InputError("the square has corners 0 to 3, got corner " + std::to_string(k));
  static const Eigen::Vector2d corner[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  return corner[k];
}

ChartJet<2> corner_coordinate(int corner, double power, const Eigen::Vector2d& st) {
  if (!(power > 0))
    throw InputError("a corner chart's power must be positive, got " + std::to_string(power));
  const Eigen::Vector2d c = square_corner(corner);
  const Complex r = corner_turn(corner);
  const Complex zeta = r * Complex(st.x() - c.x(), st.y() - c.y());
  // f = ζ^p, f' = p ζ^(p−1), f'' = p (p − 1) ζ^(p−2), and their limits at ζ = 0.
  Complex f, f1, f2;
  if (std::abs(zeta) > 0) {
    f = power == 2 ? zeta * zeta : std::pow(zeta, power);
    f1 = power == 2 ? 2.0 * zeta : power * std::pow(zeta, power - 1);
    f2 = power == 2 ? Complex(2) : power * (power - 1) * std::pow(zeta, power - 2);
  } else {
    f = 0;
    f1 = power > 1 ? 0.0 : (power == 1 ? 1.0 : INFINITY);
    f2 = power > 2 ? 0.0 : (power == 2 ? 2.0 : (power == 1 ? 0.0 : INFINITY));
  }
  // ∂ζ/∂s = r, ∂ζ/∂t = i r; z is holomorphic in ζ, so ∂²z/∂a∂b = f'' ζ_a ζ_b.
  const Complex zs = r, zt = Complex(0, 1) * r;
  ChartJet<2> out;
  out.value = real_pair(f);
  out.d.col(0) = real_pair(f1 * zs);
  out.d.col(1) = real_pair(f1 * zt);
  out.dd[0] = real_pair(f2 * zs * zs);
  out.dd[1] = real_pair(f2 * zs * zt);
  out.dd[2] = real_pair(f2 * zt * zt);
  return out;
}

std::array<double, 4> corner_powers(const ComponentMap& map,
                                    const std::vector<Eigen::Vector3d>& positions) {
  if (map.corner_st.size() != map.triangles.size() ||
      map.triangle_chart.size() != map.triangles.size())
    throw InputError("the component map has " + std::to_string(map.triangles.size()) +
                     " triangles but " + std::to_string(map.corner_st.size()) +
                     " corner coordinates and " + std::to_string(map.triangle_chart.size()) +
                     " triangle charts");
  std::array<double, 4> angle{};
  for (std::size_t t = 0; t < map.triangles.size(); ++t) {
    if (map.triangle_chart[t] != 0) continue;
    const auto& tri = map.triangles[t];
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 4; ++c) {
        if ((map.corner_st[t][k] - square_corner(c)).norm() > 1e-9) continue;
        for (int q = 0; q < 3; ++q)
          if (tri[q] < 0 || tri[q] >= static_cast<int>(positions.size()))
            throw InputError("triangle " + std::to_string(t) + " has vertex " +
                             std::to_string(tri[q]) + ", outside the " +
                             std::to_string(positions.size()) + " positions");
        const Eigen::Vector3d e1 = positions[tri[(k + 1) % 3]] - positions[tri[k]];
        const Eigen::Vector3d e2 = positions[tri[(k + 2) % 3]] - positions[tri[k]];
        angle[c] += std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      }
  }
  std::array<double, 4> power;
  // Clamped like square_boundary.h's exponents (π/2)/α to [1/4, 2], whose powers these are.
  for (int c = 0; c < 4; ++c)
    power[c] = angle[c] > 0 ? std::clamp(angle[c] / (M_PI / 2), 0.5, 4.0) : 1.0;
  return power;
}

CorneredEmbedding::CorneredEmbedding(std::unique_ptr<ChartEmbedding> square,
                                     std::array<std::unique_ptr<ChartEmbedding>, 4> corner,
                                     std::array<double, 4> power, CornerChartOptions options)
    : square_(std::move(square)), corner_(std::move(corner)), power_(power), options_(options) {
  if (!square_) throw InputError("a cornered embedding needs the square chart's embedding");
  if (!(options_.inner_radius > 0 && options_.inner_radius < options_.outer_radius &&
        options_.outer_radius <= 0.5))
    throw InputError(
        "corner charts need 0 < inner_radius < outer_radius <= 1/2 (so that no two overlap), "
        "got " +
        std::to_string(options_.inner_radius) + " and " + std::to_string(options_.outer_radius));
  for (int k = 0; k < 4; ++k)
    if (corner_[k] && !(power_[k] > 0))
      throw InputError("corner chart " + std::to_string(k) + " has power " +
                       std::to_string(power_[k]) + ", expected a positive one");
}

ChartJet<3> CorneredEmbedding::evaluate(const Eigen::Vector2d& st) const {
  const double rho0 = options_.inner_radius * options_.inner_radius;
  const double rho1 = options_.outer_radius * options_.outer_radius;
  for (int k = 0; k < 4; ++k) {
    if (!corner_[k]) continue;
    const Eigen::Vector2d offset = st - square_corner(k);
    if (offset.squaredNorm() >= rho1) continue;
    const ChartJet<2> z = fit_coordinate(k, power_[k], st);
    const ChartJet<3> e = detail::compose(corner_[k]->evaluate(z.value), z);
    const ChartJet<1> b = corner_weight(offset, rho0, rho1);
    if (b.value(0) == 1) return e;
    ChartJet<1> rest = b;
    rest.value(0) = 1 - b.value(0);
    rest.d = -b.d;
    for (auto& x : rest.dd) x = -x;
    ChartJet<3> sum = detail::zero_jet<3>();
    detail::add_product(b, e, sum);
    detail::add_product(rest, square_->evaluate(st), sum);
    return sum;
  }
  return square_->evaluate(st);
}

std::optional<RegularJet> CorneredEmbedding::regular_jet(const Eigen::Vector2d& st) const {
  const double rho0 = options_.inner_radius * options_.inner_radius;
  for (int k = 0; k < 4; ++k) {
    if (!corner_[k] || (st - square_corner(k)).squaredNorm() > rho0) continue;
    const ChartJet<2> z = fit_coordinate(k, power_[k], st);
    return RegularJet{corner_[k]->evaluate(z.value), z.d.determinant()};
  }
  return std::nullopt;
}

std::unique_ptr<ChartEmbedding> fit_corner_charts(std::unique_ptr<ChartEmbedding> square,
                                                  const ChartSamples& samples,
                                                  const std::array<double, 4>& power,
                                                  const SplineOptions& spline,
                                                  const CornerChartOptions& options) {
  if (samples.position.size() != samples.st.size() ||
      (!samples.spacing.empty() && samples.spacing.size() != samples.st.size()))
    throw InputError("corner charts need one position (and spacing) per sample, got " +
                     std::to_string(samples.st.size()) + " samples, " +
                     std::to_string(samples.position.size()) + " positions and " +
                     std::to_string(samples.spacing.size()) + " spacings");
  std::array<std::unique_ptr<ChartEmbedding>, 4> corner;
  bool any = false;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const Eigen::Vector3d& x : samples.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double diagonal = samples.position.empty() ? 1.0 : (hi - lo).norm();
  for (int k = 0; k < 4; ++k) {
    if (!(power[k] >= 1 + options.min_power_gap)) continue;
    ChartSamples local;
    for (std::size_t i = 0; i < samples.st.size(); ++i) {
      if ((samples.st[i] - square_corner(k)).norm() >= options.fit_radius) continue;
      const ChartJet<2> z = fit_coordinate(k, power[k], samples.st[i]);
      local.st.push_back(z.value);
      local.position.push_back(samples.position[i]);
      // A short step scales by at most the larger of the coordinate Jacobian's singular values.
      if (!samples.spacing.empty()) local.spacing.push_back(samples.spacing[i] * z.d.norm());
    }
    if (static_cast<int>(local.st.size()) < options.min_samples) continue;
    std::unique_ptr<SplineEmbedding> fit = fit_spline(local, spline);
    // Both fits place the ring's samples; where they disagree (an uneven map, whose parameter
    // corrections slip differently in w and in z) the blend would mix two parameterizations
    // into pleats, and the square's fit alone is the safer surface.
    double gap = 0;
    for (std::size_t i = 0; i < samples.st.size(); ++i) {
      const double r = (samples.st[i] - square_corner(k)).norm();
      if (r < options.inner_radius || r >= options.outer_radius) continue;
      const Eigen::Vector3d a =
          fit->evaluate(fit_coordinate(k, power[k], samples.st[i]).value).value;
      gap = std::max(gap, (a - square->evaluate(samples.st[i]).value).norm());
    }
    if (gap > options.max_ring_gap * diagonal) continue;
    corner[k] = std::move(fit);
    any = true;
  }
  if (!any) return square;
  return std::make_unique<CorneredEmbedding>(std::move(square), std::move(corner), power, options);
}

}  // namespace manifold_uv
