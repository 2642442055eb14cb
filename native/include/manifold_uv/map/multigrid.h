#pragma once
/// \file Smoothed-aggregation algebraic multigrid (Vaněk, Mandel, Brezina 1996) as the
/// preconditioner of BiCGSTAB on Floater's non-symmetric system of §5.4, the solve that
/// dominates the plane map of a large disk. Written here because Debian 12's one multigrid
/// library, hypre's BoomerAMG (libhypre-dev), needs OpenMPI initialised in the process and
/// was no faster on this system (README "Speed notes").
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

namespace manifold_uv {

/// Two right-hand sides (the chart's s and t) stored row by row, so that one sweep through a
/// matrix row serves both.
using BlockVector = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
using RowSparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

struct MultigridOptions {
  /// j (≠ i) is a strong neighbour of i if |a_ij| ≥ θ max_k≠i |a_ik|; only strong
  /// neighbours are aggregated together.
  double strength = 0.25;
  /// The level whose size is at most this is solved by a dense LU.
  int coarsest_size = 100;
  /// At most this many levels, the finest included.
  int max_levels = 20;
  /// The damping of the prolongator's Jacobi smoothing: P = (I − ω D⁻¹ A) P₀ with
  /// ω = prolongator_damping / ρ(D⁻¹ A), ρ bounded by the Gershgorin radius.
  double prolongator_damping = 4.0 / 3.0;
};

/// A hierarchy for a square sparse matrix a (n by n) with a positive diagonal, built once
/// and applied as many times as needed; its V-cycle is deterministic (sequential sweeps in
/// index order, aggregates formed in index order). Meant for M-matrices such as Floater's
/// I − Λ (off-diagonal entries ≤ 0, row sums ≥ 0); others may make the cycle a poor
/// preconditioner but never wrong (the Krylov iteration checks the residual). Cost: setup
/// O(nnz(a)) times the operator complexity (about 1.5 on a triangle mesh), memory alike.
class AggregationMultigrid {
 public:
  /// a is kept by reference and must outlive the hierarchy. Throws InputError for a matrix
  /// that is not square or not compressed or has a diagonal entry that is not
  /// positive and finite (naming the row), std::runtime_error if the coarsest matrix is
  /// singular (a set of unknowns with no tie to a fixed value, e.g. all row sums zero).
  explicit AggregationMultigrid(const RowSparseMatrix& a, const MultigridOptions& options = {});

  /// x ← one V(1,1)-cycle on a x = b from x = 0: forward Gauss–Seidel, the coarse
  /// correction, backward Gauss–Seidel. b, x  n by 2. Cost O(nnz) times the operator
  /// complexity.
  void vcycle(const BlockVector& b, BlockVector& x) const;

  int levels() const { return static_cast<int>(levels_.size()); }
  /// Unknowns of level l (0 the finest).
  int size(int level) const { return static_cast<int>(levels_[level].a->rows()); }
  /// Sum over the levels of nnz(A_l) / nnz(A_0).
  double operator_complexity() const;

 private:
  struct Level {
    const RowSparseMatrix* a;       // the caller's on level 0, coarse_matrices_' below
    Eigen::VectorXd inverse_diagonal;
    RowSparseMatrix prolongator;   // to this level from the next coarser, #rows(a) by #next
    RowSparseMatrix restriction;   // its transpose
    mutable BlockVector x, b, r;   // work space of the cycle (b, x: this level's problem)
  };
  void cycle(int level, const BlockVector& b, BlockVector& x) const;
  std::vector<Level> levels_;
  std::vector<std::unique_ptr<RowSparseMatrix>> coarse_matrices_;
  Eigen::PartialPivLU<Eigen::MatrixXd> coarsest_;
};

/// What a multigrid solve reached.
struct MultigridSolveStats {
  /// BiCGSTAB iterations of each right-hand side ...
  int iterations[2] = {0, 0};
  /// ... the relative residual ||a x − b|| / ||b|| each reached ...
  double residual[2] = {0, 0};
  /// ... and the hierarchy's depth.
  int levels = 0;
};

/// Solves a x = b (a  n by n, b  n by 2) by BiCGSTAB right-preconditioned with one V-cycle
/// of AggregationMultigrid, both columns in lockstep (one pass through the matrix serves
/// both), from guess (n by 2, or empty for zero), until each column's relative residual is
/// at most tolerance. Deterministic bit for bit. Throws InputError for mismatched sizes, a
/// tolerance not in (0, 1) or an iteration limit below 1, std::runtime_error naming the
/// column, the residual reached and the limit if a column does not converge (as on a
/// singular system). Cost per iteration: two V-cycles and two products with a.
Eigen::MatrixX2d solve_multigrid_bicgstab(const RowSparseMatrix& a, const Eigen::MatrixX2d& b,
                                          double tolerance, int max_iterations,
                                          const Eigen::MatrixX2d& guess = Eigen::MatrixX2d(),
                                          MultigridSolveStats* stats = nullptr,
                                          const MultigridOptions& options = {});

}  // namespace manifold_uv
