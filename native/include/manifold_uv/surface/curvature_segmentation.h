#pragma once
/// \file Segmentation by curvature (§1, §8): faces grouped into connected regions of similar
/// Gaussian curvature. Faces are classed by thresholds at area-weighted quantiles of K (and at
/// K = 0 when K changes sign, so elliptic and hyperbolic parts never share a class), grown into
/// connected regions of one class over shared edges, and regions smaller than a fraction of
/// the area merged into the neighbour of the closest mean curvature.
#include <vector>

#include "manifold_uv/embed/component_embedding.h"
#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

struct SegmentOptions {
  /// Quantile classes of K (≥ 1); the sign split may add one.
  int classes = 4;
  /// Regions below this share of the total area are merged into a neighbour (0 ≤ · < 1).
  double min_area_fraction = 0.01;
  /// "Similar" curvature: a quantile threshold is kept only when it lies at least
  /// contrast · (area-weighted mean |K|) from the last kept one and from the 5% and 95%
  /// quantiles, so that noise on a surface of near-constant K makes no segments (≥ 0).
  double contrast = 0.25;
};

struct Segmentation {
  /// #F segment id of every face, 0 .. segments − 1, numbered by their first face.
  std::vector<int> face_segment;
  int segments = 0;
  /// Ascending class thresholds on K.
  std::vector<double> thresholds;
  /// #segments area-weighted mean K and area.
  std::vector<double> segment_gaussian, segment_area;
};

/// face_gaussian, face_area: #F per face of `mesh` (finite, areas ≥ 0 with a positive sum).
/// Throws InputError naming the first bad face or option. Cost: O(#corners log #corners).
Segmentation segment_by_curvature(const PolygonMesh& mesh, const std::vector<double>& face_gaussian,
                                  const std::vector<double>& face_area,
                                  const SegmentOptions& options = {});

/// Per input face of `mesh`: the smooth surface's K at the centroids of the face's triangles
/// (area-weighted by the mesh triangles) and the face's mesh area, from the embedding's
/// components. Throws InputError when a component has no surface.
void face_curvature(const PolygonMesh& mesh, const MeshEmbedding& embedding,
                    std::vector<double>& face_gaussian, std::vector<double>& face_area);

}  // namespace manifold_uv
