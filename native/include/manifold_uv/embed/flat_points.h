#pragma once
/// \file Flat points: points of the flat mesh triangles that a chart's spline fits besides the
/// vertices, on charts whose vertex spacing is uneven (issue #6). Builders' maps of real meshes
/// pack some regions densely and stretch others; where a triangle spans many cells of its
/// chart only the weak thin-plate term held those cells, and the surface pleated (folded back
/// and forth between the vertices). The points hold such cells to the mesh.
///
/// The rule: a chart is uneven when the 95th over the 5th percentile of its vertices' local
/// spacing √(area share) is at least kUnevenSpacing (real meshes' maps: elk, rotor, cactus 4.5
/// to 18; analytic and refined coarse meshes at most 4.0: the paraboloid's disk 1.45, the
/// refined platonic solids 1.5 to 3.9, where the flat points in the paraboloid's corner fans
/// and the levels on a refined cube's faces cost curvature, K RMS 5e4, Gauss–Bonnet 0.83;
/// on an evenly sampled chart the vertices hold every cell already). On an uneven
/// chart c, every mesh triangle of which c holds a corner and which is wider (its longest side
/// in its own chart) than `far` × c's median spacing gets the points of a barycentric grid of
/// kFlatSteps steps, placed by the atlas's triangle_point (where evaluation puts those mesh
/// points), each weighing its share of the triangle's chart area; triangles c holds only in
/// part (across its border, where the blend still gives it weight) weigh kFlatBorderWeight of
/// that: there they only hold up cells no vertex reaches.
#include <Eigen/Core>
#include <vector>

#include "manifold_uv/embed/chart_embedding.h"
#include "manifold_uv/map/parameterization.h"

namespace manifold_uv {

constexpr double kUnevenSpacing = 4.25;
constexpr int kFlatSteps = 8;
constexpr double kFlatBorderWeight = 1e-2;

/// One chart's vertex spacing: the median of √(area share) over its samples with a positive
/// ChartSamples::area, and the 95th over the 5th percentile (1 for a chart without areas).
struct ChartSpacing {
  double typical = 0;
  double uneven = 1;
};

/// Cost O(#n log #n) for the chart's #n samples.
ChartSpacing chart_spacing(const ChartSamples& samples);

/// Appends the flat points of the rule above to samples[c].extra_* for every uneven chart c.
/// map  the component's map (#T triangles, their charts and corners); positions  the mesh's #V
/// positions; sample_of  per chart, #V sample indices (−1 where the chart does not hold the
/// vertex); spacing  per chart, chart_spacing(samples[c]); far  SplineOptions::flat_far.
/// Cost: O(#T · charts) plus kFlatSteps² triangle_point calls per triangle that gets points.
void add_flat_points(const Atlas& atlas, const ComponentMap& map,
                     const std::vector<Eigen::Vector3d>& positions,
                     const std::vector<std::vector<int>>& sample_of,
                     const std::vector<ChartSpacing>& spacing, double far,
                     std::vector<ChartSamples>& samples);

}  // namespace manifold_uv
