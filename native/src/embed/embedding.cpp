#include "manifold_uv/embed/embedding.h"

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
                     std::to_string(n) + " chart embeddings, got " + std::to_string(charts_.size()));
  }
  if (orientation_ != 1 && orientation_ != -1)
    throw InputError("the orientation of an embedding is +1 or -1, got " + std::to_string(orientation_));
  neighbours_.resize(n);
  for (int c = 0; c < n; ++c)
    for (int k = 0; k < n; ++k)
      if (k == c || atlas_->adjacent(c, k)) neighbours_[c].push_back(k);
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
  for (int k : neighbours_[c]) {
    if (!charts_[k]) continue;
    std::optional<ChartJet<2>> psi;
    if (k == c)
      psi = identity;
    else
      psi = atlas_->transition(c, k, st);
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
  return surface_point(jet(c, st), orientation_);
}

}  // namespace manifold_uv
