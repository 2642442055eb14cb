#pragma once
/// \file The sphere map with a guarantee (Steinitz's route): a Tutte embedding of the mesh in
/// a triangle (one face outside), lifted by the Maxwell–Cremona correspondence to a convex
/// polytope — positive symmetric weights are an equilibrium stress, so the lift is a convex
/// bowl whose rim is the outer face — and projected centrally from an interior point onto
/// the unit sphere. A convex polytope seen from inside is star-shaped, so every face projects
/// with det(p0, p1, p2) > 0 and the solid angles add up to 4π: a bijection. The Tutte squeeze
/// leaves faces of 1e-12 on meshes with long limbs (CGAL's man, camel), so measure the
/// orientation in difference form, p0 · ((p1 - p0) × (p2 - p0)): the plain determinant
/// rounds to the wrong sign there. Callers verify; the map is still built in doubles.
#include <vector>

#include "manifold_uv/mesh/halfedge_mesh.h"

namespace manifold_uv {

struct SphereMapResult {
  /// #V points on the unit sphere.
  std::vector<Eigen::Vector3d> position;
  /// The face left outside the planar embedding (the polytope's lid).
  int outer_face = -1;
};

/// Map of a closed genus-0 triangle mesh onto the unit sphere. weights: #H, positive and
/// symmetric (see symmetric_weights.h). outer_face < 0 picks a face central in the dual
/// graph, which keeps the embedding's squeeze shallow. Cost: one sparse Cholesky
/// factorisation and two solves.
SphereMapResult convex_sphere_map(const HalfedgeMesh& mesh, const std::vector<double>& weights,
                                  int outer_face = -1);

}  // namespace manifold_uv
