#pragma once
/// \file Indexed polygons as they come from a file or from Blender: positions, and faces as
/// runs of corners (Blender's loops). A corner index names one input corner for good, so
/// results computed on triangles or halfedges are written back per corner.
#include <Eigen/Core>
#include <vector>

namespace manifold_uv {

struct PolygonMesh {
  /// #V positions.
  std::vector<Eigen::Vector3d> positions;
  /// #L vertex index of each corner, faces one after another.
  std::vector<int> corner_vertex;
  /// #F+1 offsets into corner_vertex: face f owns corners [face_start[f], face_start[f+1]).
  std::vector<int> face_start{0};

  int vertex_count() const { return static_cast<int>(positions.size()); }
  int face_count() const { return static_cast<int>(face_start.size()) - 1; }
  int corner_count() const { return static_cast<int>(corner_vertex.size()); }
  int face_size(int f) const { return face_start[f + 1] - face_start[f]; }

  /// Appends a polygon given by its vertex indices.
  void add_face(const std::vector<int>& vertices);

  /// From Blender's layout: loop vertices and one size per face.
  static PolygonMesh from_loops(std::vector<Eigen::Vector3d> positions,
                                std::vector<int> loop_vertices, const std::vector<int>& face_sizes);
};

/// Throws InputError unless the mesh is usable: at least one face, every face with three or
/// more corners, indices in range, no vertex twice in one face, finite coordinates.
void validate(const PolygonMesh& mesh);

/// Bounding-box diagonal of the referenced vertices; distances in reports are relative to it.
double bounding_diagonal(const PolygonMesh& mesh);

}  // namespace manifold_uv
