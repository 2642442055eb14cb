#pragma once
/// \file A canonical system of loops on a closed orientable triangle surface of genus n >= 1:
/// 2n simple loops through one base vertex, meeting only there, that cut the surface into one
/// disk whose boundary reads a1 b1 a1⁻¹ b1⁻¹ … an bn an⁻¹ bn⁻¹ (the side pairing 4k <-> 4k+2,
/// 4k+1 <-> 4k+3 of fundamental_polygon.h). The cut graph starts as the tree–cotree loops of
/// homology_basis.h and is brought into canonical form by the cut-and-paste moves of the
/// classification proof (Lazarus, Pocchiola, Vegter & Verroust 2001): each move cuts the disk
/// along a path between two of its corners and glues it back along a paired side. A move's
/// path runs along edges between interior vertices, the surface refined beside the cut where
/// there are none; every refined triangle remembers the input triangle it lies in. Once the
/// word is canonical, tighten_loops pulls each loop tight without changing the word.
#include <Eigen/Core>
#include <array>
#include <map>
#include <utility>
#include <vector>

#include "manifold_uv/mesh/halfedge_mesh.h"

namespace manifold_uv {

struct CanonicalSchema {
  int genus = 0;
  /// #V' refined vertices: the input vertices first, unchanged, then the added ones (edge
  /// midpoints and triangle centroids) at their places on the input surface.
  std::vector<Eigen::Vector3d> positions;
  /// #T' refined triangles, wound like the input.
  std::vector<std::array<int, 3>> triangles;
  /// #T' the input triangle each refined triangle lies in.
  std::vector<int> triangle_origin;
  /// Every split edge {a < b} and the vertex at its midpoint.
  std::map<std::pair<int, int>, int> midpoints;
  int base_vertex = -1;
  /// 4n sides of the cut disk in boundary order (the disk on their left): side i is the
  /// vertex path of one loop, base to base; side 4k+2 is side 4k reversed, 4k+3 is 4k+1
  /// reversed.
  std::vector<std::vector<int>> sides;
  /// Total length of the 2n loops.
  double loops_length = 0;
  /// Cut-and-paste moves made: merging the corners into one vertex, then making the word
  /// canonical.
  int vertex_moves = 0, word_moves = 0;
  /// Handle slides made once the word was canonical: moves that keep it canonical and shorten
  /// the loops, changing their classes.
  int slide_moves = 0;
  /// Sides replaced by shorter ones in their classes (tighten_loops).
  int tighten_moves = 0;
};

struct CanonicalSchemaOptions {
  /// At most this many handle slides per handle once the word is canonical (0: none): a path
  /// through the disk between two corners replaces a longer side, where the word stays
  /// canonical, the longest gain first. Off by default: slides change the loops' classes, so
  /// the map's marking, and shorter loops did not make better maps (3torus: 16 -> 24 faces in
  /// no chart; anchor: conformal_max 7444 -> 10900).
  int slide_moves = 0;
  /// Passes of tighten_loops over the 4n sides once the word is canonical (0: none). Off by
  /// default: tightening keeps the classes, so the map's marking and harmonic map, and it
  /// moved a corner of the generated genus-2 map across a polygon side (NTorusParameterize.
  /// Genus2EndToEnd). A twisted marking (see canonical_schema) is tightened regardless.
  int tighten_passes = 0;
  /// A side is replaced only by a path shorter than (1 - tighten_margin) times its length.
  double tighten_margin = 1e-3;
  /// From this genus up the greedy loops are made disjoint at once by parallel strands
  /// (one_vertex_system.h) instead of vertex moves, so only the word moves remain: on cheese
  /// (genus 133) the vertex moves grew the surface quadratically (644k triangles, 90 s CPU at
  /// the 1000th move, no end). Below it every mesh keeps its loops bit for bit.
  int one_vertex_min_genus = 17;
};

/// The canonical system of a closed, consistently oriented manifold triangle surface (positions
/// #V by 3, triangles #T, every vertex used; manifoldness is the caller's, as topology analysis
/// checks it). Up to genus 16 a surface of fewer than 2000·n triangles is first subdivided
/// 1 -> 4 (past it the moves' lanes refine where needed); the base's star is refined until the
/// base has 12n + 8 neighbours, so the moves' paths can run along edges. Throws InputError for
/// no triangles, an index out of range, a boundary, genus 0. Up to genus 16, where the loops
/// end over 3 times the greedy system's length (a twisted marking: couplingdown), handle
/// slides and tightening are made and two more bases tried, the shortest loops kept. From
/// genus options.one_vertex_min_genus (17) up there are no vertex moves: the greedy loops are
/// made disjoint by parallel strands (one_vertex_system.h) and only the word moves follow,
/// each taken where the shorter boundary arc between its corners is shortest. Cost O(moves · #T'
/// log #T'); moves grow with the genus and the branching of the tree–cotree cut graph (2 to 100 on
/// the tested meshes), #T' with the refinement the moves need; three times that for a twisted
/// marking.
CanonicalSchema canonical_schema(const std::vector<Eigen::Vector3d>& positions,
                                 const std::vector<std::array<int, 3>>& triangles,
                                 const CanonicalSchemaOptions& options = {});

/// Handle slides on a canonical system: cut-and-paste moves that keep the word canonical but
/// may change the loops' classes (a Dehn twist b -> b a^±1 within a handle, a slide of one
/// handle's loop over another), made only where they shorten the loops. A path along edges
/// through the disk's interior from corner i to corner j replaces a side x whose partner lies
/// across it; of all (i, j, x) whose new word is still a product of commutators, the one that
/// gains most length is made, until none gains more than margin · |x| or `limit` moves are
/// made. The sides are then read again from the first block. Returns the moves (also added to
/// slide_moves). InputError as tighten_loops, and for limit < 0. Cost O(moves · n · #T'
/// log #T' + moves · n⁴).
int slide_handles(CanonicalSchema& schema, int limit, double margin = 1e-3);

/// Shortens the loops without changing the word: side i (from the disk's corner i-1 to its
/// corner i, both at the base) is replaced by the shortest path along edges through the
/// disk's interior between those corners when that is shorter by the margin, and its paired
/// side by the path reversed. In the disk the path is homotopic to the side, and it is simple
/// and disjoint from the other loops, so the result is again a canonical system with the same
/// word, each loop pulled tight on one side and then the other (a cut-and-paste move whose
/// cut piece is the digon between side and path). Each pass tries the 4n sides in order; the
/// passes stop when none shortens. Nothing is refined: a side whose corners have no interior
/// path between them stays. Returns the sides replaced (also added to tighten_moves) and
/// updates loops_length. InputError when the sides are not a canonical system of the surface
/// (4n sides from base to base along edges, paired as above, cutting one disk), for passes < 0
/// or a margin outside [0, 1). Cost O(passes · n · #T' log #T').
int tighten_loops(CanonicalSchema& schema, int passes = 16, double margin = 1e-3);

/// Splits refined edges (vertex pairs, either order; none may lie on a loop) at their
/// midpoints, keeping the sides and the record of splits. InputError for a pair that is not an
/// edge or lies on a loop. Cost O(#T' log #T').
void split_edges(CanonicalSchema& schema, const std::vector<std::array<int, 2>>& edges);

/// The vertices along edge {a, b} of the surface before refinement (or of any earlier state),
/// from a to b, through the midpoints it was split at. O(length).
std::vector<int> edge_chain(const CanonicalSchema& schema, int a, int b);

/// The halfedges of the refined surface (schema.triangles), none flipped. O(#T).
HalfedgeMesh surface_halfedges(const CanonicalSchema& schema);

/// The surface cut open along the loops: a disk over disk vertices, the refined vertices
/// first (their own copies) and then one more copy of a loop vertex per extra side of the
/// disk it lies on.
struct CutDisk {
  /// #D refined vertex of every disk vertex.
  std::vector<int> vertex_of;
  /// #T' the refined triangles over disk vertices.
  std::vector<std::array<int, 3>> triangles;
  /// The boundary loop, counter-clockwise, starting at the base copy where side 0 starts.
  std::vector<int> boundary;
  /// #4n+1 side i runs from boundary[side_start[i]] to boundary[side_start[i+1]] (the
  /// last index is boundary.size(), meaning boundary[0]).
  std::vector<int> side_start;
};

/// O(#T').
CutDisk cut_disk(const CanonicalSchema& schema);

}  // namespace manifold_uv
