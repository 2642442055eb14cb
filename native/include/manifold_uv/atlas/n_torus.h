#pragma once
/// \file The atlas of the n-holed torus (§4.5): 2n + 2 charts on the regular hyperbolic 4n-gon
/// of fundamental_polygon.h. Chart 0 is the inside chart (a disk of radius ½), charts 1…2n the
/// edge charts e_0…e_{2n−1} ([−½,½]², e_j covers edges 4k + (j mod 2) and 4k + 2 + (j mod 2),
/// k = ⌊j/2⌋, glued across its line s = 0), chart 2n+1 the corner chart (a disk of radius ½
/// split into 4n wedges, one per corner, in the order of the corner cycle). Every chart map is
/// piecewise an LFT, so transitions are exact LFTs with exact derivatives. Layout, scales and
/// their derivation: docs/n_torus_atlas.md.
#include <memory>
#include <vector>

#include "manifold_uv/atlas/atlas.h"
#include "manifold_uv/atlas/fundamental_polygon.h"

namespace manifold_uv {

/// The atlas of the genus-n surface (genus >= 2, else InputError).
std::unique_ptr<Atlas> make_n_torus_atlas(int genus);

class NTorusAtlas : public Atlas {
 public:
  /// genus >= 2, else InputError. Construction samples each chart once to list its LFT pieces
  /// and the charts it overlaps: O(n²) · 10⁴ LFT evaluations (a few ms to 0.1 s).
  explicit NTorusAtlas(int genus);

  ManifoldKind kind() const override { return ManifoldKind::n_torus; }
  int genus() const override { return polygon_.genus(); }
  int chart_count() const override { return 2 * polygon_.genus() + 2; }
  ChartShape chart_shape(int c) const override;
  bool in_chart(int c, const Eigen::Vector2d& st) const override;
  /// The representative inside the central polygon (z = 0), with derivatives. O(1) plus the
  /// reduction where the chart reaches past the polygon.
  ChartJet<3> chart_to_canonical(int c, const Eigen::Vector2d& st) const override;
  /// P is reduced into the polygon first (any point of the open disk is accepted; P.z must be 0).
  /// Derivatives are with respect to (x, y); those with respect to z are 0. O(copies of the
  /// polygon the chart reaches).
  std::optional<CanonicalJet> canonical_to_chart(int c, const Eigen::Vector3d& P) const override;
  int partition_chart(const Eigen::Vector3d& P) const override;
  bool in_partition(int c, const Eigen::Vector2d& st) const override;
  bool adjacent(int i, int j) const override;
  /// (1 − 4|st|²)⁴ on the disks, (1 − 4s²)⁴ (1 − 4t²)⁴ on the squares: C³ across the chart
  /// boundary, where it vanishes with its first three derivatives (the surface has no boundary).
  ChartJet<1> proto_blend(int c, const Eigen::Vector2d& st) const override;
  ManifoldPoint manifold_point(const Eigen::Vector3d& P) const override;
  /// One LFT: the source piece at st composed with the destination piece.
  std::optional<ChartJet<2>> transition(int i, int j, const Eigen::Vector2d& st) const override;
  /// §5.2 in the chart's own Poincaré frame z = scale · st (one LFT for all three corners, so a
  /// triangle across a polygon edge stays connected), combined linearly in the Klein model.
  Eigen::Vector2d triangle_point(int c, const std::array<Eigen::Vector2d, 3>& corners,
                                 const Eigen::Vector3d& bary) const override;
  Eigen::Vector3d triangle_barycentric(int c, const std::array<Eigen::Vector2d, 3>& corners,
                                       const Eigen::Vector2d& st) const override;

  // ---- The layout, for tests, documentation and the map stage.

