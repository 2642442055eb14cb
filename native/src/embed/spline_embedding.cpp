#include "manifold_uv/embed/spline_embedding.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>

#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

// Uniform cubic B-spline basis on one cell at local u, and its first two derivatives in u.
struct Basis {
  std::array<double, 4> b, d, dd;
};

Basis cubic_basis(double u) {
  const double w = 1.0 - u, u2 = u * u, u3 = u2 * u;
  Basis r;
  r.b = {w * w * w / 6, (3 * u3 - 6 * u2 + 4) / 6, (-3 * u3 + 3 * u2 + 3 * u + 1) / 6, u3 / 6};
  r.d = {-w * w / 2, (3 * u2 - 4 * u) / 2, (-3 * u2 + 2 * u + 1) / 2, u2 / 2};
  r.dd = {w, 3 * u - 2, 1 - 3 * u, u};
  return r;
}

// Cell index and local coordinate of x, border cells extended outwards.
template <typename Index>
std::pair<Index, double> locate(double x, double lo, double h, Index n) {
  const double q = (x - lo) / h;
  const double cell = std::clamp(std::floor(q), 0.0, static_cast<double>(n - 1));
  return {static_cast<Index>(cell), q - cell};
}

// A refinement level's cell (i, j), −3 ≤ i, j < intervals + 3 (cells beyond the square that
// its border control points reach).
std::int64_t level_cell_key(std::int64_t i, std::int64_t j, std::int64_t intervals) {
  return (j + 3) * (intervals + 6) + i + 3;
}

// Σ_ab S_a T_b c(a, b) and its derivatives in (u, v) for one lane of the coordinates: x and y
// together as a Vector2d (one SSE2 operation for both) or z alone as a double, each summed in
// the same order as a Vector3d would be; the two lanes keep within the 16 vector registers.
// out: value, ∂u, ∂v, ∂uu, ∂uv, ∂vv.
template <typename Lane>
Lane zero_lane() {
  return 0.0;
}
template <>
Eigen::Vector2d zero_lane() {
  return Eigen::Vector2d::Zero();
}

template <typename Lane, typename Control>
void patch_lane(const Basis& S, const Basis& T, const Control& c, Lane (&out)[6]) {
  const Lane zero = zero_lane<Lane>();
  Lane f = zero, fs = zero, ft = zero, fss = zero, fst = zero, ftt = zero;
  for (int b = 0; b < 4; ++b) {
    Lane row = zero, row_d = zero, row_dd = zero;
    for (int a = 0; a < 4; ++a) {
      const Lane p = c(a, b);
      row += S.b[a] * p;
      row_d += S.d[a] * p;
      row_dd += S.dd[a] * p;
    }
    f += T.b[b] * row;
    fs += T.b[b] * row_d;
    fss += T.b[b] * row_dd;
    ft += T.d[b] * row;
    fst += T.d[b] * row_d;
    ftt += T.dd[b] * row;
  }
  out[0] = f;
  out[1] = fs;
  out[2] = ft;
  out[3] = fss;
  out[4] = fst;
  out[5] = ftt;
}

// Adds Σ_ab S_a T_b c(a, b) and its derivatives (scaled by ih = 1/h) to r; c(a, b) is a
// control point (Vector3d).
template <typename Control>
void add_patch(const Basis& S, const Basis& T, double ih, const Control& c, ChartJet<3>& r) {
  Eigen::Vector2d xy[6];
  double z[6];
  patch_lane<Eigen::Vector2d>(
      S, T, [&](int a, int b) -> Eigen::Vector2d { return c(a, b).template head<2>(); }, xy);
  patch_lane<double>(
      S, T, [&](int a, int b) { return c(a, b)(2); }, z);
  const double ih2 = ih * ih;
  r.value.head<2>() += xy[0];
  r.value(2) += z[0];
  for (int k = 0; k < 2; ++k) {
    r.d.col(k).head<2>() += xy[1 + k] * ih;
    r.d(2, k) += z[1 + k] * ih;
  }
  for (int m = 0; m < 3; ++m) {
    r.dd[m].head<2>() += xy[3 + m] * ih2;
    r.dd[m](2) += z[3 + m] * ih2;
  }
}

// 1-d Gram matrices ∫ B_a^(k) B_b^(k) over the n cells of width h, k = 0, 1, 2, as
// (n+3) × 7 bands: G[k][a][b − a + 3].
std::array<std::vector<std::array<double, 7>>, 3> gram(int n, double h) {
  std::array<std::vector<std::array<double, 7>>, 3> G;
  for (auto& g : G) g.assign(n + 3, std::array<double, 7>{});
  // 4-point Gauss–Legendre on [0,1]: exact for the degree-6 products.
  const double x[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                       0.9305681557970263};
  const double w[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                       0.1739274225687269};
  const double scale[3] = {h, 1 / h, 1 / (h * h * h)};
  for (int cell = 0; cell < n; ++cell)
    for (int q = 0; q < 4; ++q) {
      const Basis B = cubic_basis(x[q]);
      const std::array<double, 4>* f[3] = {&B.b, &B.d, &B.dd};
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b)
            G[k][cell + a][b - a + 3] += w[q] * scale[k] * (*f[k])[a] * (*f[k])[b];
    }
  return G;
}

}  // namespace

