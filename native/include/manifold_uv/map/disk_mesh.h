#pragma once
/// \file A triangulated topological disk as the map stages see it (§5.4): compact vertex
/// numbering, consistently oriented triangles, the boundary loop in order, and the way back to
/// the input (every triangle names its input triangle, every corner its barycentric
/// coordinates there, every vertex made by a split its two parents).
#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "manifold_uv/mesh/polygon_mesh.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv {

struct DiskMesh {
  /// #V positions in space (a split vertex sits at the midpoint of its parents).
  std::vector<Eigen::Vector3d> positions;
  /// #T local vertex indices, all wound the same way; the boundary loop runs the way the
  /// triangles' edges do.
  std::vector<std::array<int, 3>> triangles;
  /// #B the boundary loop in order: boundary[i] -> boundary[i+1] is a triangle edge.
  std::vector<int> boundary;
  /// #V input vertex of each vertex, -1 for a vertex made by splitting an edge.
  std::vector<int> vertex_input;
  /// #V for a vertex made by a split, the two local vertices it is the midpoint of (both
  /// with smaller indices); {-1, -1} for an input vertex.
  std::vector<std::array<int, 2>> vertex_parents;
  /// #T index of each triangle in the triangle list the disk was built from.
  std::vector<int> triangle_input;
  /// #T for each corner, its barycentric coordinates in the input triangle (the identity
  /// rows for a triangle that was not split).
  std::vector<std::array<Eigen::Vector3d, 3>> triangle_bary;

  int vertex_count() const { return static_cast<int>(positions.size()); }
  int triangle_count() const { return static_cast<int>(triangles.size()); }
};

/// Builds a disk from triangles over input vertex indices. positions is indexed by input
/// vertex; only referenced vertices are kept, numbered in the order of their input indices. Throws
/// InputError unless the triangles form one oriented manifold disk: indices in range and
/// distinct within a triangle, no directed edge used twice (faces wound inconsistently or a
/// non-manifold edge), every vertex's triangles one fan, exactly one boundary loop, Euler
/// characteristic 1. Cost O(#T log deg) (deg the largest vertex degree).
DiskMesh make_disk(const std::vector<Eigen::Vector3d>& positions,
                   const std::vector<std::array<int, 3>>& triangles);

/// The disk of a topology component that maps to the plane (genus 0, one boundary loop, no
/// caps), with triangles oriented as the topology says. triangle_input indexes the triangles
/// of cap_holes(mesh, topology, component, triangulation). Throws InputError for any other
/// component.
DiskMesh make_disk(const PolygonMesh& mesh, const Topology& topology, int component,
                   const Triangulation& triangulation);

/// The one-ring of every vertex in the triangles' order (counter-clockwise for
/// counter-clockwise triangles), in compressed rows.
struct VertexStars {
  /// #V+1 offsets: the ring of v is ring[start[v]] ... ring[start[v+1]-1].
  std::vector<int> start;
  /// Neighbours in order. For an interior vertex the triangles are (v, ring[j], ring[j+1])
  /// cyclically; for a boundary vertex the ring is open, starts at the boundary neighbour
  /// after v in the loop and ends at the one before it, and the triangles are
  /// (v, ring[j], ring[j+1]) for j + 1 < ring size.
  std::vector<int> ring;
  /// #V 1 for a boundary vertex.
  std::vector<char> on_boundary;

  int degree(int v) const { return start[v + 1] - start[v]; }
  const int* begin(int v) const { return ring.data() + start[v]; }
  const int* end(int v) const { return ring.data() + start[v + 1]; }
};

/// Rings of a disk built by make_disk (or split_edges). Throws InputError for a directed
/// edge used twice or a vertex whose triangles are not one fan (make_disk relies on it for
/// those checks). Cost O(#T log deg).
VertexStars vertex_stars(const DiskMesh& disk);

/// The input vertices of local vertex v with their weights (a convex combination; one entry
/// of weight 1 for an input vertex), following vertex_parents.
std::vector<std::pair<int, double>> input_combination(const DiskMesh& disk, int v);

/// For each of the input_triangle_count triangles the disk was built from, the local
/// vertices at its three corners (splits keep every input vertex, so a split triangle's
/// corners are found among its pieces' corners); {-1, -1, -1} for a triangle not in the disk.
/// Chart positions per input corner are then uv.row(result[t][k]). Cost O(#T).
std::vector<std::array<int, 3>> input_corner_vertices(const DiskMesh& disk,
                                                      int input_triangle_count);

}  // namespace manifold_uv