  const FundamentalPolygon& polygon() const { return polygon_; }
  int inside_chart() const { return 0; }
  int corner_chart() const { return 2 * polygon_.genus() + 1; }
  /// Edge chart (1 + j) of polygon edge i: j = 2⌊i/4⌋ + (i mod 2).
  int edge_chart(int edge) const;
  /// The polygon edge that chart c's half s < 0 (right = false) or s >= 0 (right = true) lies on.
  int chart_edge(int c, bool right) const;
  /// The polygon corner of corner-chart wedge w (wedge 0 centred on the negative real axis,
  /// wedges clockwise, each of angle ω): the corner cycle.
  int wedge_corner(int w) const { return wedge_corner_[w]; }
  /// Wedge of the corner chart holding st (ties go to the lower angle index).
  int wedge(const Eigen::Vector2d& st) const;
  /// The LFT piece of chart c at st that maps into the central polygon (eqs. 35, 39, 44
  /// followed by the reduction where the piece leaves the polygon).
  Lft chart_piece(int c, const Eigen::Vector2d& st) const;
  /// The single LFT taking chart c onto one connected copy of its image in the disk (the
  /// tiling's universal cover): S(μ), S(e^{iaω})T(γ)S(λ), S(e^{iω/2})T(Ω)S(δ).
  const Lft& chart_cover(int c) const { return cover_[c]; }
  /// Chart c's extended frame is all of its Poincaré frame, st with scale · |st| < 1 (scale:
  /// edge_scale() or disk_scale()), taken by chart_cover(c) onto the whole disk: past the
  /// window it is the universal cover seen from the chart. A triangle held by no window still
  /// has a positive geodesic copy there (triangle_point works on it unchanged).
  /// extended_to_canonical: the representative in the central polygon of the frame's point st.
  /// InputError unless c is a chart and st lies in the frame. O(reduction steps).
  Eigen::Vector3d extended_to_canonical(int c, const Eigen::Vector2d& st) const;
  /// The LFT carrying chart c's extended frame near st into chart d's coordinates, where d's
  /// window holds that point (nothing where it does not): exact, holomorphic, so a triangle
  /// parametrised in c's frame keeps its parametrisation in d. InputError as above, or for d
  /// out of range. O(reduction steps + pieces of d).
  std::optional<Lft> extended_to_chart(int c, const Eigen::Vector2d& st, int d) const;
  /// The same from the disk itself: the LFT carrying the neighbourhood of z (any copy of the
  /// polygon, |z| < 1) into chart d's coordinates where d's window holds z's point, nothing
  /// where it does not. InputError for |z| ≥ 1 or d out of range. O(reduction steps + pieces).
  std::optional<Lft> disk_to_chart(Complex z, int d) const;
  /// Scale of the edge charts, λ = 7/8 (eq. 39).
  double edge_scale() const { return edge_scale_; }
  /// Scale μ = δ of the inside and corner charts (eqs. 35, 44): both are hyperbolic disks of
  /// radius 0.98 · inradius (just inside the injectivity radius at the centre and the corner),
  /// past β at ρ/2, ρ the corner distance.
  double disk_scale() const { return disk_scale_; }
  /// Half-width s of the edge charts' partition squares (eq. 45): their corners meet at β.
  double partition_half_width() const { return partition_half_width_; }

 private:
  void check_chart(int c) const;
  // The inverse piece of chart c that takes z (in the polygon) into the chart, or nothing.
  // b: bucket(z) when already known.
  std::optional<Lft> chart_lift(int c, Complex z, int b = -1) const;
  // Polar half-sector of the polygon holding z, 0…8n−1.
  int bucket(Complex z) const;

  FundamentalPolygon polygon_;
  double edge_scale_, disk_scale_, partition_half_width_;
  std::vector<int> wedge_corner_;
  std::vector<Lft> cover_;         // also eq. 35 and eq. 39's c < 0 half
  std::vector<Lft> right_pieces_;  // eq. 39's c >= 0 half, per edge chart
  std::vector<Lft> wedge_pieces_;  // eq. 44, per corner-chart wedge
  // Per chart: the inverses of its LFT pieces, and per polar half-sector of the polygon the
  // pieces whose images reach it.
  std::vector<std::vector<Lft>> pieces_;
  std::vector<std::vector<std::vector<int>>> bucket_pieces_;
  std::vector<std::vector<bool>> adjacent_;
};

}  // namespace manifold_uv
