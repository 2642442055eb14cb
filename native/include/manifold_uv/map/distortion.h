#pragma once
/// \file Distortion of a map, per triangle and in summary, as INTERFACES.md "Words" defines
/// it: every mesh triangle against its image triangle (the flat triangle through its
/// corners' images), through the singular values σ1 ≥ σ2 of the mesh → image Jacobian.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "manifold_uv/map/disk_mesh.h"

namespace manifold_uv {

struct TriangleDistortion {
  double mesh_area = 0, image_area = 0;
  /// Singular values of the affine map from the mesh triangle to its image, σ1 ≥ σ2 ≥ 0.
  double sigma1 = 0, sigma2 = 0;
};

/// One triangle: corners in space and their images (points in space too; a chart point
/// (s, t) is (s, t, 0)). Cost O(1).
TriangleDistortion triangle_distortion(const std::array<Eigen::Vector3d, 3>& mesh,
                                       const std::array<Eigen::Vector3d, 3>& image);

struct Distortion {
  /// #T per triangle: r_f = (A_f^image / ΣA^image) / (A_f^mesh / ΣA^mesh) and σ1/σ2
  /// (infinite for a zero-area image); NaN for a zero-area mesh face, which is left out of
  /// every figure.
  std::vector<double> area_ratio, conformal;
  /// Area-weighted RMS of log r_f (0 ideal), and max over f of max(r_f, 1/r_f) (1 ideal).
  double area_rms = 0, area_max = 1;
  /// σ1/σ2: mean weighted by mesh area, and max (1 ideal).
  double conformal_mean = 1, conformal_max = 1;
  /// Sander et al. 2001 L2 and L∞ stretch of the image → mesh map, with the image scaled so
  /// total areas agree (1 ideal, never below).
  double stretch_l2 = 1, stretch_linf = 1;
  /// Faces measured (not zero-area).
  int faces = 0;
};

/// Distortion over triangles given by their mesh corners and image corners (#T each). A mesh
/// face counts as zero-area below zero_area (an absolute area). Cost O(#T).
Distortion distortion(const std::vector<std::array<Eigen::Vector3d, 3>>& mesh,
                      const std::vector<std::array<Eigen::Vector3d, 3>>& image, double zero_area);

/// The same with the mesh triangles as #T vertex triples into positions (#V), so the caller
/// copies no corners; the figures are bit-identical to the overload above. Cost O(#T).
Distortion distortion(const std::vector<Eigen::Vector3d>& positions,
                      const std::vector<std::array<int, 3>>& triangles,
                      const std::vector<std::array<Eigen::Vector3d, 3>>& image, double zero_area);

/// The same against hyperbolic image triangles: image holds Poincaré-disk points (x, y, 0) of
/// one connected copy per triangle. Each image is measured as the flat triangle with the
/// geodesic triangle's hyperbolic side lengths, scaled to its hyperbolic area (π − angle
/// sum), so area ratios use hyperbolic areas and σ1, σ2 the hyperbolic metric. Cost O(#T).
Distortion hyperbolic_distortion(const std::vector<std::array<Eigen::Vector3d, 3>>& mesh,
                                 const std::vector<std::array<Eigen::Vector3d, 3>>& image,
                                 double zero_area);

/// Distortion of a disk's map into a planar chart, uv  #V by 2; zero-area faces are those
/// below kZeroAreaTolerance (topology.h) times the squared bounding diagonal of the disk.
Distortion plane_distortion(const DiskMesh& disk, const Eigen::MatrixX2d& uv);

}  // namespace manifold_uv
