#pragma once
/// \file A watertight triangle mesh of the smooth surface: every mesh triangle split into k²
/// triangles at barycentric steps of 1/k, the points on mesh edges and vertices shared by the
/// neighbouring triangles, all evaluated through the map.
#include <array>
#include <vector>

#include "manifold_uv/embed/embedding.h"
#include "manifold_uv/embed/mesh_refinement.h"
#include "manifold_uv/map/parameterization.h"

namespace manifold_uv {

struct Tessellation {
  /// #P points on the smooth surface and their normals.
  std::vector<Eigen::Vector3d> positions, normals;
  /// #T·k² triangles, wound like the mesh triangle they come from.
  std::vector<std::array<int, 3>> triangles;
};

/// k ≥ 1 segments per mesh edge. refinement: a coarse component's (ComponentEmbedding::
/// refinement), through which the points of map's triangles are evaluated; null otherwise.
/// Cost: about #T·k²/2 surface evaluations. Throws InputError for k < 1 or, without a
/// refinement, a triangle no chart holds.
Tessellation tessellate(const Embedding& surface, const ComponentMap& map, int k,
                        const MeshRefinement* refinement = nullptr);

}  // namespace manifold_uv
