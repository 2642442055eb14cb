#pragma once
/// \file A one-vertex system of loops without cut-and-paste vertex moves: the greedy
/// tree–cotree loops of homology_basis.h (tree paths from the base to both ends of each of the
/// 2n generator edges) perturbed into 2n simple loops that meet only at the base (Erickson &
/// Whittlesey 2005; Lazarus, Pocchiola, Vegter & Verroust 2001: "local splits where loops
/// share edges"). Where k loops share a tree edge they run as k parallel strands beside it;
/// at each tree vertex the strands sweep round it, each on the side that keeps the order of
/// the tree's branches (a depth-first tour of the tree in the surface's rotation), so the
/// strands are normal curves that never cross. They leave the tree's vertices off every loop
/// (the base excepted); each generator edge keeps its middle as its loop's step. Every strand
/// has a companion strand just inside it that is no loop (its "phantom"), so that between any
/// two loops run interior vertices for the canonical-word moves' paths. The surface cut along
/// the loops is one disk whose 4n corners are all at the base.
#include <vector>

#include "manifold_uv/topology/canonical_schema.h"

namespace manifold_uv {

/// Refines `schema` (its positions, triangles, triangle_origin and split record; genus and
/// base_vertex given, sides ignored) by the strands of the greedy system through base_vertex
/// and returns the 2n loops as vertex paths from the base back to it, along refined edges.
/// Strands cross input edges at points spaced evenly along them, recorded as a chain of
/// splits, so edge_chain walks every input edge through them; each input triangle is
/// triangulated with its strand segments (convex pieces, ear-clipped without slivers of zero
/// area), every refined triangle keeping its input triangle. A triangle holding two tree edges
/// has its third edge split first, so that no strand enters and leaves a triangle through one
/// edge. Throws InputError for a surface with a boundary or a base vertex out of range.
/// Cost O(#T log #T + S log S) for S strand crossings (about 4n times the tree's depth times
/// half a vertex's valence), O(#T + S) memory.
std::vector<std::vector<int>> one_vertex_loops(CanonicalSchema& schema);

}  // namespace manifold_uv
