#pragma once
/// \file The projection of §5.4: the boundary fixed in a chart and every interior vertex the
/// Floater combination of its neighbours (one sparse solve), its re-projection inside a
/// convex region, and its relaxation.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/map/floater_weights.h"

namespace manifold_uv {

/// Sparse solvers for Floater's (non-symmetric) system.
/// - umfpack, the default: UMFPACK LU with its symmetric strategy (AMD on A + Aᵀ, diagonal
///   pivots preferred; Floater's matrix is structurally symmetric and an M-matrix, so the
///   diagonal pivots are safe). On the 442k-triangle bear disk of bench/compare_map.py
///   (221k unknowns, two right-hand sides, one factorization) it takes 10 to 20% less CPU
///   than UMFPACK's automatic strategy (1.66 s against 1.88 s, the least of three runs under
///   load; README "Speed notes"), and the two agree to the last bit there.
/// - sparse_lu: Eigen's SparseLU, about 4x slower, kept for comparison.
/// - bicgstab: BiCGSTAB with an ILUT preconditioner, about 4x slower, kept for comparison.
/// - cholmod_bicgstab: BiCGSTAB preconditioned by a CHOLMOD Cholesky factor of a symmetric
///   M-matrix of the same sparsity (see solve_floater_system), started from that matrix's
///   solution; 8 to 9 iterations per right-hand side to a relative residual of 1e-12 on the
///   bear disk, but CHOLMOD's factor alone costs about what UMFPACK's does, so it is not faster.
/// - multigrid: BiCGSTAB preconditioned by a smoothed-aggregation V-cycle (map/multigrid.h),
///   both right-hand sides in lockstep, started from the free vertices' current positions;
///   no factorization of the fine matrix at all. The map's solver for disks (plane_component).
enum class LinearSolver { umfpack, sparse_lu, bicgstab, cholmod_bicgstab, multigrid };

/// Relative residual ||a x − b|| / ||b|| every right-hand side must reach with the iterative
/// solvers, and their iteration limit per right-hand side.
constexpr double kIterativeTolerance = 1e-12;
constexpr int kIterativeMaxIterations = 200;

/// Solves a x = rhs for Floater's matrix a = I − Λ  #n by #n (Λ the weights among the free
/// vertices: unit diagonal, off-diagonal entries ≤ 0, row sums in [0, 1], structurally
/// symmetric), rhs  #n by 2 (Λ's weights on the fixed vertices times their positions). For
/// cholmod_bicgstab the preconditioner is the symmetric M-matrix S with off-diagonal entries
/// (d_i a_ij + d_j a_ji)/2 and each diagonal entry the magnitude of its row's off-diagonal
/// entries plus d_i times a's row sum (the weight on fixed vertices), d_i the weight the
/// other rows put on i (one step of the power iteration toward Λ's stationary distribution,
/// which would make d·a symmetric if the weights were reversible). Throws std::runtime_error
/// naming what failed: a singular matrix (UMFPACK, SparseLU), a preconditioner that is not
/// positive definite (a free set with no weight on a fixed vertex), or an iteration that
/// did not reach kIterativeTolerance within max_iterations (the residual it reached). Cost:
/// one sparse factorization and two solves (direct), or one factorization and 2 solves per
/// iteration (cholmod_bicgstab), or a multigrid hierarchy (O(nnz)) and two V-cycles per
/// iteration (multigrid). guess  #n by 2 (or empty: zero) starts multigrid's iteration; the
/// other solvers ignore it.
Eigen::MatrixX2d solve_floater_system(const Eigen::SparseMatrix<double>& a,
                                      const Eigen::MatrixX2d& rhs, LinearSolver solver,
                                      int max_iterations = kIterativeMaxIterations,
                                      const Eigen::MatrixX2d& guess = Eigen::MatrixX2d());

/// Solves x_v = sum_j weight_vj x_j for every vertex v with free[v] set (all interior),
/// the others held at uv. uv  #V by 2, read for the fixed vertices and overwritten for the
/// free ones. Throws InputError for sizes that do not match the disk or a free vertex
/// without weights (a boundary vertex), std::runtime_error if the solver fails (an invariant:
/// positive weights with a fixed vertex in every component make the matrix non-singular). Cost: one
/// sparse LU of the #free by #free matrix with O(#corners) entries, or for multigrid O(#corners)
/// per iteration, started from the free vertices' positions in uv (a re-solve after a small
/// change of the weights starts close).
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
