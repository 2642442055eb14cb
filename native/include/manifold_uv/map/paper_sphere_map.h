#pragma once
/// \file The paper's sphere construction (§5.4.4). A disk of about 1/6 of the surface area is
/// grown (grow_disk.h) from the middle of the mesh (the midpoint of a double-sweep diameter,
/// shortest_path.h) and projected onto the square of one cube face, the partition of one
/// sphere chart. The rest of the mesh, a disk too, is projected into a square whose boundary
/// repeats the first one's spacing in reverse; a rectangle placed inside it and joined corner
/// to corner makes five quadrilaterals, one per remaining cube face, and its sides are moved
/// until each quadrilateral covers about 1/6 of the mesh area. Each quadrilateral is mapped
/// bilinearly onto its cube face, and cube points go to the sphere by central projection.
/// Inside the cap Floater's theorem holds in the Gnomonic plane; triangles straddling the
/// quadrilaterals' seams can still fold, so the result is checked (every face det > 0, solid
/// angles 4π), folds are repaired (repair.h), and the seams are re-projected: a disk round
/// each cube corner and edge midpoint, solved again in its Gnomonic plane and kept where valid.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace manifold_uv {

struct PaperSphereMap {
  /// #V points on the unit sphere (empty when the construction could not be made).
  std::vector<Eigen::Vector3d> position;
  /// Every face positive on the sphere and the solid angles summing to 4π.
  bool valid = false;
  /// Faces with det <= 0 before and after the repair.
  int folded_before_repair = 0, folded = 0;
  /// Faces in the grown cap, its share of the area, and seam regions re-projected.
  int cap_faces = 0, seam_regions = 0;
  double cap_area_fraction = 0;
  /// Why the construction was not made or not valid (empty when valid).
  std::string failure;
};

/// triangles  #T by 3, a closed genus-0 mesh wound consistently; positions  #V by 3 in space.
/// Cost: two Floater solves (the cap and the rest), O(#T log #T) for growth and paths.
PaperSphereMap paper_sphere_map(const std::vector<std::array<int, 3>>& triangles,
                                const std::vector<Eigen::Vector3d>& positions);

}  // namespace manifold_uv
