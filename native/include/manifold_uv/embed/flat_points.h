#pragma once
/// \file Uneven charts: the finer spline grid and the flat points that a chart's spline fits
/// besides the vertices where the map samples the chart unevenly (issue #6). Builders' maps of
/// real meshes pack some regions densely and stretch others. A grid of the spline's own size
/// (about 3 samples per cell on average) is then too coarse for the packed regions, whose
/// vertices it misses (elk, rotor, cactus: up to 11% of the diagonal), and where a triangle
/// spans many cells only the weak thin-plate term held those cells, and the surface pleated
/// (folded back and forth between the vertices).
///
/// The rule: a chart is uneven when the 95th over the 5th percentile of its vertices' local
/// spacing √(area share) is at least kUnevenSpacing (real meshes' maps: elk, rotor, cactus 4.5
/// to 18; analytic and refined coarse meshes at most 4.0: the paraboloid's disk 1.45, the
/// refined platonic solids 1.5 to 3.9, where the flat points in the paraboloid's corner fans
/// and the levels on a refined cube's faces cost curvature, K RMS 5e4, Gauss–Bonnet 0.83;
/// on an evenly sampled chart the vertices hold every cell already).
/// - Grid (uneven_chart_intervals): cells of kUnevenCellSpacing × the chart's 5th-percentile
///   spacing, so that the packed regions' vertices get about a cell each (at least the
///   spline's own count, at most kMaxSplineIntervals per side).
/// - Flat points (add_flat_points): every mesh triangle of which the chart holds a corner and
///   which is wider (its longest side in its own chart) than a cell, or than `far` × the
///   chart's median spacing, gets the points of a barycentric grid of kFlatPointsPerCell steps
///   per cell its longest side spans (at least kFlatSteps for the far ones, at most
///   kMaxFlatSteps), placed by the atlas's triangle_point (where evaluation puts those mesh
///   points). Each weighs kFlatWeight × its share of the triangle's chart area on a chart with
///   the finer grid (the vertices weigh their full share: the fit follows them first and the
///   flat facets between them), its full share without it,
///   and kFlatBorderWeight times less in triangles the chart holds only in part (across its
///   border, where the blend still gives it weight), where they only hold up cells no vertex
///   reaches.
#include <Eigen/Core>
#include <vector>

#include "manifold_uv/embed/chart_embedding.h"
#include "manifold_uv/map/parameterization.h"

namespace manifold_uv {

constexpr double kUnevenSpacing = 4.25;
constexpr double kUnevenCellSpacing = 0.7;
constexpr int kFlatSteps = 8;
constexpr double kFlatPointsPerCell = 1;
constexpr int kMaxFlatSteps = 128;
constexpr double kFlatWeight = 0.1;
constexpr double kFlatBorderWeight = 1e-2;

/// One chart's vertex spacing over its samples with a positive ChartSamples::area: the median
/// of √(area share), its 5th percentile, and the 95th over the 5th percentile (1 for a chart
/// without areas).
struct ChartSpacing {
  double typical = 0;
  double fine = 0;
  double uneven = 1;
};

/// Cost O(#n log #n) for the chart's #n samples.
ChartSpacing chart_spacing(const ChartSamples& samples);

/// Whether the rule above treats the chart as uneven.
inline bool is_uneven(const ChartSpacing& spacing) { return spacing.uneven >= kUnevenSpacing; }

/// Knot intervals per side for an uneven chart's spline (the rule's grid): the samples'
/// bounding square over kUnevenCellSpacing × spacing.fine, within [plain, kMaxSplineIntervals]
/// where plain is spline_intervals(#n, samples_per_cell). 0 for a chart that is not uneven or
/// has no samples (the spline then picks its own). Cost O(#n).
int uneven_chart_intervals(const ChartSamples& samples, const ChartSpacing& spacing,
                           double samples_per_cell);

/// Appends the flat points of the rule to samples[c].extra_* for every uneven chart c.
/// map  the component's map (#T triangles, their charts and corners); positions  the mesh's #V
/// positions; sample_of  per chart, #V sample indices (−1 where the chart does not hold the
/// vertex); spacing  per chart, chart_spacing(samples[c]); far  SplineOptions::flat_far;
/// cell  per chart, the spline's cell size in chart units (0: only the far rule).
/// Cost: O(#T · charts) plus (steps + 1)(steps + 2)/2 triangle_point calls per triangle that
/// gets points. Throws InputError unless samples, sample_of, spacing and cell have one entry
/// per chart and every sample_of[c] one per position.
void add_flat_points(const Atlas& atlas, const ComponentMap& map,
                     const std::vector<Eigen::Vector3d>& positions,
                     const std::vector<std::vector<int>>& sample_of,
                     const std::vector<ChartSpacing>& spacing, double far,
                     const std::vector<double>& cell, std::vector<ChartSamples>& samples);

}  // namespace manifold_uv
