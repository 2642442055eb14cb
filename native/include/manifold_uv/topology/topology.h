#pragma once
/// \file Topology analysis, the paper's genus detection: connected components, boundary
/// loops, Euler characteristic, orientability, genus and the manifold that fits each one.
/// Faces wound against their component are re-oriented (the orientation that flips fewer).
#include <optional>
#include <string>
#include <vector>

#include "manifold_uv/atlas/atlas.h"
#include "manifold_uv/mesh/edge_table.h"
#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

/// How boundary loops are capped virtually before choosing a manifold.
enum class CapHoles {
  /// Genus 0 with one or two loops stays plane / cylinder; genus 0 with three or more loops
  /// has all capped (sphere); genus >= 1 has all capped.
  automatic,
  /// Every loop is capped.
  all,
};
/// "auto" or "all"; throws InputError otherwise.
CapHoles cap_holes_from_string(const std::string& word);

struct ComponentTopology {
  int vertices = 0, faces = 0, triangles = 0, edges = 0;
  int euler_characteristic = 0;
  int boundary_loops = 0;
  bool orientable = true;
  /// Empty for a non-orientable component.
  std::optional<int> genus;
  std::optional<ManifoldKind> manifold;
  int holes_capped = 0;
  /// Input polygons of the component, ascending.
  std::vector<int> face_ids;
  /// Each boundary loop as input vertex indices, in the order of the oriented boundary.
  std::vector<std::vector<int>> loops;
};

struct Topology {
  int vertices = 0, faces = 0, triangles = 0, edges = 0;
  int unreferenced_vertices = 0, reoriented_faces = 0, zero_area_faces = 0;
  std::vector<ComponentTopology> components;
  /// #F: component of each input polygon.
  std::vector<int> face_component;
  /// #F: whether the polygon's winding was reversed to agree with its component.
  std::vector<char> flipped;
};

/// Validates the mesh (see validate()) and analyses it. Throws InputError for non-manifold
/// edges (used by three or more faces) or vertices (whose faces form more than one fan),
/// naming them. Cost O(#corners).
Topology analyze(const PolygonMesh& mesh, CapHoles cap_holes = CapHoles::automatic);
/// The same, given the mesh's edge table (build_edge_table(mesh) after validate(mesh)), for
/// callers that go on to build a HalfedgeMesh from it.
Topology analyze(const PolygonMesh& mesh, const EdgeTable& edges, CapHoles cap_holes);

/// A polygon of zero area has area below this fraction of the squared bounding diagonal.
constexpr double kZeroAreaTolerance = 1e-14;

}  // namespace manifold_uv