SplineEmbedding::SplineEmbedding(Eigen::Vector2d lo, double side, int intervals,
                                 std::vector<Eigen::Vector3d> control)
    : lo_(lo), h_(side / intervals), n_(intervals), control_(std::move(control)) {
  if (intervals < 1 || !(side > 0) ||
      control_.size() != static_cast<std::size_t>((intervals + 3) * (intervals + 3)))
    throw InputError(
        "a spline chart embedding needs intervals >= 1, a positive side and (intervals+3)^2 "
        "control points");
}

void SplineEmbedding::add_level(
    std::int64_t intervals, const std::vector<std::pair<std::int64_t, Eigen::Vector3d>>& control) {
  if (intervals < n_ || intervals % n_ != 0 || intervals > (std::int64_t{1} << 30))
    throw InputError("a refinement level of a spline with " + std::to_string(n_) +
                     " intervals needs a multiple of them up to 2^30, got " +
                     std::to_string(intervals));
  const std::int64_t stride = intervals + 3;
  SplineLevel level;
  level.intervals = intervals;
  std::vector<std::int64_t> cells;
  for (const auto& [key, value] : control) {
    if (key < 0 || key >= stride * stride || !value.allFinite())
      throw InputError("control point " + std::to_string(key) + " of a refinement level of " +
                       std::to_string(intervals) + " intervals is outside its grid or not finite");
    const std::int64_t ci = key % stride, cj = key / stride;
    for (int b = 0; b < 4; ++b)
      for (int a = 0; a < 4; ++a) {
        cells.push_back(level_cell_key(ci - a, cj - b, intervals));
      }
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  std::array<Eigen::Vector3d, 16> zero;
  zero.fill(Eigen::Vector3d::Zero());
  level.patch.assign(cells.size(), zero);
  level.cell.reserve(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) level.cell.emplace(cells[k], static_cast<int>(k));
  for (const auto& [key, value] : control) {
    const std::int64_t ci = key % stride, cj = key / stride;
    for (int b = 0; b < 4; ++b)
      for (int a = 0; a < 4; ++a) {
        level.patch[level.cell.at(level_cell_key(ci - a, cj - b, intervals))][4 * b + a] += value;
      }
  }
  levels_.push_back(std::move(level));
}

void SplineEmbedding::prefetch(const Eigen::Vector2d& st) const {
  const int i = locate(st.x(), lo_.x(), h_, n_).first, j = locate(st.y(), lo_.y(), h_, n_).first;
  const int stride = n_ + 3;
  for (int b = 0; b < 4; ++b) {
    // A row of 4 control points spans 96 bytes: its first and last byte cover its cache lines.
    const char* row = reinterpret_cast<const char*>(&control_[(j + b) * stride + i]);
    __builtin_prefetch(row);
    __builtin_prefetch(row + 4 * sizeof(Eigen::Vector3d) - 1);
  }
}

ChartJet<3> SplineEmbedding::evaluate(const Eigen::Vector2d& st) const {
  ChartJet<3> r;
  r.value.setZero();
  r.d.setZero();
  for (auto& x : r.dd) x.setZero();
  {
    const auto [i, u] = locate(st.x(), lo_.x(), h_, n_);
    const auto [j, v] = locate(st.y(), lo_.y(), h_, n_);
    const int stride = n_ + 3;
    const Eigen::Vector3d* c = &control_[(j * stride + i)];
    add_patch(
        cubic_basis(u), cubic_basis(v), 1.0 / h_,
        [&](int a, int b) -> const Eigen::Vector3d& { return c[b * stride + a]; }, r);
  }
  const double side = h_ * n_;
  for (const SplineLevel& level : levels_) {
    const double h = side / static_cast<double>(level.intervals);
    // Not clamped: beyond the square a level continues as the spline whose control points
    // outside the grid are 0, so it vanishes (C²) within 3 cells instead of extrapolating.
    const double qx = (st.x() - lo_.x()) / h, qy = (st.y() - lo_.y()) / h;
    const double top = static_cast<double>(level.intervals) + 3;
    if (!(qx >= -3 && qy >= -3 && qx < top && qy < top)) continue;
    const std::int64_t i = static_cast<std::int64_t>(std::floor(qx)),
                       j = static_cast<std::int64_t>(std::floor(qy));
    const double u = qx - static_cast<double>(i), v = qy - static_cast<double>(j);
    const auto found = level.cell.find(level_cell_key(i, j, level.intervals));
    if (found == level.cell.end()) continue;
    const auto& patch = level.patch[found->second];
    add_patch(
        cubic_basis(u), cubic_basis(v), 1.0 / h,
        [&](int a, int b) -> const Eigen::Vector3d& { return patch[4 * b + a]; }, r);
  }
  return r;
}

namespace {

// The data term's weights (each sample's chart area over the mean; all 1 without areas) and the
// samples' local spacing in chart units (√area; the mean spacing without areas).
struct SampleDensity {
  std::vector<double> weight, spacing;
  double mean_area = 1;  // the area weight 1 stands for
  double typical = 1;    // the median spacing
};

void check_samples(const ChartSamples& samples) {
  const std::size_t count = samples.st.size();
  if (count == 0 || samples.position.size() != count ||
      (!samples.area.empty() && samples.area.size() != count))
    throw InputError(
        "a spline chart embedding needs at least one sample and one position (and, if given, one "
        "area) per sample, got " +
        std::to_string(count) + " samples, " + std::to_string(samples.position.size()) +
        " positions and " + std::to_string(samples.area.size()) + " areas");
  for (std::size_t i = 0; i < count; ++i) {
    if (!samples.st[i].allFinite() || !samples.position[i].allFinite())
      throw InputError("sample " + std::to_string(i) +
                       " of a spline chart embedding is not finite");
    if (!samples.area.empty() && !(samples.area[i] >= 0 && std::isfinite(samples.area[i])))
      throw InputError("the area of sample " + std::to_string(i) +
                       " of a spline chart embedding is not a finite number >= 0");
  }
  const std::size_t extra = samples.extra_st.size();
  if (samples.extra_position.size() != extra || samples.extra_area.size() != extra)
    throw InputError(
        "a spline chart embedding needs one position and one area per extra point, "
        "got " +
        std::to_string(extra) + " points, " + std::to_string(samples.extra_position.size()) +
        " positions and " + std::to_string(samples.extra_area.size()) + " areas");
  for (std::size_t i = 0; i < extra; ++i)
    if (!samples.extra_st[i].allFinite() || !samples.extra_position[i].allFinite() ||
        !(samples.extra_area[i] >= 0 && std::isfinite(samples.extra_area[i])))
      throw InputError("extra point " + std::to_string(i) +
                       " of a spline chart embedding is not finite or has a negative area");
  for (std::size_t t = 0; t < samples.triangles.size(); ++t)
    for (int k : samples.triangles[t])
      if (k < 0 || k >= static_cast<int>(count))
        throw InputError("triangle " + std::to_string(t) + " of a spline chart embedding has " +
                         "sample index " + std::to_string(k) + ", outside the " +
                         std::to_string(count) + " samples");
}

SampleDensity sample_density(const ChartSamples& samples, double side) {
  const std::size_t count = samples.st.size();
  SampleDensity d;
  if (samples.area.empty()) {
    d.weight.assign(count, 1.0);
    d.spacing.assign(count, side / std::sqrt(static_cast<double>(count)));
    d.mean_area = side * side / static_cast<double>(count);
    d.typical = d.spacing[0];
    return d;
  }
  // A sample none of whose triangles the chart holds whole (at the chart's border) has no
  // area: it takes its shortest edge's equilateral share, or failing that the median.
  std::vector<double> area = samples.area;
  std::vector<double> positive;
  for (double a : area)
    if (a > 0) positive.push_back(a);
  double median = 1.0;
  if (!positive.empty()) {
    std::nth_element(positive.begin(), positive.begin() + positive.size() / 2, positive.end());
    median = positive[positive.size() / 2];
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (area[i] > 0) continue;
    const double s = i < samples.spacing.size() ? samples.spacing[i] : INFINITY;
    area[i] = std::isfinite(s) && s > 0 ? 0.866 * s * s : median;
  }
  double mean = 0;
  for (double a : area) mean += a;
  mean /= static_cast<double>(count);
  d.mean_area = mean;
  d.weight.resize(count);
  d.spacing.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    d.weight[i] = area[i] / mean;
    d.spacing[i] = std::sqrt(area[i]);
  }
  std::vector<double> sorted = d.spacing;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  d.typical = sorted[sorted.size() / 2];
  return d;
}

struct Fit {
  std::unique_ptr<SplineEmbedding> spline;
  double lambda = 0;  // the thin-plate weight the solve used
};

// Solves the SPD system M x = rhs: CHOLMOD's supernodal Cholesky (the 49-point stencil's fill
// makes a simplicial LDLᵀ several times slower on charts of tens of thousands of vertices), the
// LDLᵀ for a system that is numerically semi-definite (a chart of a few samples).
Eigen::MatrixXd solve_normal_equations(const Eigen::SparseMatrix<double>& M,
                                       const Eigen::MatrixXd& rhs, std::size_t count) {
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholmod;
  cholmod.cholmod().print = 0;  // its warnings would go to stdout, into --json
  cholmod.compute(M);
  if (cholmod.info() == Eigen::Success) return cholmod.solve(rhs);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(M);
  if (ldlt.info() != Eigen::Success)
    throw InputError("the spline fit of " + std::to_string(count) +
                     " samples has a singular system");
  return ldlt.solve(rhs);
}

// A point the fit approximates besides the vertices: chart coordinates, the flat mesh's position
// there, weight.
struct Target {
  Eigen::Vector2d st;
  Eigen::Vector3d position;
  double weight;
};

// Points on a triangle's barycentric grid of m steps per side, corners left out (they are
// vertex samples), or its centroid for m = 1; the weight splits the triangle's area.
void triangle_targets(const ChartSamples& samples, const std::array<int, 3>& tri, int m,
                      double weight, std::vector<Target>& out) {
  const Eigen::Vector2d *s0 = &samples.st[tri[0]], *s1 = &samples.st[tri[1]],
                        *s2 = &samples.st[tri[2]];
  const Eigen::Vector3d *p0 = &samples.position[tri[0]], *p1 = &samples.position[tri[1]],
                        *p2 = &samples.position[tri[2]];
  if (m <= 1) {
    out.push_back({(*s0 + *s1 + *s2) / 3, (*p0 + *p1 + *p2) / 3, weight});
    return;
  }
  const int points = (m + 1) * (m + 2) / 2 - 3;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i + j <= m; ++i) {
      const int k = m - i - j;
      if (i == m || j == m || k == m) continue;
      const double a = double(i) / m, b = double(j) / m, c = double(k) / m;
      out.push_back({c * *s0 + a * *s1 + b * *s2, c * *p0 + a * *p1 + b * *p2, weight / points});
    }
}

