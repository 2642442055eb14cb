#pragma once
/// \file Grow disk of §5.4: a region of faces grown from a seed face by adding faces across
/// its boundary, nearest first (by the edge-path distance of their corners from the seed),
/// but only a face whose edges and vertices on the region's boundary are contiguous there,
/// so the region stays a topological disk (Euler characteristic 1, one simple boundary
/// loop). The optional clean-up of Fig. 6 then removes "fins" (a region face with two of its
/// edges on the boundary: it hangs on by one edge) and fills "chinks" (an outside face with
/// two edges on the boundary: a notch, whose middle vertex is pinched between two boundary
/// edges), until there are none. Deterministic: ties go to the smaller face index.
#include <Eigen/Core>
#include <vector>

#include "manifold_uv/mesh/halfedge_mesh.h"

namespace manifold_uv {

struct GrowDiskOptions {
  /// Stop once the region's area in space reaches this (0: no area target) ...
  double target_area = 0;
  /// ... or once it has this many faces (0: no count target). With neither, the region
  /// grows as far as it can.
  int target_faces = 0;
  /// Remove fins and fill chinks at the end (the seed face always stays).
  bool clean_up = true;
};

struct GrownDisk {
  /// #F 1 for the region's faces.
  std::vector<char> in_disk;
  /// The region's faces, ascending.
  std::vector<int> faces;
  /// Its area in space.
  double area = 0;
  /// Clean-up: fins removed and chinks filled.
  int fins_removed = 0, chinks_filled = 0;
};

/// Grows from face `seed` of a triangle mesh (closed or with boundary; InputError for a face
/// that is not a triangle, a seed out of range, or positions not one per vertex). The
/// region never takes every face of a closed mesh (the last face would close it). Cost
/// O(#F log #F), plus a Dijkstra from the seed's corners.
GrownDisk grow_disk(const HalfedgeMesh& mesh, const std::vector<Eigen::Vector3d>& positions,
                    int seed, const GrowDiskOptions& options = {});

/// Euler characteristic (V - E + F of the region's own vertices, edges and faces) and the
/// number of boundary loops of a face region, counting a vertex met twice along the
/// boundary as a pinch; a disk has chi 1, loops 1 and pinches 0. Cost O(#F).
struct RegionTopology {
  long long euler_characteristic = 0;
  int boundary_loops = 0, pinched_vertices = 0;
};
RegionTopology region_topology(const HalfedgeMesh& mesh, const std::vector<char>& in_region);

}  // namespace manifold_uv
