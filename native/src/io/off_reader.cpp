// OFF after Geomview's specification: "[ST][C][N][4][n]OFF", the counts "vertices faces [edges]",
// one vertex per line (extra numbers such as normals, colours or texture coordinates are
// skipped), then one face per line, "n i_0 ... i_{n-1}" and an optional colour that is ignored.
// Fewer elements than the counts announce is an error; lines after the last face are ignored.
#include <algorithm>
#include <climits>
#include <string_view>
#include <vector>

#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"
#include "tokens.h"

namespace manifold_uv {
namespace {

using io_detail::is_blank;
using io_detail::parse_integer;
using io_detail::parse_real;
using io_detail::quote;

// Shortest possible vertex line "0 0 0\n" and face line "3 0 1 2\n": a header cannot promise
// more elements than the bytes could hold, so reservations stay within the file's size.
constexpr std::size_t kMinVertexBytes = 6;
constexpr std::size_t kMinFaceBytes = 8;

// Non-comment lines split into tokens, with their line numbers.
class OffLines {
 public:
  OffLines(std::string_view text, std::string name) : cursor_(text), name_(std::move(name)) {}

  // Next line holding a token; false at the end of the text.
  bool next(std::vector<std::string_view>& tokens) {
    std::string_view line;
    while (cursor_.next(line)) {
      tokens.clear();
      const std::size_t hash = line.find('#');
      if (hash != std::string_view::npos) line = line.substr(0, hash);
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && is_blank(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !is_blank(line[i])) ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
      }
      if (!tokens.empty()) return true;
    }
    return false;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ": line " + std::to_string(cursor_.number()) + ": " + what);
  }
  int line() const { return cursor_.number(); }

 private:
  io_detail::LineCursor cursor_;
  std::string name_;
};

struct Header {
  bool homogeneous = false;        // 4OFF: x y z w
  bool dimension_follows = false;  // nOFF: the dimension is the next token
};

// Parses "[ST][C][N][4][n]OFF"; false if the token is no OFF keyword.
bool parse_keyword(std::string_view token, Header& header) {
  if (token.size() < 3 || token.substr(token.size() - 3) != "OFF") return false;
  std::string_view prefix = token.substr(0, token.size() - 3);
  auto take = [&prefix](std::string_view part) {
    if (prefix.substr(0, part.size()) != part) return false;
    prefix.remove_prefix(part.size());
    return true;
  };
  take("ST");
  take("C");
  take("N");
  header.homogeneous = take("4");
  header.dimension_follows = take("n");
  return prefix.empty();
}

int parse_count(const OffLines& lines, std::string_view token, const char* what) {
  long long value = 0;
  if (!parse_integer(token, value))
    lines.fail(std::string("expected the number of ") + what + ", found " + quote(token));
  if (value < 0)
    lines.fail(std::string("the number of ") + what + " is negative (" + std::to_string(value) +
               ")");
  if (value > INT_MAX)
    lines.fail(std::string("the number of ") + what + " (" + std::to_string(value) +
               ") is too large");
  return static_cast<int>(value);
}

}  // namespace