// Triangles that span cells of size h and are `far` times the chart's median spacing: their
// points on a barycentric grid of about h, so that cells between distant vertices follow the
// flat mesh instead of the weak thin-plate term; and the points of triangles the chart holds in
// part (ChartSamples::extra_*). Triangles near the median spacing get none: the vertices
// already hold their cells, and flat points there only pull a coarse smooth mesh onto its
// facets.
std::vector<Target> large_triangle_targets(const ChartSamples& samples, double h,
                                           const SampleDensity& density, double far) {
  const double mean_area = density.mean_area, typical = density.typical;
  std::vector<Target> targets;
  for (const auto& tri : samples.triangles) {
    double longest = 0;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, (samples.st[tri[k]] - samples.st[tri[(k + 1) % 3]]).norm());
    const int m = std::min(64, static_cast<int>(std::ceil(longest / h)));
    if (m < 2 || longest <= far * typical) continue;
    const Eigen::Vector2d e1 = samples.st[tri[1]] - samples.st[tri[0]],
                          e2 = samples.st[tri[2]] - samples.st[tri[0]];
    triangle_targets(samples, tri, m, std::abs(e1.x() * e2.y() - e1.y() * e2.x()) / 2 / mean_area,
                     targets);
  }
  for (std::size_t i = 0; i < samples.extra_st.size(); ++i)
    targets.push_back(
        {samples.extra_st[i], samples.extra_position[i], samples.extra_area[i] / mean_area});
  return targets;
}

