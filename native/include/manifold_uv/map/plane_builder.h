#pragma once
/// \file The plane builder of §5.4.1: a disk mapped onto the plane's single chart, the unit
/// square [0,1]² (canonical point (u, v, 0)). The boundary loop goes onto the square's sides
/// by arc length bent at the corners after their surface angles (square_boundary.h), the four
/// corners on boundary vertices; then Floater's projection.
#include <Eigen/Core>
#include <array>

#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/map/floater_weights.h"
#include "manifold_uv/map/project.h"
#include "manifold_uv/map/square_boundary.h"

namespace manifold_uv {

struct PlaneMap {
  /// The disk as mapped: the input disk with boundary edges split where the loop had fewer
  /// than 4 vertices and dividing edges split (see condition_split.h); vertex_input,
  /// vertex_parents, triangle_input and triangle_bary lead back to the input.
  DiskMesh disk;
  /// #V by 2 chart coordinates in [0,1]².
  Eigen::MatrixX2d uv;
  /// Loop positions (indices into disk.boundary) of the vertices at the square's corners
  /// (0,0), (1,0), (1,1), (0,1); the loop runs counter-clockwise round the square.
  std::array<int, 4> corners{};
  /// Boundary edges split to reach 4 boundary vertices.
  int boundary_splits = 0;
  /// Dividing edges split, and triangles with three vertices on one side before splitting.
  int dividing_edges = 0, ears = 0;
  /// The weights of disk (with their fallback counts).
  FloaterWeights weights;
};

/// Maps the disk onto the unit square. Corner 0 is boundary[0]; corners 1-3 are the
/// boundary vertices nearest to a quarter, half and three quarters of the loop's arc
/// length, moved where needed so that every side has at least one edge. Positions along a
/// side follow square_boundary() of arc length (every edge counts at least 1e-6 of the loop's
/// mean edge, so zero-length edges still get distinct positions). Cost: O(#T log #T) plus one sparse solve.
PlaneMap build_plane_map(DiskMesh disk, LinearSolver solver = LinearSolver::umfpack,
                         BoundaryPlacement placement = BoundaryPlacement::corner_angles);

}  // namespace manifold_uv
