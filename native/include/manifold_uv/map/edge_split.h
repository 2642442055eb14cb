#pragma once
/// \file Splitting disk edges at their midpoints, keeping the record that takes results back
/// to the input (a new vertex is the midpoint of its two parents; a triangle's pieces keep
/// its input triangle and the barycentric coordinates of their corners there).
#include <array>
#include <vector>

#include "manifold_uv/map/disk_mesh.h"

namespace manifold_uv {

/// The disk with every listed edge (pairs of local vertices, either order, repeats allowed)
/// split at its midpoint: the new vertices are appended in the order of the sorted edges,
/// each triangle with k split edges becomes k + 1 triangles (4 for k = 3) wound like it, and
/// a split boundary edge puts its midpoint into the boundary loop. Throws InputError for a
/// pair that is not an edge of the disk. Cost O((#T + #edges) log #edges).
DiskMesh split_edges(const DiskMesh& disk, std::vector<std::array<int, 2>> edges);

}  // namespace manifold_uv