Fit fit_once(const ChartSamples& samples, const SampleDensity& density, int intervals,
             double smoothness, double far) {
  const std::vector<double>& weight = density.weight;
  const std::size_t count = samples.st.size();
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (std::size_t i = 0; i < count; ++i) {
    lo = lo.cwiseMin(samples.st[i]);
    hi = hi.cwiseMax(samples.st[i]);
  }
  double side = (hi - lo).maxCoeff();
  if (!(side > 0)) side = 1.0;
  side *= 1.0 + 1e-9;
  const Eigen::Vector2d origin = 0.5 * (lo + hi) - Eigen::Vector2d::Constant(side / 2);
  const int n = intervals;
  const int stride = n + 3, N = stride * stride;
  const double h = side / n;

  // Normal equations AᵀWA of the data term, in 7×7 bands per row: band[I][(dj+3)·7 + di+3].
  std::vector<std::array<double, 49>> band(N, std::array<double, 49>{});
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(N, 3);
  const std::vector<Target> extra = large_triangle_targets(samples, h, density, far);
  for (std::size_t k = 0; k < count + extra.size(); ++k) {
    const Eigen::Vector2d& st = k < count ? samples.st[k] : extra[k - count].st;
    const Eigen::Vector3d& position = k < count ? samples.position[k] : extra[k - count].position;
    const double wk = k < count ? weight[k] : extra[k - count].weight;
    const auto [i, u] = locate(st.x(), origin.x(), h, n);
    const auto [j, v] = locate(st.y(), origin.y(), h, n);
    const Basis S = cubic_basis(u), T = cubic_basis(v);
    double w[16];
    int index[16];
    for (int b = 0; b < 4; ++b)
      for (int a = 0; a < 4; ++a) {
        w[4 * b + a] = S.b[a] * T.b[b];
        index[4 * b + a] = (j + b) * stride + i + a;
      }
    for (int p = 0; p < 16; ++p) {
      rhs.row(index[p]) += wk * w[p] * position.transpose();
      for (int q = 0; q < 16; ++q)
        band[index[p]][(q / 4 - p / 4 + 3) * 7 + (q % 4 - p % 4 + 3)] += wk * w[p] * w[q];
    }
  }
  // Thin-plate energy: G2⊗G0 + 2 G1⊗G1 + G0⊗G2.
  const auto G = gram(n, h);
  double data_diag = 0, energy_diag = 0;
  for (int I = 0; I < N; ++I) {
    data_diag += band[I][24];
    const int i = I % stride, j = I / stride;
    energy_diag += G[2][i][3] * G[0][j][3] + 2 * G[1][i][3] * G[1][j][3] + G[0][i][3] * G[2][j][3];
  }
  const double lambda = smoothness * data_diag / energy_diag;
  const double ridge = 1e-12 * data_diag / N;  // keeps a chart of a few collinear samples solvable
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(N) * 49);
  for (int I = 0; I < N; ++I) {
    const int i = I % stride, j = I / stride;
    for (int dj = -3; dj <= 3; ++dj)
      for (int di = -3; di <= 3; ++di) {
        const int i2 = i + di, j2 = j + dj;
        if (i2 < 0 || j2 < 0 || i2 >= stride || j2 >= stride) continue;
        const double energy = G[2][i][di + 3] * G[0][j][dj + 3] +
                              2 * G[1][i][di + 3] * G[1][j][dj + 3] +
                              G[0][i][di + 3] * G[2][j][dj + 3];
        double value = band[I][(dj + 3) * 7 + di + 3] + lambda * energy;
        if (di == 0 && dj == 0) value += ridge;
        if (value != 0.0) triplets.emplace_back(I, j2 * stride + i2, value);
      }
  }
  Eigen::SparseMatrix<double> M(N, N);
  M.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::MatrixXd x = solve_normal_equations(M, rhs, count);
  std::vector<Eigen::Vector3d> control(N);
  for (int I = 0; I < N; ++I) control[I] = x.row(I).transpose();
  return {std::make_unique<SplineEmbedding>(origin, side, n, std::move(control)), lambda};
}

