#pragma once
/// \file Reading and writing meshes. Polygons stay polygons.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

/// Reads OBJ, OFF or PLY (ASCII or binary), chosen by the file's extension. Throws InputError
/// for an unreadable or malformed file, naming the file and, where it can, the line or element.
/// The result is not validated (see validate()).
PolygonMesh read_mesh(const std::string& path);

/// OBJ: `v` positions (parsed exactly; extra numbers such as colours ignored) and `f` polygons
/// of any size, 1-based or negative (relative) indices, every object and group merged; other
/// statements ignored. Through tinyobjloader, every index checked. Cost O(file size).
PolygonMesh read_obj(const std::string& path);
/// OFF and its variants ([ST][C][N][4][n]OFF): per-vertex extras and face colours skipped,
/// `#` comments, any blank lines. Errors name the line. Cost O(file size).
PolygonMesh read_off(const std::string& path);
/// PLY: ascii, binary_little_endian, binary_big_endian; vertex x, y, z of any scalar type, face
/// list vertex_indices (or vertex_index) of any count and index type, everything else skipped.
/// Errors name the element and its index. Cost O(file size).
PolygonMesh read_ply(const std::string& path);

/// Parsers over a buffer, for tests and fuzzing; `name` only labels error messages.
PolygonMesh parse_off(const std::string& text, const std::string& name = "<memory>");
PolygonMesh parse_ply(const std::string& bytes, const std::string& name = "<memory>");
PolygonMesh parse_obj(const std::string& text, const std::string& name = "<memory>");

/// Writes `mesh` as OBJ: one `v` per position and one `f` per polygon; with `corner_uv`
/// (#L texture coordinates, one per corner) also one `vt` per corner and faces `f v/vt ...`.
/// Numbers are the shortest decimal that reads back bit-exactly (std::to_chars), so the file
/// is the same byte for byte on every run and in every locale. Throws InputError if the file
/// cannot be written or corner_uv has the wrong size. Cost O(#V + #L).
void write_obj(const std::string& path, const PolygonMesh& mesh,
               const std::vector<Eigen::Vector2d>* corner_uv = nullptr);

/// The text write_obj() writes.
std::string format_obj(const PolygonMesh& mesh,
                       const std::vector<Eigen::Vector2d>* corner_uv = nullptr);

}  // namespace manifold_uv
