#pragma once
/// \file The torus map with a guarantee: a discrete harmonic map into the flat torus R²/Z²
/// whose periods along a homology basis are (1,0) and (0,1). Gortler, Gotsman & Thurston
/// (2006, "Discrete one-forms on meshes") prove that with positive symmetric weights such a
/// map is a bijection: Tutte's theorem for the torus, with no cut and no seam. (Asymmetric
/// weights, Floater's among them, admit no non-degenerate periodic solution in general: the
/// vertex equations then only balance for one cohomology class.)
#include <array>
#include <memory>
#include <vector>

#include "manifold_uv/map/centroid_system.h"
#include "manifold_uv/mesh/halfedge_mesh.h"
#include "manifold_uv/topology/homology_basis.h"

namespace manifold_uv {

struct PeriodicMap {
  /// #V position of every vertex in the unit square [0,1)² (the fundamental domain).
  std::vector<Eigen::Vector2d> position;
  /// #H translation (in Z²) to add to head(h)'s position to get the copy adjacent to tail(h)
  /// in the universal cover: the image of edge h runs from position[tail] to
  /// position[head] + shift[h].
  std::vector<Eigen::Vector2i> shift;
  /// Whether the loops' roles were swapped to make the map orientation preserving.
  bool swapped = false;
};

/// Harmonic map of a closed genus-1 triangle mesh. weights: #H, weight[h] > 0 is the weight
/// of edge h, the same for both halfedges of an edge (std::invalid_argument otherwise). The basis
/// must have exactly two loops. system: nullptr, or the CentroidSystem of periodic_harmonic_system
/// for this mesh and basis, kept across calls with new weights so that its symbolic
/// factorisation is reused. Cost: one sparse Cholesky factorisation (CHOLMOD), two solves.
PeriodicMap periodic_harmonic_map(const HalfedgeMesh& mesh, const HomologyBasis& basis,
                                  const std::vector<double>& weights,
                                  CentroidSystem* system = nullptr);

/// The centroid system periodic_harmonic_map solves: every vertex free but the base vertex.
std::unique_ptr<CentroidSystem> periodic_harmonic_system(const HalfedgeMesh& mesh,
                                                         const HomologyBasis& basis);

/// Image of face f in the universal cover: its corners starting at face_halfedge(f), the
/// first at its position in [0,1)², the others reached along the face's edges.
std::array<Eigen::Vector2d, 3> cover_triangle(const HalfedgeMesh& mesh, const PeriodicMap& map, int f);

}  // namespace manifold_uv
