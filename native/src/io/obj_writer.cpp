#include <charconv>
#include <fstream>

#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"

namespace manifold_uv {
namespace {

// Shortest round-trip decimal: locale-free, unlike printf's %g.
void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void append_index(std::string& out, long long value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace

std::string format_obj(const PolygonMesh& mesh, const std::vector<Eigen::Vector2d>* corner_uv) {
  if (corner_uv && static_cast<int>(corner_uv->size()) != mesh.corner_count())
    throw InputError("write_obj: got " + std::to_string(corner_uv->size()) +
                     " corner texture coordinates, expected one per corner (" +
                     std::to_string(mesh.corner_count()) + ")");
  if (static_cast<int>(mesh.face_start.size()) < 1 || mesh.face_start.front() != 0 ||
      mesh.face_start.back() != mesh.corner_count())
    throw InputError("write_obj: the face offsets do not cover the " +
                     std::to_string(mesh.corner_count()) + " corners");
  std::string out = "# manifold_uv\n";
  for (const Eigen::Vector3d& p : mesh.positions) {
    out += "v";
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      append_number(out, p[k]);
    }
    out += '\n';
  }
  if (corner_uv)
    for (const Eigen::Vector2d& uv : *corner_uv) {
      out += "vt ";
      append_number(out, uv.x());
      out += ' ';
      append_number(out, uv.y());
      out += '\n';
    }
  for (int f = 0; f < mesh.face_count(); ++f) {
    if (mesh.face_size(f) < 1)
      throw InputError("write_obj: face " + std::to_string(f) + " has no corners");
    out += "f";
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k) {
      const int v = mesh.corner_vertex[k];
      if (v < 0 || v >= mesh.vertex_count())
        throw InputError("write_obj: face " + std::to_string(f) + " uses vertex " +
                         std::to_string(v) + "; expected 0 <= index < " +
                         std::to_string(mesh.vertex_count()));
      out += ' ';
      append_index(out, v + 1LL);
      if (corner_uv) {
        out += '/';
        append_index(out, k + 1LL);
      }
    }
    out += '\n';
  }
  return out;
}

void write_obj(const std::string& path, const PolygonMesh& mesh,
               const std::vector<Eigen::Vector2d>* corner_uv) {
  const std::string text = format_obj(mesh, corner_uv);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError("cannot write '" + path + "': cannot create the file");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw InputError("cannot write '" + path + "': writing failed");
}

}  // namespace manifold_uv