int intervals_for(std::size_t count, double samples_per_cell) {
  return std::clamp(static_cast<int>(std::lround(std::sqrt(count / samples_per_cell))), 4,
                    kMaxSplineIntervals);
}

// Parameter correction: each sample's (s, t) moves to its foot point on the current fit
// (Gauss–Newton on |E(st) − v|², three steps), at most one cell of the fine fit from the
// map's st.
void correct_parameters(const SplineEmbedding& fit, const ChartSamples& original,
                        ChartSamples& samples, double cell) {
  for (std::size_t i = 0; i < samples.st.size(); ++i) {
    Eigen::Vector2d st = samples.st[i];
    for (int step = 0; step < 3; ++step) {
      const ChartJet<3> E = fit.evaluate(st);
      const Eigen::Matrix2d normal = E.d.transpose() * E.d;
      if (!(normal.determinant() > 0)) break;
      st -= normal.ldlt().solve(E.d.transpose() * (E.value - original.position[i]));
    }
    const double limit = cell;
    const Eigen::Vector2d shift = st - original.st[i];
    if (shift.allFinite())
      samples.st[i] =
          original.st[i] + shift * std::min(1.0, limit / std::max(shift.norm(), 1e-300));
  }
}

// Thin-plate energy ∫ |E_ss|² + 2 |E_st|² + |E_tt|² over the square, 2×2 midpoints per cell.
double bending(const SplineEmbedding& fit) {
  const int m = 2 * fit.intervals();
  const double step = fit.side() / m;
  double sum = 0;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const ChartJet<3> E = fit.evaluate(fit.origin() + step * Eigen::Vector2d(i + 0.5, j + 0.5));
      sum += E.dd[0].squaredNorm() + 2 * E.dd[1].squaredNorm() + E.dd[2].squaredNorm();
    }
  return sum * step * step;
}

// A miss counts when the point is off the surface (along the normal) by more than
// `tolerance`, or anywhere by more than `slip_tolerance` from E(st): the parameter corrections
// slide the vertices along the surface on purpose, and refitting that slip would bring the
// map's jitter back.
bool off_surface(const SplineEmbedding& fit, const Eigen::Vector2d& st,
                 const Eigen::Vector3d& position, double tolerance, double slip_tolerance,
                 Eigen::Vector3d* residual) {
  const ChartJet<3> E = fit.evaluate(st);
  const Eigen::Vector3d r = position - E.value;
  const Eigen::Vector3d normal = E.d.col(0).cross(E.d.col(1));
  const double off = normal.norm() > 0 ? std::abs(r.dot(normal)) / normal.norm() : r.norm();
  if (residual) *residual = r;
  return off > tolerance || r.norm() > slip_tolerance;
}

// How far a flat triangle's centroid may lie off a smooth surface through its corners, beyond
// the tolerance: its sagitta, about edge²·κ/8, is at most a tenth of the longest edge while an
// edge turns the normal by less than 0.8 rad (a 24 × 12 torus's turns 0.52). So refinement
// answers a surface that strays from the mesh, not the facet-vs-smooth gap of a coarse
// smooth mesh (fitting that gap made such a torus ring).
double sagitta_allowance(const ChartSamples& samples, const std::array<int, 3>& tri,
                         double sagitta) {
  double longest = 0;
  for (int k = 0; k < 3; ++k)
    longest =
        std::max(longest, (samples.position[tri[k]] - samples.position[tri[(k + 1) % 3]]).norm());
  return sagitta * longest;
}

// Whether a vertex or a triangle centroid misses the fit (off_surface).
bool misses_somewhere(const SplineEmbedding& fit, const ChartSamples& samples, double tolerance,
                      double slip_tolerance, double sagitta) {
  for (std::size_t k = 0; k < samples.st.size(); ++k)
    if (off_surface(fit, samples.st[k], samples.position[k], tolerance, slip_tolerance, nullptr))
      return true;
  for (const auto& tri : samples.triangles) {
    const Eigen::Vector2d st = (samples.st[tri[0]] + samples.st[tri[1]] + samples.st[tri[2]]) / 3;
    const Eigen::Vector3d p =
        (samples.position[tri[0]] + samples.position[tri[1]] + samples.position[tri[2]]) / 3;
    const double allowance = sagitta_allowance(samples, tri, sagitta);
    if (off_surface(fit, st, p, tolerance + allowance, slip_tolerance + allowance, nullptr))
      return true;
  }
  return false;
}

// Per chart triangle, the fit's area over it: |E_s × E_t| averaged over the centroid and the
// edge midpoints, times the triangle's chart area.
std::vector<double> triangle_areas(const SplineEmbedding& fit, const ChartSamples& samples) {
  std::vector<double> area(samples.triangles.size());
  for (std::size_t t = 0; t < samples.triangles.size(); ++t) {
    const auto& tri = samples.triangles[t];
    const Eigen::Vector2d &s0 = samples.st[tri[0]], &s1 = samples.st[tri[1]],
                          &s2 = samples.st[tri[2]];
    const Eigen::Vector2d e1 = s1 - s0, e2 = s2 - s0;
    double sum = 0;
    for (const Eigen::Vector2d& st :
         {Eigen::Vector2d((s0 + s1 + s2) / 3), Eigen::Vector2d((s0 + s1) / 2),
          Eigen::Vector2d((s1 + s2) / 2), Eigen::Vector2d((s2 + s0) / 2)}) {
      const ChartJet<3> E = fit.evaluate(st);
      sum += E.d.col(0).cross(E.d.col(1)).norm();
    }
    area[t] = sum / 4 * std::abs(e1.x() * e2.y() - e1.y() * e2.x()) / 2;
  }
  return area;
}

