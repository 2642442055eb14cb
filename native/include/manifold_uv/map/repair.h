#pragma once
/// \file Re-projection of a face region (§5.4 "re-project") and the repair after a failed
/// check built on it: the region's boundary vertices keep their chart positions, its interior
/// vertices are solved for again (Floater's weights of the region, one sparse solve), and the
/// result is kept only if every triangle of the region then has the orientation of the whole
/// map. Tutte's theorem guarantees that for a convex region boundary; elsewhere the check
/// decides, and the repair grows the region (grow_disk.h) around a flipped face until the
/// re-projection takes. Maps on the sphere are re-projected in the Gnomonic plane of the
/// region's mean direction, where straight edges are great-circle arcs, so a positive planar
/// triangle is a positive spherical one.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "manifold_uv/map/periodic_harmonic_map.h"
#include "manifold_uv/mesh/halfedge_mesh.h"

namespace manifold_uv {

struct RegionProjection {
  /// The region's interior was solved and every region triangle came out with the map's
  /// orientation; uv was written only then.
  bool accepted = false;
  /// Interior vertices solved for.
  int solved = 0;
  /// Region triangles of the wrong orientation after the solve (uv unchanged if > 0).
  int flipped = 0;
};

/// triangles  #T by 3 vertex indices of the whole mesh, positions  #V by 3 in space, uv  #V
/// by 2 the current chart positions. region: indices into triangles forming a disk (a
/// grow_disk result). sign: +1 or -1, the orientation every triangle must have. Throws
/// InputError for sizes that do not match, a bad sign, or a region that is not a disk. Cost
/// O(region) plus one sparse solve over its interior.
RegionProjection reproject_region(const std::vector<std::array<int, 3>>& triangles,
                                  const std::vector<Eigen::Vector3d>& positions,
                                  const std::vector<int>& region, double sign,
                                  Eigen::MatrixX2d& uv);

struct RepairStats {
  /// Flipped triangles before and after.
  int flipped_before = 0, flipped_after = 0;
  /// Regions re-projected and accepted, and re-projections tried in all.
  int regions = 0, attempts = 0;
};

/// Repairs a map of a triangle disk (or any oriented manifold triangle mesh whose boundary
/// must stay put) into a planar chart: round every triangle t whose signed area has the
/// wrong sign or is zero, a disk of 8, 32, 128, ... faces is grown from t and re-projected
/// until the re-projection is accepted (at most max_faces faces). sign: the orientation of a
/// valid map. Mesh-boundary vertices never move. Cost per flipped spot O(r log r) plus a
/// solve of r unknowns, r the region's size.
RepairStats repair_planar_map(const std::vector<std::array<int, 3>>& triangles,
                              const std::vector<Eigen::Vector3d>& positions, double sign,
                              Eigen::MatrixX2d& uv, int max_faces = 1 << 17);

/// The same for a closed genus-0 mesh on the unit sphere (sphere  #V points, rewritten on
/// the sphere): a triangle is wrong where det(p0, p1, p2) <= 0 (difference form, see
/// convex_sphere_map.h), and regions are re-projected in their Gnomonic plane (a region
/// reaching past a hemisphere round its mean direction is not tried).
RepairStats repair_sphere_map(const std::vector<std::array<int, 3>>& triangles,
                              const std::vector<Eigen::Vector3d>& positions,
                              std::vector<Eigen::Vector3d>& sphere, int max_faces = 1 << 17);

/// The same for a map into the flat torus or cylinder (periodic_harmonic_map.h,
/// periodic_strip_map.h): a face is wrong where its cover triangle is not positive; each
/// region (a disk) is unwrapped into one copy in the cover, re-projected there, and its moved
/// vertices are wrapped back with their edges' translations recomputed. mesh: the map's
/// triangle mesh (boundary vertices, the cylinder's rims, never move); positions  #V in space;
/// wrap_t: t is periodic too (the torus; the cylinder's t is not).
RepairStats repair_periodic_map(const HalfedgeMesh& mesh,
                                const std::vector<Eigen::Vector3d>& positions, PeriodicMap& map,
                                bool wrap_t, int max_faces = 1 << 17);

/// Re-projection of a region of a sphere map in its Gnomonic plane (see reproject_region).
RegionProjection reproject_sphere_region(const std::vector<std::array<int, 3>>& triangles,
                                         const std::vector<Eigen::Vector3d>& positions,
                                         const std::vector<int>& region,
                                         std::vector<Eigen::Vector3d>& sphere);

/// Orientation of a sphere triangle, p0 · ((p1 − p0) × (p2 − p0)), exact enough for tiny ones.
double sphere_orientation(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                          const Eigen::Vector3d& p2);

/// The triangles of a list as a halfedge mesh, wound as given (for grow_disk and paths).
HalfedgeMesh triangle_halfedges(const std::vector<std::array<int, 3>>& triangles, int vertices);

}  // namespace manifold_uv
