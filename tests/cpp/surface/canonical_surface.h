#pragma once
// The canonical surfaces themselves as embeddings (E_c = α_c⁻¹): the unit sphere and the torus
// of radii 3/2 and 1, with exact derivatives, so the §7 algorithms meet analytic ground truth.
#include <memory>
#include <vector>

#include "manifold_uv/embed/embedding.h"

namespace manifold_uv::testing {

class CanonicalChart : public ChartEmbedding {
 public:
  CanonicalChart(std::shared_ptr<const Atlas> atlas, int c) : atlas_(std::move(atlas)), c_(c) {}
  ChartJet<3> evaluate(const Eigen::Vector2d& st) const override {
    return atlas_->chart_to_canonical(c_, st);
  }

 private:
  std::shared_ptr<const Atlas> atlas_;
  int c_;
};

/// Outward normals: the sphere's charts already point outward, the torus's inward.
inline std::shared_ptr<const Embedding> canonical_embedding(ManifoldKind kind) {
  std::shared_ptr<const Atlas> atlas = make_atlas(kind);
  std::vector<std::unique_ptr<ChartEmbedding>> charts;
  for (int c = 0; c < atlas->chart_count(); ++c)
    charts.push_back(std::make_unique<CanonicalChart>(atlas, c));
  return std::make_shared<Embedding>(atlas, std::move(charts),
                                     kind == ManifoldKind::sphere ? 1 : -1);
}

/// Tube angle θ and axis angle φ of a point of the canonical torus.
inline std::pair<double, double> torus_angles(const Eigen::Vector3d& p) {
  return {std::atan2(p.z(), std::hypot(p.x(), p.y()) - 1.5), std::atan2(p.y(), p.x())};
}

}  // namespace manifold_uv::testing
