#include "manifold_uv/embed/rbf_embedding.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

// φ(q) = d² log d with d = r/2 and q = r²: φ = (q/8) log(q/4).
double kernel(double q) { return q > 0 ? q / 8 * std::log(q / 4) : 0.0; }

void require_samples(const ChartSamples& samples) {
  if (samples.st.size() != samples.position.size())
    throw InputError("an RBF chart embedding needs one position per sample, got " +
                     std::to_string(samples.st.size()) + " samples and " +
                     std::to_string(samples.position.size()) + " positions");
  if (samples.st.size() < 3)
    throw InputError(
        "an RBF chart embedding needs at least 3 samples (the linear polynomial), got " +
        std::to_string(samples.st.size()));
  for (std::size_t i = 0; i < samples.st.size(); ++i)
    if (!samples.st[i].allFinite() || !samples.position[i].allFinite())
      throw InputError("sample " + std::to_string(i) + " of an RBF chart embedding is not finite");
}

// Rows (1, s, t) of the linear polynomial.
Eigen::MatrixXd polynomial_rows(const std::vector<Eigen::Vector2d>& st) {
  Eigen::MatrixXd P(st.size(), 3);
  for (std::size_t i = 0; i < st.size(); ++i) P.row(i) << 1.0, st[i].x(), st[i].y();
  return P;
}

void require_unisolvent(const Eigen::MatrixXd& P) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(P);
  const auto& s = svd.singularValues();
  if (!(s(2) > 1e-10 * s(0)))
    throw InputError(
        "the samples of an RBF chart embedding are collinear: the linear polynomial of eq. 54 is "
        "not determined");
}

std::unique_ptr<RbfEmbedding> make(const std::vector<Eigen::Vector2d>& centres,
                                   const Eigen::MatrixXd& x) {
  const std::size_t m = centres.size();
  std::vector<Eigen::Vector3d> weights(m);
  for (std::size_t i = 0; i < m; ++i) weights[i] = x.row(i).transpose();
  std::array<Eigen::Vector3d, 3> a;
  for (int k = 0; k < 3; ++k) a[k] = x.row(m + k).transpose();
  if (!x.allFinite())
    throw InputError("the RBF system of " + std::to_string(m) +
                     " centres is singular (coincident samples?)");
  return std::make_unique<RbfEmbedding>(centres, std::move(weights), a);
}

}  // namespace

RbfEmbedding::RbfEmbedding(std::vector<Eigen::Vector2d> centres,
                           std::vector<Eigen::Vector3d> weights,
                           std::array<Eigen::Vector3d, 3> polynomial)
    : centres_(std::move(centres)), weights_(std::move(weights)), polynomial_(polynomial) {
  if (centres_.size() != weights_.size())
    throw InputError("an RBF chart embedding needs one weight per centre");
}

ChartJet<3> RbfEmbedding::evaluate(const Eigen::Vector2d& st) const {
  ChartJet<3> r;
  r.value = polynomial_[0] + st.x() * polynomial_[1] + st.y() * polynomial_[2];
  r.d.col(0) = polynomial_[1];
  r.d.col(1) = polynomial_[2];
  for (auto& x : r.dd) x.setZero();
  for (std::size_t i = 0; i < centres_.size(); ++i) {
    const Eigen::Vector2d x = st - centres_[i];
    // At a centre the kernel's second derivatives diverge (log): the thin plate is only C¹
    // there, and a tiny floor keeps the figures finite.
    const double q = std::max(x.squaredNorm(), 1e-300);
    const double phi = kernel(q), phi_q = (std::log(q / 4) + 1) / 8, phi_qq = 1 / (8 * q);
    const Eigen::Vector3d& w = weights_[i];
    r.value += phi * w;
    r.d.col(0) += 2 * x.x() * phi_q * w;
    r.d.col(1) += 2 * x.y() * phi_q * w;
    r.dd[0] += (2 * phi_q + 4 * phi_qq * x.x() * x.x()) * w;
    r.dd[1] += (4 * phi_qq * x.x() * x.y()) * w;
    r.dd[2] += (2 * phi_q + 4 * phi_qq * x.y() * x.y()) * w;
  }
  return r;
}

