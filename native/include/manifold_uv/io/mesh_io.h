#pragma once
/// \file Reading and writing meshes. Polygons stay polygons.
#include <string>

#include "manifold_uv/mesh/polygon_mesh.h"

namespace manifold_uv {

/// Reads OBJ, OFF or PLY (ASCII or binary), chosen by the file's extension. Throws InputError
/// for an unreadable or malformed file, naming the file and, where it can, the line or element.
/// The result is not validated (see validate()).
PolygonMesh read_mesh(const std::string& path);

PolygonMesh read_obj(const std::string& path);
PolygonMesh read_off(const std::string& path);
PolygonMesh read_ply(const std::string& path);

/// Parsers over a buffer, for tests and fuzzing; `name` only labels error messages.
PolygonMesh parse_off(const std::string& text, const std::string& name = "<memory>");
PolygonMesh parse_ply(const std::string& bytes, const std::string& name = "<memory>");
PolygonMesh parse_obj(const std::string& text, const std::string& name = "<memory>");

}  // namespace manifold_uv
