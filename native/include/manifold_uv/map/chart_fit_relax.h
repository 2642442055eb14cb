#pragma once
/// \file The chart fit of the n-holed torus map: moving the input vertices so that every
/// triangle's connected copy lies whole in one window of the 2n + 2 charts (atlas/n_torus.h),
/// without folding any. A face held by no chart gets no chart coordinates, so no texture
/// (INTERFACES.md, muv_blend_<c>). The faces in question are needles: hyperbolic diameter 1 to
/// 4 against chart windows of inscribed diameter 1.9 (edge squares) to 3.9 (inside and corner
/// disks), mostly where coarse meshes' long triangles cross an edge midpoint.
///
/// Two stages, each of which keeps the map a bijection:
///  1. Stiffened springs: the edges of the faces held by no chart get their weights multiplied
///     by exp(min(gain · excess, max_log_step)) (excess: how far the best chart misses the face,
///     a hyperbolic length), and the same equivariant harmonic problem (hyperbolic_harmonic_map.h)
///     is re-solved from the last map. Any positive symmetric weights give an embedding at the
///     minimum; a round is kept only if it folds nothing and lowers the count.
///  2. Vertex moves: a corner of a face held by no chart, or the far corner of a face across one
///     of its sides (which can make room), is moved (small steps every way, towards the opposite
///     side's geodesic midpoint, towards the centre of a chart that nearly holds the face) when
///     all faces round it stay positive, their smallest angle does not fall below a floor, and
///     fewer of them miss every chart, or as many with less excess. With the deck
///     transformations fixed, a map whose triangles are all positive is a branched cover of
///     degree 1 (the areas still sum to 4π(n − 1)), so a bijection.
/// A start that folds a triangle is left as it is (the map's verdict reports it).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "manifold_uv/atlas/hyperbolic.h"
#include "manifold_uv/atlas/n_torus.h"
#include "manifold_uv/map/hyperbolic_harmonic_map.h"

namespace manifold_uv {

/// How far the connected triangle copy z (three Poincaré points) lies outside chart c's window,
/// as a hyperbolic length: the copy is moved by the deck transformation that takes its Klein
/// centroid to the chart's copy of it and read through the chart's single cover LFT (st); in the
/// chart's Poincaré frame w = scale · st (scale μ for the disks, λ for the squares) the result is
/// the largest 2 artanh(scale · |st|) − 2 artanh(scale / 2) over the corners, |st| the Euclidean
/// norm on the disks and the max norm on the squares. ≤ 0 exactly when the chart holds the
/// triangle whole (st then holds the corners' chart coordinates); +∞ when the chart does not
/// reach the centroid. O(chart pieces).
double n_torus_chart_excess(const NTorusAtlas& atlas, const std::array<Complex, 3>& z, int c,
                            std::array<Eigen::Vector2d, 3>& st);

/// The smallest excess over all charts, and in chart (if given) the chart that attains it.
/// O(#charts · chart pieces).
double n_torus_chart_excess(const NTorusAtlas& atlas, const std::array<Complex, 3>& z,
                            int* chart = nullptr);

struct ChartFitOptions {
  /// Stage 1: harmonic re-solves at most (each a few Newton steps) ...
  int stiffen_rounds = 16;
  /// ... a face's excess (hyperbolic) times this is the log of its edges' weight factor per
  /// round ...
  double excess_gain = 5;
  /// ... at most this (factor 1.42; with 0.69, factor 2, anchor kept fewer rounds and its
  /// conformal distortion's maximum rose 9120 against 7444).
  double max_log_step = 0.35;
  /// Stage 2: sweeps over the faces held by no chart at most ...
  int move_passes = 30;
  /// ... and a move may lower the smallest corner angle round the vertex to this (radians), or
  /// keep it where it was lower.
  double min_angle = 0.1;
  /// A move's score sums max(0, excess + slack) round the vertex, so that moves which give held
  /// neighbours room count too.
  double slack = 0.05;
  /// A face counts as held when its excess is at most −margin: the outputs move
  /// each copy into the central polygon afterwards, whose round-off must not push a corner out.
  double margin = 1e-6;
};

struct ChartFitReport {
  /// Faces held by no chart before and after.
  int without_chart_before = 0, without_chart = 0;
  /// Stage 1: rounds solved and kept, their Newton steps.
  int rounds_tried = 0, rounds_kept = 0, newton_iterations = 0;
  /// Stage 2: vertex moves made.
  int vertex_moves = 0;
};

/// Fits the map's triangles into the atlas's chart windows (see the file comment).
///   triangles    #T by 3 vertex indices (oriented, closed, genus of the atlas)
///   edges        the lifted edges as n_torus_map() builds them: for t = 0…#T−1, k = 0…2, one
///                edge (v_k, v_{k+1}) where v_k < v_{k+1}, in that order, its lift taking
///                p[v_{k+1}] next to p[v_k] in triangle t's copy, its weight > 0; updated (the
///                kept round's lifts and weights)
///   corner_lift  #T per triangle the lifts of corners 1, 2 into its copy (corner 0 at p[v_0]);
///                updated with the kept round's moves
///   p            #V Poincaré points in the open disk, a map folding no triangle; updated
/// Throws InputError for sizes that do not match, an index out of range, an edge list not in
/// that order or a point outside the open disk. Cost: #T · #charts chart tests per round,
/// stage 1's Newton solves (one sparse Cholesky of 2·#V unknowns per step), stage 2's moves
/// O(passes · faces without chart · vertex degree · candidates).
ChartFitReport chart_fit_relax(const NTorusAtlas& atlas,
                               const std::vector<std::array<int, 3>>& triangles,
                               std::vector<LiftedEdge>& edges,
                               std::vector<std::array<Lft, 2>>& corner_lift,
                               std::vector<Complex>& p, const ChartFitOptions& options = {});

}  // namespace manifold_uv
