#pragma once
/// \file Relax on the sphere (§5.4): Gauss–Seidel sweeps moving each vertex toward the
/// weighted centroid of its neighbours, pushed back onto the sphere, but only as far as its
/// star's kernel reaches. The kernel of a star on the sphere (the points p with
/// det(p, a_j, a_j+1) > 0 for every wedge) is an intersection of hemispheres, so convex: the
/// whole move stays inside it, every triangle stays positive all the way, and the map stays
/// a bijection (a continuous path through orientation-preserving maps keeps the degree).
#include <Eigen/Core>
#include <vector>

#include "manifold_uv/map/project.h"
#include "manifold_uv/mesh/halfedge_mesh.h"

namespace manifold_uv {

/// mesh: a closed triangle mesh; weights  #H > 0 (weight[h] that of head(h) in tail(h)'s
/// centroid); sphere  #V points on the unit sphere, a valid map (every face positive). A
/// step is halved (at most 30 times) until the star stays positive, else refused. Throws
/// InputError for sizes that do not match, a mesh with boundary, or negative sweeps.
/// Cost O(sweeps #H).
RelaxStats relax_sphere(const HalfedgeMesh& mesh, const std::vector<double>& weights, int sweeps,
                        std::vector<Eigen::Vector3d>& sphere);

/// Stretch weights on the sphere's map (see stretch_relax.h): weight[h] / σ(head(h)), σ the
/// L2 stretch of the flat triangles between the sphere points against the mesh triangles
/// round each vertex. positions  #V in space. Cost O(#H).
std::vector<double> sphere_stretch_weights(const HalfedgeMesh& mesh,
                                           const std::vector<Eigen::Vector3d>& positions,
                                           const std::vector<double>& weights,
                                           const std::vector<Eigen::Vector3d>& sphere);

}  // namespace manifold_uv
