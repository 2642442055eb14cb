#pragma once
/// \file The projection of §5.4: the boundary fixed in a chart and every interior vertex the
/// Floater combination of its neighbours (one sparse solve), its re-projection inside a
/// convex region, and its relaxation.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/map/floater_weights.h"

namespace manifold_uv {

/// Sparse solvers for Floater's (non-symmetric) system. UMFPACK (its automatic strategy,
/// which picks AMD on A + Aᵀ for this structurally symmetric matrix) is the default: on the
/// 400k-triangle disk of bench/bench_map_disk.cpp (200k unknowns, two right-hand sides) it
/// took 3.0 s against 6.0 s for Eigen's SparseLU and 5.9 s for BiCGSTAB with an ILUT
/// preconditioner (Debian's reference BLAS, one core); all three agree to 5e-12. The others
/// are kept for comparison.
enum class LinearSolver { umfpack, sparse_lu, bicgstab };

/// Solves x_v = sum_j weight_vj x_j for every vertex v with free[v] set (all interior),
/// the others held at uv. uv  #V by 2, read for the fixed vertices and overwritten for the
/// free ones. Throws InputError for sizes that do not match the disk or a free vertex
/// without weights (a boundary vertex), std::runtime_error if the solver fails (an invariant:
/// positive weights with a fixed vertex in every component make the matrix non-singular). Cost: one
/// sparse LU of the #free by #free matrix with O(#corners) entries.
void solve_free(const DiskMesh& disk, const FloaterWeights& weights, const std::vector<char>& free,
                Eigen::MatrixX2d& uv, LinearSolver solver = LinearSolver::umfpack);

/// Floater's projection: boundary_uv  #B by 2 chart positions of disk.boundary, in loop
/// order; returns #V by 2 chart positions. Throws InputError if boundary_uv has the wrong
/// number of rows or non-finite entries.
Eigen::MatrixX2d project(const DiskMesh& disk, const FloaterWeights& weights,
                         const Eigen::MatrixX2d& boundary_uv,
                         LinearSolver solver = LinearSolver::umfpack);

/// An ellipse in chart coordinates: centre, semi-axes, and the angle (radians) of the first
/// axis to the chart's s axis.
struct Ellipse {
  Eigen::Vector2d centre = Eigen::Vector2d(0.5, 0.5);
  Eigen::Vector2d radii = Eigen::Vector2d(0.5, 0.5);
  double angle = 0;
  /// Strictly inside.
  bool contains(const Eigen::Vector2d& p) const;
};

/// Re-projection: every vertex outside the ellipse, on the disk's boundary, or with an edge
/// crossing the ellipse's boundary keeps its place in uv (#V by 2); the others are solved
/// for again. Returns how many were solved for. Throws InputError for radii that are not
/// positive and finite or a uv of the wrong size.
int reproject(const DiskMesh& disk, const FloaterWeights& weights, const Ellipse& region,
              Eigen::MatrixX2d& uv, LinearSolver solver = LinearSolver::umfpack);

struct RelaxStats {
  /// Vertex moves made (each possibly shortened) ...
  int moves = 0;
  /// ... shortened by halving to stay in the star's kernel ...
  int shortened = 0;
  /// ... and refused (no step kept the star's triangles oriented).
  int refused = 0;
};

/// k Gauss-Seidel sweeps moving each interior vertex toward the weighted centroid of its
/// neighbours, but only as far as keeps it in its star's kernel: the step is halved (at
/// most 30 times) until every triangle of the star has the orientation of the whole map
/// (the sign of the total signed area of uv  #V by 2). Cost O(k #corners).
RelaxStats relax(const DiskMesh& disk, const VertexStars& stars, const FloaterWeights& weights,
                 int steps, Eigen::MatrixX2d& uv);

/// Twice the signed area of a chart triangle.
inline double signed_area2(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

}  // namespace manifold_uv
