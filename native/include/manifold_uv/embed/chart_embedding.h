#pragma once
/// \file Chart embeddings E_c of §6: a map from one chart's (s, t) to R³ fitted to the mesh
/// vertices that the chart holds. The surface blends them (embedding.h).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "manifold_uv/atlas/atlas.h"

namespace manifold_uv {

/// The data one chart is fitted to: vertex positions and their chart coordinates.
struct ChartSamples {
  /// #n chart coordinates (the vertices' canonical points through α_c).
  std::vector<Eigen::Vector2d> st;
  /// #n mesh positions of the same vertices.
  std::vector<Eigen::Vector3d> position;
  /// #n (or empty) each sample's shortest mesh edge in chart coordinates: how far a parameter
  /// correction may move it without passing a neighbour.
  std::vector<double> spacing;
};

/// The surface in a chart z of its own near a point where (s, t) are singular, and
/// det ∂z/∂(s, t) there (0 where (s, t) are singular).
struct RegularJet {
  ChartJet<3> jet;
  double jacobian;
};

/// E_c: (s, t) → R³ with first and second derivatives. Defined (by extension) on the whole
/// plane; only the chart's co-domain is meaningful.
class ChartEmbedding {
 public:
  virtual ~ChartEmbedding() = default;
  virtual ChartJet<3> evaluate(const Eigen::Vector2d& st) const = 0;
  /// Where E is singular in (s, t) (the plane's corners, corner_charts.h), the same surface in
  /// a regular chart; nullopt, the default, where (s, t) serve.
  virtual std::optional<RegularJet> regular_jet(const Eigen::Vector2d&) const {
    return std::nullopt;
  }
};

}  // namespace manifold_uv
