#include "manifold_uv/embed/embedding.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "jet_ops.h"
#include "manifold_uv/error.h"

namespace manifold_uv {

Embedding::Embedding(std::shared_ptr<const Atlas> atlas,
                     std::vector<std::unique_ptr<ChartEmbedding>> charts, int orientation)
    : atlas_(std::move(atlas)), charts_(std::move(charts)), orientation_(orientation) {
  const int n = atlas_->chart_count();
  if (static_cast<int>(charts_.size()) != n) {
    throw InputError("an embedding of the " + to_string(atlas_->kind()) + " atlas needs " +
                     std::to_string(n) + " chart embeddings, got " +
                     std::to_string(charts_.size()));
  }
  if (orientation_ != 1 && orientation_ != -1)
    throw InputError("the orientation of an embedding is +1 or -1, got " +
                     std::to_string(orientation_));
  neighbours_.resize(n);
  for (int c = 0; c < n; ++c)
    for (int k = 0; k < n; ++k)
      if (k == c || atlas_->adjacent(c, k)) neighbours_[c].push_back(k);
  const ManifoldKind kind = atlas_->kind();
  if (kind == ManifoldKind::plane || kind == ManifoldKind::cylinder ||
      kind == ManifoldKind::torus) {
    // Probe a 41 x 41 grid over [-1/2, 3/2]^2 (it covers the unit square and its neighbours);
    // each overlap piece is half a chart wide, so every offset shows up many times.
    translations_ = true;
    offsets_.assign(n, std::vector<std::vector<Eigen::Vector2d>>(n));
    for (int c = 0; c < n && translations_; ++c)
      for (int j = 0; j <= 40 && translations_; ++j)
        for (int i = 0; i <= 40 && translations_; ++i) {
          const Eigen::Vector2d st(-0.5 + i / 20.0, -0.5 + j / 20.0);
          if (!atlas_->in_chart(c, st)) continue;
          for (int k : neighbours_[c]) {
            if (k == c) continue;
            const auto psi = atlas_->transition(c, k, st);
            if (!psi) continue;
            const bool shift = (psi->d - Eigen::Matrix2d::Identity()).norm() < 1e-9 &&
                               psi->dd[0].norm() + psi->dd[1].norm() + psi->dd[2].norm() < 1e-9;
            if (!shift) {
              translations_ = false;
              break;
            }
            // Offsets are multiples of 1/2 in chart units: snap them so that they are exact.
            const Eigen::Vector2d offset = (2.0 * (psi->value - st)).array().round() / 2.0;
            if ((offset - (psi->value - st)).norm() > 1e-9) {
              translations_ = false;
              break;
            }
            auto& list = offsets_[c][k];
            if (std::find_if(list.begin(), list.end(), [&](const Eigen::Vector2d& o) {
                  return (o - offset).norm() < 1e-12;
                }) == list.end())
              list.push_back(offset);
          }
        }
    if (!translations_) offsets_.clear();
  }
}

std::optional<ChartJet<2>> Embedding::chart_transition(int c, int k, const Eigen::Vector2d& st,
                                                       const std::optional<ChartJet<3>>& X) const {
  if (translations_) {
    for (const Eigen::Vector2d& offset : offsets_[c][k]) {
      const Eigen::Vector2d moved = st + offset;
      if (!atlas_->in_chart(k, moved)) continue;
      ChartJet<2> psi;
      psi.value = moved;
      psi.d.setIdentity();
      for (auto& x : psi.dd) x.setZero();
      return psi;
    }
    return std::nullopt;
  }
  if (!X) return atlas_->transition(c, k, st);
  // ψ = α_k ∘ α_c⁻¹ as Atlas::transition composes it, with α_c⁻¹ evaluated once for all k.
  const std::optional<CanonicalJet> A = atlas_->canonical_to_chart(k, X->value);
  if (!A) return std::nullopt;
  ChartJet<2> psi;
  psi.value = A->value;
  psi.d = A->d * X->d;
  for (int m = 0; m < 3; ++m) {
    const Eigen::Vector3d Xa = X->d.col(detail::kPairs[m][0]), Xb = X->d.col(detail::kPairs[m][1]);
    for (int r = 0; r < 2; ++r) psi.dd[m](r) = Xa.dot(A->dd[r] * Xb) + A->d.row(r).dot(X->dd[m]);
  }
  return psi;
}

ChartJet<3> Embedding::jet(int c, const Eigen::Vector2d& st) const {
  atlas_->require_chart(c);
  if (!atlas_->in_chart(c, st)) {
    std::ostringstream m;
    m << "the point (" << st.x() << ", " << st.y() << ") is outside chart " << c << " of the "
      << to_string(atlas_->kind()) << " atlas";
    throw InputError(m.str());
  }
  ChartJet<1> sum = detail::zero_jet<1>();
  ChartJet<3> weighted = detail::zero_jet<3>();
  ChartJet<2> identity;
  identity.value = st;
  identity.d.setIdentity();
  for (auto& x : identity.dd) x.setZero();
  // The n-holed torus's atlas has exact transitions of its own; the others compose through
  // the canonical surface, from α_c⁻¹ computed once.
  std::optional<ChartJet<3>> X;
  if (!translations_ && atlas_->kind() != ManifoldKind::n_torus)
    X = atlas_->chart_to_canonical(c, st);
  for (int k : neighbours_[c]) {
    if (!charts_[k]) continue;
    std::optional<ChartJet<2>> psi;
    if (k == c)
      psi = identity;
    else
      psi = chart_transition(c, k, st, X);
    if (!psi) continue;
    const ChartJet<1> proto = atlas_->proto_blend(k, psi->value);
    // The proto-blend vanishes with its derivatives where it is 0: no contribution.
    if (!(proto.value(0) > 0.0)) continue;
    const ChartJet<1> b = detail::compose(proto, *psi);
    const ChartJet<3> e = detail::compose(charts_[k]->evaluate(psi->value), *psi);
    sum.value += b.value;
    sum.d += b.d;
    for (int m = 0; m < 3; ++m) sum.dd[m] += b.dd[m];
    detail::add_product(b, e, weighted);
  }
  if (!(sum.value(0) > 0.0)) {
    std::ostringstream m;
    m << "no fitted chart covers the point (" << st.x() << ", " << st.y() << ") of chart " << c;
    throw InputError(m.str());
  }
  return detail::divide(weighted, sum);
}

SurfacePoint Embedding::point(int c, const Eigen::Vector2d& st) const {
  // A chart that overlaps no other (the plane's) is the surface alone: where its (s, t) are
  // singular, its embedding's regular chart gives the normal and curvature.
  atlas_->require_chart(c);
  if (neighbours_[c].size() == 1 && charts_[c] && atlas_->in_chart(c, st))
    if (const std::optional<RegularJet> regular = charts_[c]->regular_jet(st)) {
      SurfacePoint p = surface_point(regular->jet, orientation_);
      p.area_element *= std::abs(regular->jacobian);
      return p;
    }
  return surface_point(jet(c, st), orientation_);
}

}  // namespace manifold_uv