std::unique_ptr<RbfEmbedding> fit_rbf_exact(const ChartSamples& samples) {
  require_samples(samples);
  const int n = static_cast<int>(samples.st.size());
  if (n > kRbfExactMaxCentres)
    throw InputError("rbf-exact solves a dense system per chart and accepts at most " +
                     std::to_string(kRbfExactMaxCentres) +
                     " vertices in a chart, this chart holds " + std::to_string(n) +
                     ": use --method rbf (the scalable variant) or spline");
  const Eigen::MatrixXd P = polynomial_rows(samples.st);
  require_unisolvent(P);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 3, n + 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < i; ++j)
      K(i, j) = K(j, i) = kernel((samples.st[i] - samples.st[j]).squaredNorm());
  K.block(0, n, n, 3) = P;
  K.block(n, 0, 3, n) = P.transpose();
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n + 3, 3);
  for (int i = 0; i < n; ++i) b.row(i) = samples.position[i].transpose();
  return make(samples.st, K.partialPivLu().solve(b));
}

std::unique_ptr<RbfEmbedding> fit_rbf_reduced(const ChartSamples& samples, int centres) {
  require_samples(samples);
  if (centres < 3)
    throw InputError("the reduced RBF needs at least 3 centres, got " + std::to_string(centres));
  const int n = static_cast<int>(samples.st.size());
  if (n <= centres) return fit_rbf_exact(samples);
  // Farthest-point sampling from the sample nearest the centroid; ties to the lower index.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : samples.st) mean += p;
  mean /= n;
  int first = 0;
  for (int i = 1; i < n; ++i)
    if ((samples.st[i] - mean).squaredNorm() < (samples.st[first] - mean).squaredNorm()) first = i;
  std::vector<double> gap(n, INFINITY);
  std::vector<int> chosen{first};
  for (int step = 1; step < centres; ++step) {
    const Eigen::Vector2d c = samples.st[chosen.back()];
    int far = 0;
    for (int i = 0; i < n; ++i) {
      gap[i] = std::min(gap[i], (samples.st[i] - c).squaredNorm());
      if (gap[i] > gap[far]) far = i;
    }
    chosen.push_back(far);
  }
  std::vector<Eigen::Vector2d> c(centres);
  for (int k = 0; k < centres; ++k) c[k] = samples.st[chosen[k]];
  const Eigen::MatrixXd Pc = polynomial_rows(c);
  require_unisolvent(Pc);
  // Least squares |B z − v|² over all samples, z = (w, a), subject to Pcᵀ w = 0 (KKT system).
  const int m = centres;
  Eigen::MatrixXd B(n, m + 3);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < m; ++k) B(i, k) = kernel((samples.st[i] - c[k]).squaredNorm());
    B(i, m) = 1.0;
    B(i, m + 1) = samples.st[i].x();
    B(i, m + 2) = samples.st[i].y();
  }
  Eigen::MatrixXd v(n, 3);
  for (int i = 0; i < n; ++i) v.row(i) = samples.position[i].transpose();
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(m + 6, m + 6);
  kkt.topLeftCorner(m + 3, m + 3).selfadjointView<Eigen::Lower>().rankUpdate(B.transpose());
  kkt.topLeftCorner(m + 3, m + 3) = kkt.topLeftCorner(m + 3, m + 3).selfadjointView<Eigen::Lower>();
  kkt.block(m + 3, 0, 3, m) = Pc.transpose();
  kkt.block(0, m + 3, m, 3) = Pc;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m + 6, 3);
  rhs.topRows(m + 3) = B.transpose() * v;
  const Eigen::MatrixXd z = kkt.partialPivLu().solve(rhs);
  return make(c, z.topRows(m + 3));
}

}  // namespace manifold_uv
