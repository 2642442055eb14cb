#pragma once
/// \file The §7 algorithms on a whole embedded mesh, as `manifold-uv points|regions|lines|segment`
/// and core.points/regions/lines/segment run them: per component with a smooth surface, with
/// spacings relative to the mesh's bounding-box diagonal, results gathered over components and
/// their JSON summaries (field names of INTERFACES.md / README "Algorithms on the manifold").
#include <nlohmann/json.hpp>
#include <vector>

#include "manifold_uv/surface/area_regions.h"
#include "manifold_uv/surface/curvature_lines.h"
#include "manifold_uv/surface/curvature_segmentation.h"
#include "manifold_uv/surface/point_distribution.h"

namespace manifold_uv {

/// Throws InputError naming the first component of `embedding` without a smooth surface (its
/// map was not bijective), so that callers refuse rather than skip it.
void require_surfaces(const MeshEmbedding& embedding);

struct MeshPoints {
  /// #N positions on the smooth surface and the component of each; the unit normal (with the
  /// mesh's winding), Gaussian and mean curvature of the surface there (one jet per point).
  std::vector<Eigen::Vector3d> positions, normals;
  std::vector<int> component;
  std::vector<double> gaussian, mean;
  /// Summed over components; closest: the minimum over components (relative to the spacing).
  int iterations = 0, added = 0, deleted = 0;
  double closest = 0, spacing = 0, seconds = 0;
};
/// options.spacing is relative to the bounding diagonal of `mesh`.
MeshPoints mesh_points(const PolygonMesh& mesh, const MeshEmbedding& embedding,
                       PointOptions options);

struct MeshRegions {
  /// #F region of each input face (ids numbered over all components).
  std::vector<int> face_region;
  /// #regions area on the smooth surface, and roundness (AreaRegions::roundness).
  std::vector<double> area, roundness;
  double area_spread = 0, area_cv = 0, roundness_median = 0, roundness_p90 = 0, spacing = 0,
         seconds = 0;
};
MeshRegions mesh_regions(const PolygonMesh& mesh, const MeshEmbedding& embedding,
                         RegionOptions options);

struct MeshLines {
  std::vector<std::vector<Eigen::Vector3d>> polylines;
  std::vector<int> family, component;
  std::vector<char> closed;
  double spacing = 0, seconds = 0;
};
MeshLines mesh_lines(const PolygonMesh& mesh, const MeshEmbedding& embedding, LineOptions options);

struct MeshSegmentation {
  Segmentation segmentation;
  /// #F the smooth surface's K per face (as face_curvature gives it).
  std::vector<double> face_gaussian;
  double seconds = 0;
};
MeshSegmentation mesh_segmentation(const PolygonMesh& mesh, const MeshEmbedding& embedding,
                                   const SegmentOptions& options = {});

nlohmann::ordered_json to_json(const MeshPoints& points);
nlohmann::ordered_json to_json(const MeshRegions& regions);
nlohmann::ordered_json to_json(const MeshLines& lines);
nlohmann::ordered_json to_json(const MeshSegmentation& segmentation);

}  // namespace manifold_uv