// Whether a refinement level pleats the surface: over the triangles it changes, its area grows
// beyond both the area without it and the flat triangles' by more than kPleat. A smooth surface
// through a mesh's vertices is a few percent larger than the facets; fitting the map's
// vertex-scale jitter at a fine level folds it back and forth instead (pleats), which the
// distance from the mesh does not see but the area does.
bool pleats(const std::vector<double>& before, const std::vector<double>& after,
            const ChartSamples& samples) {
  constexpr double kPleat = 0.1;
  double area_before = 0, area_after = 0, flat = 0;
  for (std::size_t t = 0; t < before.size(); ++t) {
    if (before[t] == after[t]) continue;
    const auto& tri = samples.triangles[t];
    area_before += before[t];
    area_after += after[t];
    flat += 0.5 * (samples.position[tri[1]] - samples.position[tri[0]])
                      .cross(samples.position[tri[2]] - samples.position[tri[0]])
                      .norm();
  }
  return area_after > (1 + kPleat) * std::max(area_before, flat);
}

// Σ |E(st) − v|² over the vertices (weighted by their chart area) and the flat triangles'
// centroids: what a refinement level must lower.
double misfit(const SplineEmbedding& fit, const ChartSamples& samples,
              const SampleDensity& density) {
  double sum = 0;
  for (std::size_t k = 0; k < samples.st.size(); ++k)
    sum +=
        density.weight[k] * (fit.evaluate(samples.st[k]).value - samples.position[k]).squaredNorm();
  std::vector<Target> centroid;
  for (const auto& tri : samples.triangles) {
    centroid.clear();
    triangle_targets(samples, tri, 1, 1, centroid);
    sum += (fit.evaluate(centroid[0].st).value - centroid[0].position).squaredNorm();
  }
  return sum;
}

