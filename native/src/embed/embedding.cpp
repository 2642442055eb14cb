#include "manifold_uv/embed/embedding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "jet_ops.h"
#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

// The translation shortcut keeps the charts holding a point on the stack: atlases of up to
// this many charts (the torus has 9).
constexpr int kMaxShares = 16;

}  // namespace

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
    translations_ = n <= kMaxShares;
    for (int c = 0; c < n; ++c)
      translations_ = translations_ && atlas_->chart_shape(c) == ChartShape::square;
    std::vector<std::vector<std::vector<Eigen::Vector2d>>> offsets(
        n, std::vector<std::vector<Eigen::Vector2d>>(n));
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
            auto& list = offsets[c][k];
            if (std::find_if(list.begin(), list.end(), [&](const Eigen::Vector2d& o) {
                  return (o - offset).norm() < 1e-12;
                }) == list.end())
              list.push_back(offset);
          }
        }
    if (translations_) {
      // A shift joins a quarter's list when it takes some point of the (slightly widened)
      // quarter into the unit square; the point itself is still tested.
      const double margin = 1e-9;
      const auto reaches = [&](double lo, double offset) {
        return lo + offset <= 1.0 + margin && lo + 0.5 + offset >= -margin;
      };
      shifts_.assign(4 * static_cast<std::size_t>(n), {});
      for (int c = 0; c < n; ++c)
        for (int q = 0; q < 4; ++q) {
          const double s0 = 0.5 * (q & 1), t0 = 0.5 * (q >> 1);
          for (int k : neighbours_[c]) {
            if (k == c) shifts_[4 * c + q].push_back({c, Eigen::Vector2d::Zero()});
            for (const Eigen::Vector2d& offset : offsets[c][k])
              if (reaches(s0, offset.x()) && reaches(t0, offset.y()))
                shifts_[4 * c + q].push_back({k, offset});
          }
        }
    }
  }
}

std::optional<ChartJet<2>> Embedding::chart_transition(int c, int k, const Eigen::Vector2d& st,
                                                       const std::optional<ChartJet<3>>& X) const {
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
  return translations_ ? translated_jet(c, st) : composed_jet(c, st);
}

namespace {

void throw_uncovered(int c, const Eigen::Vector2d& st) {
  std::ostringstream m;
  m << "no fitted chart covers the point (" << st.x() << ", " << st.y() << ") of chart " << c;
  throw InputError(m.str());
}

// Atlas::in_chart of a square chart (checked at construction), without the virtual call.
bool in_square(const Eigen::Vector2d& st) {
  return st.x() >= 0.0 && st.x() <= 1.0 && st.y() >= 0.0 && st.y() <= 1.0;
}

// One chart's term of eq. 52: its blend b into the partition's sum, b · E into the numerator.
void add_share(const ChartJet<1>& b, const ChartJet<3>& e, ChartJet<1>& sum,
               ChartJet<3>& weighted) {
  sum.value += b.value;
  sum.d += b.d;
  for (int m = 0; m < 3; ++m) sum.dd[m] += b.dd[m];
  detail::add_product(b, e, weighted);
}

}  // namespace

ChartJet<3> Embedding::translated_jet(int c, const Eigen::Vector2d& st) const {
  // A translation's jet is the identity's: proto-blend and chart embedding enter unchanged,
  // as composing them with it would give (up to the sign of an exact zero). The charts with
  // weight are found first and their data prefetched, so that their cache misses overlap.
  struct Share {
    int chart;
    Eigen::Vector2d st;
    ChartJet<1> blend;
  };
  std::array<Share, kMaxShares> shares;
  int count = 0;
  const int quarter = (st.x() >= 0.5 ? 1 : 0) + (st.y() >= 0.5 ? 2 : 0);
  int held = -1;  // the last chart found holding st: its later shifts are not its transition
  for (const Shift& shift : shifts_[4 * c + quarter]) {
    const int k = shift.chart;
    if (k == held || !charts_[k]) continue;
    Eigen::Vector2d moved = st;
    if (k != c) {
      moved += shift.offset;
      if (!in_square(moved)) continue;
    }
    held = k;
    Share& share = shares[count];
    share.blend = atlas_->proto_blend(k, moved);
    // The proto-blend vanishes with its derivatives where it is 0: no contribution.
    if (!(share.blend.value(0) > 0.0)) continue;
    charts_[k]->prefetch(moved);
    share.chart = k;
    share.st = moved;
    ++count;
  }
  ChartJet<1> sum = detail::zero_jet<1>();
  ChartJet<3> weighted = detail::zero_jet<3>();
  for (int i = 0; i < count; ++i) {
    const ChartJet<1>& b = shares[i].blend;
    const ChartJet<3> e = charts_[shares[i].chart]->evaluate(shares[i].st);
    add_share(b, e, sum, weighted);
  }
  if (!(sum.value(0) > 0.0)) throw_uncovered(c, st);
  return detail::divide(weighted, sum);
}

ChartJet<3> Embedding::composed_jet(int c, const Eigen::Vector2d& st) const {
  ChartJet<1> sum = detail::zero_jet<1>();
  ChartJet<3> weighted = detail::zero_jet<3>();
  ChartJet<2> identity;
  identity.value = st;
  identity.d.setIdentity();
  for (auto& x : identity.dd) x.setZero();
  // The n-holed torus's atlas has exact transitions of its own; the others compose through
  // the canonical surface, from α_c⁻¹ computed once.
  std::optional<ChartJet<3>> X;
  if (atlas_->kind() != ManifoldKind::n_torus) X = atlas_->chart_to_canonical(c, st);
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
    add_share(b, e, sum, weighted);
  }
  if (!(sum.value(0) > 0.0)) throw_uncovered(c, st);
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
