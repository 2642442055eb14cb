#include "manifold_uv/atlas/atlas.h"

#include <sstream>

#include "manifold_uv/error.h"

namespace manifold_uv {

std::string to_string(ManifoldKind kind) {
  switch (kind) {
    case ManifoldKind::plane:
      return "plane";
    case ManifoldKind::cylinder:
      return "cylinder";
    case ManifoldKind::sphere:
      return "sphere";
    case ManifoldKind::torus:
      return "torus";
    case ManifoldKind::n_torus:
      return "n_torus";
  }
  return "unknown";
}

ManifoldKind manifold_kind_from_string(const std::string& word) {
  for (ManifoldKind kind : {ManifoldKind::plane, ManifoldKind::cylinder, ManifoldKind::sphere,
                            ManifoldKind::torus, ManifoldKind::n_torus}) {
    if (word == to_string(kind)) return kind;
  }
  throw InputError("unknown manifold kind \"" + word +
                   "\": expected one of plane, cylinder, sphere, torus, n_torus");
}

void Atlas::require_chart(int c) const {
  if (c >= 0 && c < chart_count()) return;
  std::ostringstream message;
  message << "chart " << c << " is out of range: the " << to_string(kind())
          << " atlas has charts 0 to " << chart_count() - 1;
  throw InputError(message.str());
}

ManifoldPoint Atlas::manifold_point(const Eigen::Vector3d& P) const {
  ManifoldPoint point;
  for (int c = 0; c < chart_count(); ++c) {
    if (const auto jet = canonical_to_chart(c, P)) point.push_back({c, jet->value});
  }
  return point;
}

std::optional<ChartJet<2>> Atlas::transition(int i, int j, const Eigen::Vector2d& st) const {
  require_chart(i);
  require_chart(j);
  if (!in_chart(i, st)) return std::nullopt;
  const ChartJet<3> X = chart_to_canonical(i, st);
  const std::optional<CanonicalJet> A = canonical_to_chart(j, X.value);
  if (!A) return std::nullopt;
  // Chain rule: ψ_a = A' X_a and ψ_ab = X_aᵀ A'' X_b + A' X_ab; X stays on the surface, so
  // how α_j is extended off it does not matter.
  ChartJet<2> psi;
  psi.value = A->value;
  psi.d = A->d * X.d;
  constexpr int pairs[3][2] = {{0, 0}, {0, 1}, {1, 1}};
  for (int m = 0; m < 3; ++m) {
    const Eigen::Vector3d Xa = X.d.col(pairs[m][0]), Xb = X.d.col(pairs[m][1]);
    for (int k = 0; k < 2; ++k) {
      psi.dd[m](k) = Xa.dot(A->dd[k] * Xb) + A->d.row(k).dot(X.dd[m]);
    }
  }
  return psi;
}

}  // namespace manifold_uv
