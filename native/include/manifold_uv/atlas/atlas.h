#pragma once
/// \file The atlas of one canonical manifold (§3, §4): charts α_c from the canonical surface
/// to chart co-domains, their inverses, overlaps, transitions ψ_ij = α_j ∘ α_i⁻¹, the
/// partition ν_c and chart adjacency. One subclass per manifold, in a file of its own.
///
/// Canonical points are 3-vectors: on the plane (u, v, 0), the cylinder, the unit sphere,
/// the torus of radii 3/2 and 1, and for the n-holed torus the Poincaré-disk point (x, y, 0),
/// represented inside the central regular 4n-gon. See README "Atlases" for the layouts.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace manifold_uv {

enum class ManifoldKind { plane, cylinder, sphere, torus, n_torus };

/// "plane", "cylinder", "sphere", "torus", "n_torus".
std::string to_string(ManifoldKind kind);
/// Inverse of to_string; throws InputError naming the accepted words.
ManifoldKind manifold_kind_from_string(const std::string& word);

enum class ChartShape { square, disk };

/// A point in one chart's co-domain: the paper's [α_c, (s, t)].
struct ChartPoint {
  int chart;
  Eigen::Vector2d st;
};

/// A point on the manifold: the tuple of its chart points, one per chart holding it, in
/// ascending chart order.
using ManifoldPoint = std::vector<ChartPoint>;

/// Value, first and second derivatives of a map from a chart (s, t) to R^N.
/// d.col(0) = ∂/∂s, d.col(1) = ∂/∂t; dd[0] = ∂²/∂s², dd[1] = ∂²/∂s∂t, dd[2] = ∂²/∂t².
template <int N>
struct ChartJet {
  Eigen::Matrix<double, N, 1> value;
  Eigen::Matrix<double, N, 2> d;
  std::array<Eigen::Matrix<double, N, 1>, 3> dd;
};

/// Value, first and second derivatives of a map from the canonical 3-space to a chart,
/// in the ambient coordinates (an extension off the canonical surface; its derivatives
/// along the surface are what matter). d(k, a) = ∂out_k/∂x_a; dd[k](a, b) = ∂²out_k/∂x_a∂x_b.
struct CanonicalJet {
  Eigen::Vector2d value;
  Eigen::Matrix<double, 2, 3> d;
  std::array<Eigen::Matrix3d, 2> dd;
};

class Atlas {
 public:
  virtual ~Atlas() = default;

  virtual ManifoldKind kind() const = 0;
  /// 0 for plane, cylinder and sphere, 1 for the torus, n for the n-holed torus.
  virtual int genus() const = 0;
  virtual int chart_count() const = 0;
  virtual ChartShape chart_shape(int c) const = 0;

  /// Whether st lies in chart c's co-domain (the closed unit square / disk of §4).
  virtual bool in_chart(int c, const Eigen::Vector2d& st) const = 0;

  /// α_c⁻¹ with derivatives; precondition in_chart(c, st).
  virtual ChartJet<3> chart_to_canonical(int c, const Eigen::Vector2d& st) const = 0;

  /// α_c with derivatives, or nothing where chart c does not hold P. P lies on the canonical
  /// surface (callers project, e.g. normalise onto the sphere, before asking).
  virtual std::optional<CanonicalJet> canonical_to_chart(int c, const Eigen::Vector3d& P) const = 0;

  /// The partition chart ν: the one chart whose partition region holds P (ties broken the same
  /// way every time, so every point is in exactly one).
  virtual int partition_chart(const Eigen::Vector3d& P) const = 0;
  /// Whether st (in chart c) lies in chart c's partition region ν_c, with the same tie rule.
  virtual bool in_partition(int c, const Eigen::Vector2d& st) const = 0;

  /// Charts i and j overlap (U_ij non-empty), i != j.
  virtual bool adjacent(int i, int j) const = 0;

  /// Throws InputError naming c and the valid range 0 .. chart_count() - 1 unless c is in it.
  void require_chart(int c) const;

  /// Proto-blend of §6 in chart c's own coordinates, with derivatives: C^2 or smoother,
  /// positive inside the chart, vanishing with its derivatives on the chart's boundary where
  /// that boundary lies inside the manifold, positive on the manifold's own boundary.
  virtual ChartJet<1> proto_blend(int c, const Eigen::Vector2d& st) const = 0;

  // ---- Derived operations (defaults compose the maps above; subclasses may specialise).

  /// The manifold point of P: every chart that holds it.
  virtual ManifoldPoint manifold_point(const Eigen::Vector3d& P) const;

  /// ψ_ij(st) = α_j(α_i⁻¹(st)) with derivatives, or nothing outside U_ij.
  virtual std::optional<ChartJet<2>> transition(int i, int j, const Eigen::Vector2d& st) const;

  /// §5.2: the point with barycentric coordinates bary in the manifold triangle whose corners
  /// are `corners` in chart c (planar in the chart for plane/cylinder/torus, Gnomonic for the
  /// sphere, Klein–Beltrami for the n-holed torus). Result in chart c's coordinates.
  virtual Eigen::Vector2d triangle_point(int c, const std::array<Eigen::Vector2d, 3>& corners,
                                         const Eigen::Vector3d& bary) const = 0;
  /// Inverse of triangle_point: barycentric coordinates of st in that triangle (they may be
  /// negative when st lies outside it).
  virtual Eigen::Vector3d triangle_barycentric(int c, const std::array<Eigen::Vector2d, 3>& corners,
                                               const Eigen::Vector2d& st) const = 0;
};

/// The atlas of a manifold kind; genus is read only for n_torus (n >= 2).
std::unique_ptr<Atlas> make_atlas(ManifoldKind kind, int genus = 0);

}  // namespace manifold_uv
