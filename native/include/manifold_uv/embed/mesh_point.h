#pragma once
/// \file Mesh points (triangle, barycentric) in chart coordinates, through the map: the
/// triangle's own chart first, and where a large triangle's image leaves that chart between
/// its corners, another chart that holds all three corners. An n-holed torus triangle that no
/// window holds (in_extended_frame, parameterization.h) is parametrised in a frame centred on
/// its connected copy, and each point carried by one exact LFT into the chart whose partition
/// region holds it.
#include <array>
#include <optional>
#include <string>

#include "manifold_uv/atlas/atlas.h"
#include "manifold_uv/atlas/hyperbolic.h"
#include "manifold_uv/map/parameterization.h"

namespace manifold_uv {

struct MeshPointChart {
  int chart;
  /// The triangle's corners in `chart` (unused when frame is set) and the point itself,
  /// always in `chart`.
  std::array<Eigen::Vector2d, 3> corners;
  Eigen::Vector2d st;
  /// The triangle's own parametrisation where it is not `chart`'s (in_extended_frame
  /// triangles): its corners in a Poincaré frame centred on its connected copy, combined in
  /// the Klein model there (§5.2, well conditioned however far the copy reaches), and the LFT
  /// from that frame to `chart`.
  struct Frame {
    std::array<Complex, 3> corners;
    Lft to_chart;
  };
  std::optional<Frame> frame;
};

/// The point at bary of p's triangle in p.chart's coordinates, parametrised as p is
/// (triangle_point on p.corners, or the Klein step in p.frame carried by its LFT): what
/// quadratures differentiate for their Jacobians. InputError as triangle_point. O(1).
Eigen::Vector2d mesh_point_st(const Atlas& atlas, const MeshPointChart& p,
                              const Eigen::Vector3d& bary);

/// Throws InputError unless 0 ≤ triangle < triangles and bary is finite: the checks every
/// mesh-point entry makes before it looks the point up.
void check_mesh_point(int triangle, int triangles, const Eigen::Vector3d& bary);

/// Throws InputError for a triangle out of range, non-finite barycentric coordinates, or a point
/// that none of the charts holding the triangle's corners holds. Cost: one triangle_point, more
/// only on the fallback (an extended-frame point: two reductions and a chart lift).
MeshPointChart mesh_point_chart(const Atlas& atlas, const ComponentMap& map, int triangle,
                                const Eigen::Vector3d& bary);

/// The message of mesh_point_chart's refusal for the first point of a barycentric grid of k
/// steps per edge over the triangles (in order) that it refuses, empty when it holds them all:
/// whether a coarse component's triangles are too large for its charts (coarse_embedding.h).
/// Triangles in no single chart are skipped. Cost O(#T·k²) triangle_point calls.
std::string chart_coverage_gap(const Atlas& atlas, const ComponentMap& map, int k);

}  // namespace manifold_uv
