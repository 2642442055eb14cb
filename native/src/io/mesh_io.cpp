#include "manifold_uv/io/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "manifold_uv/error.h"

namespace manifold_uv {
namespace {

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError("cannot read '" + path + "': it is a directory, expected a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open '" + path + "': no such file or no permission");
  // One read of the whole file: a stringstream would copy it several times over.
  std::string content;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size > 0) {
    content.resize(static_cast<std::size_t>(size));
    in.seekg(0, std::ios::beg);
    in.read(content.data(), size);
    content.resize(static_cast<std::size_t>(in.gcount()));
  } else {
    // Not seekable (a pipe): read it as a stream.
    in.clear();
    in.seekg(0, std::ios::beg);
    std::ostringstream stream;
    stream << in.rdbuf();
    content = stream.str();
  }
  if (in.bad()) throw InputError("cannot read '" + path + "'");
  return content;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

PolygonMesh read_obj(const std::string& path) { return parse_obj(read_file(path), path); }
PolygonMesh read_off(const std::string& path) { return parse_off(read_file(path), path); }
PolygonMesh read_ply(const std::string& path) { return parse_ply(read_file(path), path); }

PolygonMesh read_mesh(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return read_obj(path);
  if (ext == ".off") return read_off(path);
  if (ext == ".ply") return read_ply(path);
  throw InputError("cannot read '" + path + "': unknown extension '" + ext +
                   "', expected .obj, .off or .ply");
}

}  // namespace manifold_uv
