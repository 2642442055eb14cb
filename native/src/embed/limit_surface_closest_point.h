#pragma once
// Closest points on the limit surface: a kd-tree over samples of every patch piece seeds a
// projected Newton descent on the piece, continued on neighbouring pieces when the foot point
// stops on a piece's edge.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "limit_surface_impl.h"

namespace manifold_uv {

class ClosestPointIndex {
 public:
  /// Builds every patch and the sample tree. Cost O(#F * samples per face).
  explicit ClosestPointIndex(const LimitSurface::Impl& surface);
  ~ClosestPointIndex();

  ClosestPoint query(const Eigen::Vector3d& point) const;

  /// A piece is a face (quad, Loop triangle) or one quadrangulated sub-face of an n-gon, with
  /// local coordinates (s, t) in the unit square or the unit triangle.
  struct Piece {
    int face;
    int sub;  // -1: the piece is the whole face
    bool triangle;
    Eigen::Vector2d origin;  // Bfr (u, v) = origin + scale * (s, t)
    double scale;
  };

 private:
  struct Descent {
    int piece;
    Eigen::Vector2d st;
    double distance;
    bool on_edge;
  };
  Descent descend(int piece, Eigen::Vector2d st, const Eigen::Vector3d& point) const;
  int nearest_sample_of_piece(int piece, const Eigen::Vector3d& point) const;

  const LimitSurface::Impl& surface_;
  std::vector<Piece> pieces_;
  /// #F + 1 offsets of each face's pieces.
  std::vector<int> face_pieces_;
  /// Faces sharing a vertex with each face (itself included), CSR.
  std::vector<int> neighbour_start_, neighbours_;
  /// Samples: position, piece and local coordinates; #pieces + 1 offsets.
  std::vector<Eigen::Vector3d> sample_position_;
  std::vector<Eigen::Vector2d> sample_st_;
  std::vector<int> sample_piece_, piece_samples_;
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace manifold_uv
