#pragma once
/// \file Chart embeddings E_c of §6: a map from one chart's (s, t) to R³ fitted to the mesh
/// vertices that the chart holds. The surface blends them (embedding.h).
#include <Eigen/Core>
#include <array>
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
  /// #n (or empty: all equal) each sample's share of the chart area: a third of the chart
  /// areas of its triangles that the chart holds. The spline weighs its data term by it.
  std::vector<double> area;
  /// #f (or empty) the mesh triangles the chart holds whole, as indices into the samples. The
  /// spline's refinement levels fit the flat triangles between the vertices where the
  /// surface strays from them.
  std::vector<std::array<int, 3>> triangles;
  /// #e (or empty) points of flat mesh triangles that span many of the chart's cells, or that
  /// the chart holds only in part (across its border, where the blend still gives it weight):
  /// chart coordinates, positions on the flat triangle, and each point's weight in units of
  /// chart area, like `area` (its share of the triangle's area, less for the partial ones).
  std::vector<Eigen::Vector2d> extra_st;
  std::vector<Eigen::Vector3d> extra_position;
  std::vector<double> extra_area;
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
  /// A hint, no effect on any result: starts loading the data evaluate(st) will read, so that
  /// the blend (embedding.h) waits for the charts holding a point at once, not one by one.
  virtual void prefetch(const Eigen::Vector2d&) const {}
};

}  // namespace manifold_uv
