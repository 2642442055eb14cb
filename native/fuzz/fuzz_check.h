#pragma once
// What every fuzz target checks once its parser has produced a mesh.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"

namespace manifold_uv::fuzz {

/// Parses `bytes`, validates the mesh and checks that a valid mesh survives write_obj and a read
/// back bit-exactly. InputError is the expected answer to bad input; anything else escapes and
/// libFuzzer reports it as a crash.
template <typename Parse>
int check(const std::uint8_t* data, std::size_t size, Parse parse) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  PolygonMesh mesh;
  try {
    mesh = parse(bytes);
    validate(mesh);
  } catch (const InputError& e) {
    if (std::strlen(e.what()) == 0) std::abort();  // every error names its problem
    return 0;
  }
  const PolygonMesh back = parse_obj(format_obj(mesh), "round trip");
  const bool same = back.corner_vertex == mesh.corner_vertex &&
                    back.face_start == mesh.face_start &&
                    back.positions.size() == mesh.positions.size() &&
                    std::memcmp(back.positions.data(), mesh.positions.data(),
                                mesh.positions.size() * sizeof(mesh.positions[0])) == 0;
  if (!same) {
    std::fprintf(stderr, "write_obj round trip changed the mesh\n");
    std::abort();
  }
  return 0;
}

}  // namespace manifold_uv::fuzz
