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
std::pair<int, double> locate(double x, double lo, double h, int n) {
  const double q = (x - lo) / h;
  const int i = std::clamp(static_cast<int>(std::floor(q)), 0, n - 1);
  return {i, q - i};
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

ChartJet<3> SplineEmbedding::evaluate(const Eigen::Vector2d& st) const {
  const auto [i, u] = locate(st.x(), lo_.x(), h_, n_);
  const auto [j, v] = locate(st.y(), lo_.y(), h_, n_);
  const Basis S = cubic_basis(u), T = cubic_basis(v);
  const int stride = n_ + 3;
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), fs = f, ft = f, fss = f, fst = f, ftt = f;
  for (int b = 0; b < 4; ++b) {
    Eigen::Vector3d row = Eigen::Vector3d::Zero(), row_d = row, row_dd = row;
    const Eigen::Vector3d* c = &control_[(j + b) * stride + i];
    for (int a = 0; a < 4; ++a) {
      row += S.b[a] * c[a];
      row_d += S.d[a] * c[a];
      row_dd += S.dd[a] * c[a];
    }
    f += T.b[b] * row;
    fs += T.b[b] * row_d;
    fss += T.b[b] * row_dd;
    ft += T.d[b] * row;
    fst += T.d[b] * row_d;
    ftt += T.dd[b] * row;
  }
  const double ih = 1.0 / h_;
  ChartJet<3> r;
  r.value = f;
  r.d.col(0) = fs * ih;
  r.d.col(1) = ft * ih;
  r.dd[0] = fss * (ih * ih);
  r.dd[1] = fst * (ih * ih);
  r.dd[2] = ftt * (ih * ih);
  return r;
}

namespace {

std::unique_ptr<SplineEmbedding> fit_once(const ChartSamples& samples, int intervals,
                                          double smoothness) {
  const std::size_t count = samples.st.size();
  if (count == 0 || samples.position.size() != count)
    throw InputError(
        "a spline chart embedding needs at least one sample and one position per sample, got " +
        std::to_string(count) + " samples and " + std::to_string(samples.position.size()) +
        " positions");
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (std::size_t i = 0; i < count; ++i) {
    if (!samples.st[i].allFinite() || !samples.position[i].allFinite())
      throw InputError("sample " + std::to_string(i) +
                       " of a spline chart embedding is not finite");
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

  // Normal equations AᵀA of the data term, in 7×7 bands per row: band[I][(dj+3)·7 + di+3].
  std::vector<std::array<double, 49>> band(N, std::array<double, 49>{});
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(N, 3);
  for (std::size_t k = 0; k < count; ++k) {
    const auto [i, u] = locate(samples.st[k].x(), origin.x(), h, n);
    const auto [j, v] = locate(samples.st[k].y(), origin.y(), h, n);
    const Basis S = cubic_basis(u), T = cubic_basis(v);
    double w[16];
    int index[16];
    for (int b = 0; b < 4; ++b)
      for (int a = 0; a < 4; ++a) {
        w[4 * b + a] = S.b[a] * T.b[b];
        index[4 * b + a] = (j + b) * stride + i + a;
      }
    for (int p = 0; p < 16; ++p) {
      rhs.row(index[p]) += w[p] * samples.position[k].transpose();
      for (int q = 0; q < 16; ++q)
        band[index[p]][(q / 4 - p / 4 + 3) * 7 + (q % 4 - p % 4 + 3)] += w[p] * w[q];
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
  // CHOLMOD's supernodal Cholesky: the 49-point stencil's fill makes a simplicial LDLᵀ
  // several times slower on charts of tens of thousands of vertices; the LDLᵀ remains for a
  // system that is numerically semi-definite (a chart of a few samples).
  Eigen::MatrixXd x;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholmod;
  cholmod.cholmod().print = 0;  // its warnings would go to stdout, into --json
  cholmod.compute(M);
  if (cholmod.info() == Eigen::Success) {
    x = cholmod.solve(rhs);
  } else {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(M);
    if (ldlt.info() != Eigen::Success)
      throw InputError("the spline fit of " + std::to_string(count) +
                       " samples has a singular system");
    x = ldlt.solve(rhs);
  }
  std::vector<Eigen::Vector3d> control(N);
  for (int I = 0; I < N; ++I) control[I] = x.row(I).transpose();
  return std::make_unique<SplineEmbedding>(origin, side, n, std::move(control));
}

int intervals_for(std::size_t count, double samples_per_cell) {
  return std::clamp(static_cast<int>(std::lround(std::sqrt(count / samples_per_cell))), 4, 160);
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

}  // namespace

std::unique_ptr<SplineEmbedding> fit_spline(const ChartSamples& samples,
                                            const SplineOptions& options) {
  const std::size_t count = samples.st.size();
  const int n =
      options.intervals > 0 ? options.intervals : intervals_for(count, options.samples_per_cell);
  if (options.corrections <= 0 || count == 0) return fit_once(samples, n, options.smoothness);
  // A coarse fit first, smooth enough to average out the map's vertex-scale jitter; then the
  // samples' parameters are corrected onto it and the fine fit repeated. Kept only when it
  // bends less than the plain fit: a strongly distorted chart can defeat the coarse fit.
  std::unique_ptr<SplineEmbedding> plain = fit_once(samples, n, options.smoothness);
  const int coarse = options.intervals > 0 ? std::max(4, n / 3)
                                           : intervals_for(count, options.coarse_samples_per_cell);
  std::unique_ptr<SplineEmbedding> fit = fit_once(samples, coarse, options.smoothness);
  ChartSamples corrected = samples;
  for (int pass = 0; pass < options.corrections; ++pass) {
    correct_parameters(*fit, samples, corrected, plain->side() / n);
    fit = fit_once(corrected, n, options.smoothness);
  }
  return bending(*fit) <= bending(*plain) ? std::move(fit) : std::move(plain);
}

}  // namespace manifold_uv