PolygonMesh parse_off(const std::string& text, const std::string& name) {
  OffLines lines(io_detail::without_bom(text), name);
  std::vector<std::string_view> tokens;
  if (!lines.next(tokens))
    throw InputError(name + ": the file is empty; expected the OFF header keyword");

  Header header;
  if (!parse_keyword(tokens[0], header))
    lines.fail("expected the OFF header keyword (OFF, COFF, NOFF, STOFF, 4OFF, ...), found " +
               quote(tokens[0]));
  std::size_t next = 1;
  // The header's remaining tokens may share the keyword's line or follow on later lines.
  auto next_token = [&](const char* what) -> std::string_view {
    while (next >= tokens.size()) {
      if (!lines.next(tokens))
        throw InputError(name + ": the file ends before the " + what + " of the OFF header");
      next = 0;
    }
    return tokens[next++];
  };
  if (next < tokens.size() && tokens[next] == "BINARY")
    lines.fail("binary OFF is not supported; expected an ASCII OFF file");
  if (header.dimension_follows) {
    const std::string_view token = next_token("dimension");
    long long dimension = 0;
    if (!parse_integer(token, dimension) || dimension != 3)
      lines.fail("expected the dimension 3 after the nOFF keyword, found " + quote(token));
  }
  // The counts line: "vertices faces [edges]"; the edge count is not used.
  if (next >= tokens.size()) {
    if (!lines.next(tokens)) throw InputError(name + ": the file ends before the OFF counts line");
    next = 0;
  }
  const std::size_t given = tokens.size() - next;
  if (given < 2 || given > 3)
    lines.fail("expected the counts 'vertices faces edges', found " + std::to_string(given) +
               " numbers");
  const int nv = parse_count(lines, tokens[next], "vertices");
  const int nf = parse_count(lines, tokens[next + 1], "faces");
  if (given == 3) parse_count(lines, tokens[next + 2], "edges");

  PolygonMesh mesh;
  mesh.positions.reserve(std::min<std::size_t>(nv, text.size() / kMinVertexBytes + 1));
  mesh.face_start.reserve(std::min<std::size_t>(nf, text.size() / kMinFaceBytes + 1) + 1);
  // Triangles are the common case; a polygon mesh grows past this once.
  mesh.corner_vertex.reserve(3 * (mesh.face_start.capacity() - 1));
  const std::size_t coordinates = header.homogeneous ? 4 : 3;
  for (int v = 0; v < nv; ++v) {
    if (!lines.next(tokens))
      throw InputError(name + ": the file ends after " + std::to_string(v) + " of the " +
                       std::to_string(nv) + " vertices the header announces");
    if (tokens.size() < coordinates)
      lines.fail("expected " + std::to_string(coordinates) + " coordinates for vertex " +
                 std::to_string(v) + ", found " + std::to_string(tokens.size()));
    double x[4] = {0, 0, 0, 1};
    for (std::size_t k = 0; k < coordinates; ++k)
      if (!parse_real(tokens[k], x[k]))
        lines.fail("coordinate " + std::to_string(k) + " of vertex " + std::to_string(v) +
                   " is not a number: " + quote(tokens[k]));
    if (header.homogeneous && x[3] == 0.0)
      lines.fail("vertex " + std::to_string(v) + " has the homogeneous coordinate 0");
    mesh.positions.emplace_back(x[0] / x[3], x[1] / x[3], x[2] / x[3]);
  }

  std::vector<int> corners;
  for (int f = 0; f < nf; ++f) {
    if (!lines.next(tokens))
      throw InputError(name + ": the file ends after " + std::to_string(f) + " of the " +
                       std::to_string(nf) + " faces the header announces");
    long long n = 0;
    if (!parse_integer(tokens[0], n))
      lines.fail("expected the corner count of face " + std::to_string(f) + ", found " +
                 quote(tokens[0]));
    if (n < 3)
      lines.fail("face " + std::to_string(f) + " has " + std::to_string(n) +
                 " corners; a polygon needs at least 3");
    if (n > nv)
      lines.fail("face " + std::to_string(f) + " lists " + std::to_string(n) +
                 " corners but the mesh has only " + std::to_string(nv) + " vertices");
    if (tokens.size() < static_cast<std::size_t>(n) + 1)
      lines.fail("expected " + std::to_string(n) + " vertex indices for face " + std::to_string(f) +
                 ", found " + std::to_string(tokens.size() - 1));
    corners.clear();
    for (long long k = 1; k <= n; ++k) {
      long long index = 0;
      if (!parse_integer(tokens[k], index))
        lines.fail("corner " + std::to_string(k - 1) + " of face " + std::to_string(f) +
                   " is not a vertex index: " + quote(tokens[k]));
      if (index < 0 || index >= nv)
        lines.fail("face " + std::to_string(f) + " uses vertex " + std::to_string(index) +
                   "; expected 0 <= index < " + std::to_string(nv));
      corners.push_back(static_cast<int>(index));
    }
    // Numbers after the index list are the face's colour.
    mesh.add_face(corners);
  }
  // Content after the announced faces is ignored, as Geomview and CGAL do: CGAL's own prim.off
  // lists an eighth face under a header announcing seven.
  return mesh;
}

}  // namespace manifold_uv
