#pragma once
/// \file Polygons to triangles, remembering where every triangle corner came from.
#include <array>
#include <vector>

#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

struct Triangulation {
  /// #T input vertex indices per triangle, wound like the polygon it came from.
  std::vector<std::array<int, 3>> triangles;
  /// #T input polygon of each triangle.
  std::vector<int> triangle_face;
  /// #T input corner of each triangle corner.
  std::vector<std::array<int, 3>> triangle_corner;
};

/// Ear-clips every polygon in its best-fit plane (a fan where the polygon is degenerate), so
/// a non-convex n-gon gives triangles that agree with its winding. A polygon of n corners
/// gives n - 2 triangles. Cost O(sum n^2) in the worst case, O(n) for triangles and quads.
Triangulation triangulate(const PolygonMesh& mesh);

/// Newell's vector of polygon f: twice its vector area, normal to its best-fit plane, pointing
/// the way its corners wind. Cost O(#corners of f).
Eigen::Vector3d newell_normal(const PolygonMesh& mesh, int f);

/// Area of polygon f (the norm of its vector area).
double polygon_area(const PolygonMesh& mesh, int f);

}  // namespace manifold_uv