// Hierarchical refinement (Forsey–Bartels): level l halves the cell size of level l − 1 and
// fits the residuals by the same weighted least squares with the thin-plate term, over the
// control points of the cells (and their neighbours) where the surface misses a vertex or the
// centroid of a flat triangle (see `misses`); the other control points are held at
// 0, so the level vanishes away from them. Between the vertices the level fits the flat
// triangles (points of a barycentric grid at the level's cell size), so that it cannot leave
// the surface of the level above between bumps at the vertices. λ scales with h⁴ (data entries
// go as h², energy entries as h⁻²): every level smooths alike relative to its own cells. A
// triangle is refined while the cells are at least half its size (√(2·area)) and its longest
// side spans at most 64 of them, a vertex without triangles while the cells are at least half
// its spacing.
void refine(SplineEmbedding& fit, const ChartSamples& samples, const SampleDensity& density,
            double lambda0, double tolerance, double slip_tolerance, double sagitta,
            int max_levels) {
  constexpr int kMaxSpan = 2;
  // Levels fit the flat mesh, whose creases a weakly smoothed fit rings at (area grows).
  constexpr double kLevelSmoothing = 30;
  const std::size_t count = samples.st.size();
  const auto misses = [&](const Eigen::Vector2d& st, const Eigen::Vector3d& position,
                          Eigen::Vector3d* residual) {
    return off_surface(fit, st, position, tolerance, slip_tolerance, residual);
  };

  std::vector<Eigen::Vector3d> residual(count);
  std::vector<char> bad_sample(count, 0);
  for (std::size_t k = 0; k < count; ++k)
    bad_sample[k] = misses(samples.st[k], samples.position[k], &residual[k]);
  std::vector<char> in_triangle(count, 0);
  std::vector<double> longest(samples.triangles.size()), area(samples.triangles.size());
  for (std::size_t t = 0; t < samples.triangles.size(); ++t) {
    const auto& tri = samples.triangles[t];
    for (int k = 0; k < 3; ++k) {
      in_triangle[tri[k]] = 1;
      longest[t] = std::max(longest[t], (samples.st[tri[k]] - samples.st[tri[(k + 1) % 3]]).norm());
    }
    const Eigen::Vector2d e1 = samples.st[tri[1]] - samples.st[tri[0]],
                          e2 = samples.st[tri[2]] - samples.st[tri[0]];
    area[t] = std::abs(e1.x() * e2.y() - e1.y() * e2.x()) / 2 / density.mean_area;
  }
  const double h0 = fit.side() / fit.intervals();
  const Eigen::Vector2d origin = fit.origin();
  // 1-d Gram constants of the infinite uniform grid, offsets −3…3 (an interior row of a grid
  // of 7 cells), at unit spacing.
  const auto unit_gram = gram(7, 1.0);
  std::vector<Target> targets;
  for (int l = 1; l <= max_levels; ++l) {
    const std::int64_t n = static_cast<std::int64_t>(fit.intervals()) << l;
    if (n > (std::int64_t{1} << 30)) break;
    const double h = fit.side() / static_cast<double>(n);
    const std::int64_t stride = n + 3;
    std::vector<std::int64_t> marked;
    const auto mark = [&](const Eigen::Vector2d& st) {
      const auto [i, u] = locate(st.x(), origin.x(), h, n);
      const auto [j, v] = locate(st.y(), origin.y(), h, n);
      for (std::int64_t dj = -1; dj <= 1; ++dj)
        for (std::int64_t di = -1; di <= 1; ++di)
          if (i + di >= 0 && j + dj >= 0 && i + di < n && j + dj < n)
            marked.push_back((j + dj) * n + i + di);
    };
    for (std::size_t k = 0; k < count; ++k)
      if (!in_triangle[k] && bad_sample[k] && h >= density.spacing[k]) mark(samples.st[k]);
    std::vector<int> steps(samples.triangles.size(), 0);  // 0: not refined at this level
    for (std::size_t t = 0; t < samples.triangles.size(); ++t) {
      // Never finer than the data: a triangle wider than kMaxSpan cells is left to the levels
      // above (and to the base fit's flat points), where a finer level would only have the
      // flat facet to fit between its corners, and ring at its creases.
      const int m = std::max(1, static_cast<int>(std::ceil(longest[t] / h)));
      if (m > kMaxSpan) continue;
      const auto& tri = samples.triangles[t];
      bool bad = bad_sample[tri[0]] || bad_sample[tri[1]] || bad_sample[tri[2]];
      if (!bad) {
        targets.clear();
        triangle_targets(samples, tri, 1, 0, targets);
        const double allowance = sagitta_allowance(samples, tri, sagitta);
        bad = off_surface(fit, targets[0].st, targets[0].position, tolerance + allowance,
                          slip_tolerance + allowance, nullptr);
      }
      if (!bad) continue;
      steps[t] = m;
      targets.clear();
      triangle_targets(samples, tri, m, 0, targets);
      for (int k : tri) mark(samples.st[k]);
      for (const Target& q : targets) mark(q.st);
    }
    if (marked.empty()) break;
    std::sort(marked.begin(), marked.end());
    marked.erase(std::unique(marked.begin(), marked.end()), marked.end());
    std::vector<std::int64_t> controls;
    controls.reserve(marked.size() * 16);
    std::int64_t lo_i = n, lo_j = n, hi_i = 0, hi_j = 0;
    for (std::int64_t cell : marked) {
      const std::int64_t i = cell % n, j = cell / n;
      lo_i = std::min(lo_i, i), lo_j = std::min(lo_j, j);
      hi_i = std::max(hi_i, i + 3), hi_j = std::max(hi_j, j + 3);
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a) controls.push_back((j + b) * stride + i + a);
    }
    std::sort(controls.begin(), controls.end());
    controls.erase(std::unique(controls.begin(), controls.end()), controls.end());
    std::unordered_map<std::int64_t, int> unknown;
    unknown.reserve(controls.size());
    for (std::size_t I = 0; I < controls.size(); ++I)
      unknown.emplace(controls[I], static_cast<int>(I));
    const int N = static_cast<int>(controls.size());

    // Data: the vertices and the flat triangles' points that some active control point reaches.
    // Triangles not refined here still pin the level down with their centroids.
    targets.clear();
    for (std::size_t k = 0; k < count; ++k)
      targets.push_back({samples.st[k], samples.position[k], density.weight[k]});
    for (std::size_t t = 0; t < samples.triangles.size(); ++t)
      triangle_targets(samples, samples.triangles[t], std::max(1, steps[t]), area[t], targets);
    for (std::size_t i = 0; i < samples.extra_st.size(); ++i)
      targets.push_back({samples.extra_st[i], samples.extra_position[i],
                         samples.extra_area[i] / density.mean_area});
    // The data's normal equations accumulate in a band per unknown (offsets −3…3 on each
    // axis): with flat points a level has up to 16² entries for each of ~10⁶ targets, which
    // as triplets took 4 GB on a refined anchor.off. Entries sum in target order as
    // setFromTriplets summed them, so the solve is unchanged.
    std::vector<std::array<double, 49>> band(N);
    std::vector<std::array<int, 49>> column(N);
    for (auto& c : column) c.fill(-1);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(N, 3);
    double data_diag = 0;
    for (std::size_t q = 0; q < targets.size(); ++q) {
      const Target& target = targets[q];
      const auto [i, u] = locate(target.st.x(), origin.x(), h, n);
      const auto [j, v] = locate(target.st.y(), origin.y(), h, n);
      if (i + 3 < lo_i || j + 3 < lo_j || i > hi_i || j > hi_j) continue;
      const Basis S = cubic_basis(u), T = cubic_basis(v);
      double w[16];
      int index[16], offset[16];
      int m = 0;
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a) {
          const auto found = unknown.find((j + b) * stride + i + a);
          if (found == unknown.end()) continue;
          w[m] = S.b[a] * T.b[b];
          offset[m] = b * 7 + a;
          index[m++] = found->second;
        }
      if (m == 0) continue;
      const Eigen::Vector3d r =
          q < count ? residual[q]
                    : Eigen::Vector3d(target.position - fit.evaluate(target.st).value);
      for (int p = 0; p < m; ++p) {
        rhs.row(index[p]) += target.weight * w[p] * r.transpose();
        data_diag += target.weight * w[p] * w[p];
        for (int o = 0; o < m; ++o) {
          const int k = offset[o] - offset[p] + 24;
          band[index[p]][k] += target.weight * w[p] * w[o];
          column[index[p]][k] = index[o];
        }
      }
    }
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(static_cast<std::size_t>(N) * 98);
    for (int I = 0; I < N; ++I)
      for (int k = 0; k < 49; ++k)
        if (column[I][k] >= 0) triplets.emplace_back(I, column[I][k], band[I][k]);
    // A level is kept only if it lowers the data misfit without pleating the surface (see
    // `pleats`); otherwise it is solved again 10 and 100 times smoother, and refinement stops
    // when none of them is kept.
    const std::size_t data_triplets = triplets.size();
    const double scale[3] = {h, 1 / h, 1 / (h * h * h)};
    const double ridge = 1e-12 * data_diag / N;
    const std::vector<double> areas_before = triangle_areas(fit, samples);
    const double misfit_before = misfit(fit, samples, density);
    bool kept = false;
    for (double stiffer : {1.0, 10.0, 100.0}) {
      triplets.resize(data_triplets);
      const double lambda = stiffer * kLevelSmoothing * lambda0 * std::pow(h / h0, 4);
      for (int I = 0; I < N; ++I) {
        const std::int64_t i = controls[I] % stride, j = controls[I] / stride;
        for (int dj = -3; dj <= 3; ++dj)
          for (int di = -3; di <= 3; ++di) {
            if (i + di < 0 || i + di >= stride) continue;
            const auto found = unknown.find((j + dj) * stride + i + di);
            if (found == unknown.end()) continue;
            const auto g = [&](int k, int d) { return scale[k] * unit_gram[k][5][d + 3]; };
            double value =
                lambda * (g(2, di) * g(0, dj) + 2 * g(1, di) * g(1, dj) + g(0, di) * g(2, dj));
            if (di == 0 && dj == 0) value += ridge;
            triplets.emplace_back(I, found->second, value);
          }
      }
      Eigen::SparseMatrix<double> M(N, N);
      M.setFromTriplets(triplets.begin(), triplets.end());
      const Eigen::MatrixXd x = solve_normal_equations(M, rhs, targets.size());
      std::vector<std::pair<std::int64_t, Eigen::Vector3d>> level(N);
      for (int I = 0; I < N; ++I) level[I] = {controls[I], x.row(I).transpose()};
      SplineEmbedding candidate = fit;
      candidate.add_level(n, level);
      const std::vector<double> areas_after = triangle_areas(candidate, samples);
      const double misfit_after = misfit(candidate, samples, density);
      if (pleats(areas_before, areas_after, samples) || !(misfit_after < misfit_before)) continue;
      fit = std::move(candidate);
      kept = true;
      break;
    }
    if (!kept) break;
    for (std::size_t k = 0; k < count; ++k)
      bad_sample[k] = misses(samples.st[k], samples.position[k], &residual[k]);
  }
}

}  // namespace

