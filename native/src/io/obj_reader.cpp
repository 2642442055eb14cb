// OBJ through tinyobjloader (triangulate = false), with guards around its known weaknesses on
// hostile input: its number parser is not correctly rounded and reads junk as 0, atoi wraps
// huge indices into relative ones, relative indices may reach before the first vertex, faces
// with fewer than three corners vanish with only a warning, and 't' tag lines allocate up to
// 8192 values each. So this file scans the lines itself as tinyobjloader splits them, parses
// positions exactly, checks every index, hands tinyobjloader only the 'v' and 'f' lines (the
// others blanked, line numbers kept) and cross-checks the faces it returns (whose sizes it
// stores modulo 256).
#include <tiny_obj_loader.h>

#include <climits>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"
#include "tokens.h"

namespace manifold_uv {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }

// Words separated by spaces and tabs, as tinyobjloader separates them.
std::vector<std::string_view> split_words(std::string_view text) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_space(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !is_space(text[i])) ++i;
    if (i > start) words.push_back(text.substr(start, i - start));
  }
  return words;
}

struct FaceLine {
  int line;
  std::vector<int> corners;  // 0-based vertex indices, relative ones resolved
};

// The first line of tinyobjloader's message, without its trailing punctuation.
std::string first_line(const std::string& message) {
  std::string line = message.substr(0, message.find('\n'));
  while (!line.empty() && (line.back() == '.' || line.back() == ' ')) line.pop_back();
  return line;
}

}  // namespace

PolygonMesh parse_obj(const std::string& text, const std::string& name) {
  PolygonMesh mesh;
  std::vector<FaceLine> faces;
  std::string filtered;  // what tinyobjloader sees
  filtered.reserve(text.size());

  // Without the byte order mark, the first 'v' line would go unrecognised and every index shift.
  io_detail::LineCursor cursor(io_detail::without_bom(text));
  std::string_view line;
  auto fail = [&](const std::string& what) -> void {
    throw InputError(name + ": line " + std::to_string(cursor.number()) + ": " + what);
  };
  while (cursor.next(line)) {
    // tinyobjloader reads each line as a C string.
    line = line.substr(0, line.find('\0'));
    std::size_t start = 0;
    while (start < line.size() && is_space(line[start])) ++start;
    const std::string_view body = line.substr(start);
    const bool is_vertex = body.size() > 1 && body[0] == 'v' && is_space(body[1]);
    const bool is_face = body.size() > 1 && body[0] == 'f' && is_space(body[1]);
    if (is_vertex) {
      const std::vector<std::string_view> words = split_words(body.substr(2));
      const int v = mesh.vertex_count();
      if (words.size() < 3)
        fail("expected 3 coordinates for vertex " + std::to_string(v) + ", found " +
             std::to_string(words.size()));
      double x[3];
      for (int k = 0; k < 3; ++k)
        if (!io_detail::parse_real(words[k], x[k]))
          fail("coordinate " + std::to_string(k) + " of vertex " + std::to_string(v) +
               " is not a number: " + io_detail::quote(words[k]));
      // Numbers after the third are a weight or a colour.
      mesh.positions.emplace_back(x[0], x[1], x[2]);
    } else if (is_face) {
      const std::vector<std::string_view> words = split_words(body.substr(2));
      const int f = static_cast<int>(faces.size());
      if (words.size() < 3)
        fail("face " + std::to_string(f) + " has " + std::to_string(words.size()) +
             " corners; a polygon needs at least 3");
      FaceLine face{cursor.number(), {}};
      for (std::size_t k = 0; k < words.size(); ++k) {
        const std::string_view index_text = words[k].substr(0, words[k].find('/'));
        long long index = 0;
        if (!io_detail::parse_integer(index_text, index) || index == 0 || index < INT_MIN ||
            index > INT_MAX)
          fail("corner " + std::to_string(k) + " of face " + std::to_string(f) +
               " is not a vertex index (1-based, or negative to count back): " +
               io_detail::quote(words[k]));
        // A negative index counts back from the last vertex read so far.
        const long long resolved = index > 0 ? index - 1 : mesh.vertex_count() + index;
        if (resolved < 0)
          fail("corner " + std::to_string(k) + " of face " + std::to_string(f) + " uses index " +
               std::to_string(index) + ", which reaches before the first vertex");
        face.corners.push_back(static_cast<int>(resolved));
      }
      faces.push_back(std::move(face));
    }
    if (is_vertex || is_face) filtered.append(line);
    filtered.push_back('\n');
  }
  const int nv = mesh.vertex_count();
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::size_t k = 0; k < faces[f].corners.size(); ++k)
      if (faces[f].corners[k] >= nv)
        throw InputError(name + ": line " + std::to_string(faces[f].line) + ": corner " +
                         std::to_string(k) + " of face " + std::to_string(f) + " uses vertex " +
                         std::to_string(faces[f].corners[k] + 1) + " (1-based) but the file has " +
                         std::to_string(nv) + " vertices");

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream stream(filtered);
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, nullptr,
                                   /*triangulate=*/false);
  if (!ok || !err.empty())
    throw InputError(name + ": " + (err.empty() ? std::string("unreadable OBJ") : first_line(err)));

  // The scan above and tinyobjloader must agree; a disagreement is a bug here, not bad input.
  auto disagree = [&](const std::string& what) {
    throw std::logic_error(name + ": the OBJ scan and tinyobjloader disagree on " + what);
  };
  if (attrib.vertices.size() != 3 * mesh.positions.size()) disagree("the vertex count");
  std::size_t f = 0;
  for (const tinyobj::shape_t& shape : shapes) {
    std::size_t corner = 0;
    // tinyobjloader keeps face sizes in an unsigned char: 256 corners come back as 0.
    for (const unsigned char stored : shape.mesh.num_face_vertices) {
      if (f >= faces.size() || faces[f].corners.size() % 256 != stored)
        disagree("the size of face " + std::to_string(f));
      const std::size_t size = faces[f].corners.size();
      for (std::size_t k = 0; k < size; ++k, ++corner)
        if (corner >= shape.mesh.indices.size() ||
            shape.mesh.indices[corner].vertex_index != faces[f].corners[k])
          disagree("corner " + std::to_string(k) + " of face " + std::to_string(f));
      mesh.add_face(faces[f].corners);
      ++f;
    }
  }
  if (f != faces.size()) disagree("the face count");
  return mesh;
}

}  // namespace manifold_uv
