#pragma once
/// \file Meeting the conditions of Tutte's and Floater's theorem before a solve with the
/// boundary fixed on a convex polygon: no interior edge may join two vertices of one straight
/// side ("dividing edge"), and no triangle may have all three vertices on one side (an "ear"
/// whose middle vertex is not a corner of the polygon; its third edge is a dividing edge).
/// Both are cured by splitting the dividing edges at their midpoints, which puts a new
/// interior vertex on each.
#include <array>
#include <vector>

#include "manifold_uv/map/disk_mesh.h"

namespace manifold_uv {

/// Interior edges (a < b, sorted) joining two boundary vertices of one side of the polygon
/// whose corners are the loop positions `corners` (ascending indices into disk.boundary,
/// three or more; side s runs from corners[s] to corners[s+1], the last one round to
/// corners[0]). Throws InputError for bad corners. Cost O(#corners).
std::vector<std::array<int, 2>> dividing_edges(const DiskMesh& disk, const VertexStars& stars,
                                               const std::vector<int>& corners);

struct ConditionSplit {
  /// The disk with the dividing edges split (boundary loop unchanged, so `corners` still
  /// applies; split vertices are interior and appended).
  DiskMesh disk;
  /// Dividing edges found and split.
  int dividing_edges = 0;
  /// Triangles of the input disk with all three vertices on one side.
  int ears = 0;
};

/// Splits every dividing edge of the disk for the polygon with the given corners (see
/// dividing_edges()). Afterwards no interior edge joins two vertices of one side, and no
/// triangle has its three vertices on one side. Cost O(#T log deg) plus the split.
ConditionSplit condition_split(DiskMesh disk, const std::vector<int>& corners);

}  // namespace manifold_uv
