#pragma once
/// \file The checks of §5.3 for a map onto a planar chart (the plane's unit square): a
/// piecewise-linear map with all triangles of one orientation, whose images cover the
/// domain's area once, and whose boundary runs once round the domain's boundary, is a
/// bijection.
#include <Eigen/Core>

#include "manifold_uv/map/disk_mesh.h"

namespace manifold_uv {

struct PlanarValidity {
  /// Triangles whose signed image area is zero or of the sign opposite to the total.
  int flipped_faces = 0;
  /// Sum of the signed image areas, taken positive when the map keeps the triangles'
  /// counter-clockwise order.
  double area = 0;
  /// |area| - domain area, relative to the domain area.
  double area_error = 0;
  /// Smallest signed image area (times the sign of the total).
  double smallest_area = 0;
  /// Boundary vertices farther than 1e-12 from the square's boundary, or vertices outside it.
  int boundary_off = 0;
  /// Places where the boundary loop does not advance monotonically round the square.
  int boundary_order_breaks = 0;
  /// All of the above hold: no flipped face, area to 1e-9 relative, boundary on the
  /// boundary, once round.
  bool bijective = false;
};

/// Checks a map of the disk into the unit square [0,1]². uv  #V by 2. Cost O(#T).
PlanarValidity check_unit_square_map(const DiskMesh& disk, const Eigen::MatrixX2d& uv);

}  // namespace manifold_uv