int spline_intervals(std::size_t samples, double samples_per_cell) {
  return intervals_for(samples, samples_per_cell);
}

std::unique_ptr<SplineEmbedding> fit_spline(const ChartSamples& samples,
                                            const SplineOptions& options) {
  check_samples(samples);
  if (!(options.sagitta >= 0 && std::isfinite(options.sagitta)) || !(options.flat_far >= 0))
    throw InputError(
        "a spline chart embedding needs a finite sagitta >= 0 and flat_far >= 0 (infinity: no "
        "flat points), got " +
        std::to_string(options.sagitta) + " and " + std::to_string(options.flat_far));
  const std::size_t count = samples.st.size();
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  Eigen::Vector3d plo = Eigen::Vector3d::Constant(INFINITY), phi = -plo;
  for (std::size_t i = 0; i < count; ++i) {
    lo = lo.cwiseMin(samples.st[i]), hi = hi.cwiseMax(samples.st[i]);
    plo = plo.cwiseMin(samples.position[i]), phi = phi.cwiseMax(samples.position[i]);
  }
  const SampleDensity density = sample_density(samples, std::max((hi - lo).maxCoeff(), 1e-300));
  const int n =
      options.intervals > 0 ? options.intervals : intervals_for(count, options.samples_per_cell);
  Fit base = fit_once(samples, density, n, options.smoothness, options.flat_far);
  if (options.corrections > 0) {
    // A coarse fit first, smooth enough to average out the map's vertex-scale jitter; then the
    // samples' parameters are corrected onto it and the fine fit repeated. Kept only when it
    // bends less than the plain fit: a strongly distorted chart can defeat the coarse fit.
    const int coarse = options.intervals > 0
                           ? std::max(4, n / 3)
                           : intervals_for(count, options.coarse_samples_per_cell);
    Fit fit = fit_once(samples, density, coarse, options.smoothness, options.flat_far);
    ChartSamples corrected = samples;
    for (int pass = 0; pass < options.corrections; ++pass) {
      correct_parameters(*fit.spline, samples, corrected, base.spline->side() / n);
      fit = fit_once(corrected, density, n, options.smoothness, options.flat_far);
    }
    // Refinement levels fit the vertices at the map's (s, t): on top of the corrected fit they
    // would refit the slip, whose vertex-scale noise folds the surface, so a chart that needs
    // them keeps the plain fit.
    const double length =
        options.reference_length > 0 ? options.reference_length : (phi - plo).norm();
    const bool refines = options.tolerance > 0 && options.levels > 0 &&
                         misses_somewhere(*fit.spline, samples, options.tolerance * length,
                                          options.slip_tolerance * length, options.sagitta);
    if (!refines && bending(*fit.spline) <= bending(*base.spline)) base = std::move(fit);
  }
  const double length =
      options.reference_length > 0 ? options.reference_length : (phi - plo).norm();
  if (options.tolerance > 0 && options.levels > 0)
    refine(*base.spline, samples, density, base.lambda, options.tolerance * length,
           options.slip_tolerance * length, options.sagitta, options.levels);
  return std::move(base.spline);
}

}  // namespace manifold_uv
