#pragma once
/// \file Gauss–Bonnet on the embedded surface: ∫K dA over the manifold images of the mesh
/// triangles by an adaptive quadrature, and whether the surface is an immersion. For a closed
/// immersed surface ∫K dA = 2πχ whatever the fit's accuracy; where the area element |E_s × E_t|
/// vanishes (a cusp, or a fold where the blend turns the surface over) K dA is not integrable
/// and the theorem does not apply, so the quadrature reports the point instead.
#include <cmath>
#include <optional>

#include "manifold_uv/embed/embedding.h"
#include "manifold_uv/map/parameterization.h"

namespace manifold_uv {

struct TotalCurvatureOptions {
  /// A cell is split in 4 while its 7-point rule and its children's differ by more than
  /// tolerance · 4π · (its share of the mesh triangles), or the normals at its corners turn by
  /// more than max_turn radians from each other.
  /// The splines are C² only, so K's gradient kinks at knot lines and the rule converges as
  /// h³ there, not h⁶: 1e-3 costs eight.off 32 cells per triangle, 1e-2 about 4 (error bound
  /// 3e-3 · 4π, actual miss 1.3e-4 · 4π).
  double tolerance = 1e-2;
  double max_turn = M_PI / 2;
  /// Deepest split: cells of 1/2^max_depth of a triangle's edge.
  int max_depth = 6;
  /// At most this many cells per triangle on average: past it the cells whose rules disagree
  /// most are split first, and the rest enter the error bound unsplit.
  int max_cells_per_triangle = 64;
};

/// Where the surface is not an immersion: in a cell of the deepest split whose corner normals
/// still turn by more than π/2, two of 64 samples along its most turning edge whose normals
/// differ by more than π/2 (the normal flips between them: E_s × E_t passes through 0).
struct Fold {
  /// Index into map.triangles, barycentric coordinates and position between the two samples.
  int triangle = -1;
  Eigen::Vector3d bary, position;
  /// The angle between the two samples' normals (radians).
  double turn = 0;
  /// The smaller area element of the two samples over the median of the triangles' smallest
  /// ones at the 7-point rule's nodes (both |E_s × E_t| times the barycentric Jacobian).
  double area_ratio = 0;
  /// The distance between the two samples' positions, and what a continuous surface would put
  /// between them (the barycentric step times √ of their mean area element): a gap far above
  /// the step is a jump of the evaluation, not a fold.
  double gap = 0, step = 0;
};

/// A flip whose area element is below this fraction of the median is a fold (E_s × E_t → 0:
/// measured 4e-4 to 2e-2 on the refined tetrahedra and elk); above it (0.72 on joint.off and
/// elephant.off) the normal turns over within a cell of the deepest split while the surface
/// stays regular, which the quadrature cannot tell from a fold.
constexpr double kFoldAreaRatio = 0.05;

struct TotalCurvature {
  /// ∫K dA over the triangles that a chart holds (radians).
  double integral = 0;
  /// ∫|K| dA: 4π on a convex sphere; far more where the surface wrinkles.
  double absolute = 0;
  /// Σ |children's rule − cell's rule| over the cells used: a bound on the quadrature error
  /// where the integrand is smooth at the cells' scale (the children's sum is kept, which is
  /// far more accurate than this difference).
  double error = 0;
  /// Cells the quadrature used, and how many of them reached max_depth unresolved.
  long long cells = 0, unresolved = 0;
  /// Set where the normal flips: of all flips, the one with the smallest area element.
  std::optional<Fold> fold;
};

/// Gauss–Bonnet on a closed component: χ = 2 − 2·genus and ∫K dA over its fitted triangles.
struct GaussBonnet {
  int euler_characteristic = 0;
  TotalCurvature total;
};

/// An error bound above this fraction of 4π says nothing about the theorem (rotor.off's cells
/// ran out at 10.8 · 4π): the figure is not resolved.
constexpr double kResolvedBound = 0.05;

/// Whether Gauss–Bonnet holds as checked: no flip at all, the bound resolved, and ∫K dA within
/// the bound (plus 1e-9 · 4π for rounding) of 2πχ. The report's "holds".
bool gauss_bonnet_holds(const GaussBonnet& g);

/// ∫K dA over map's triangles. Every triangle is integrated in its chart (mesh_point_chart)
/// by Dunavant's 7-point rule on cells split adaptively (options), level by level. Cost: 7 + 28
/// surface evaluations per triangle where one level suffices, 115 more per split cell, at most
/// about 40 · max_cells_per_triangle per triangle. Throws
/// InputError for a tolerance or max_turn that is not positive, a max_depth outside 0..12 or
/// max_cells_per_triangle below 1.
TotalCurvature total_curvature(const Embedding& surface, const ComponentMap& map,
                               const TotalCurvatureOptions& options = {});

/// 2 − 2·genus for a closed component (sphere, torus, n_torus with no hole capped), nullopt for
/// one with boundary (plane, cylinder, or virtual caps left out of map.triangles).
std::optional<int> closed_euler_characteristic(const ComponentMap& map);

}  // namespace manifold_uv
