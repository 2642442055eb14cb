// Every OFF and PLY mesh of CGAL's data/meshes reads, with the counts its header announces and
// the vertex and triangle counts of the independent census.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io_test_util.h"
#include "manifold_uv/io/mesh_io.h"

namespace manifold_uv {
namespace {

// Extracts the archive on first use (tests/cgal_data.py); throws if that fails.
std::string cgal_meshes_dir() {
  const std::string command = "/usr/bin/python3 -c \"import sys; sys.path.insert(0, '" +
                              std::string(MANIFOLD_UV_TEST_DATA) +
                              "/..'); import cgal_data; print(cgal_data.meshes_dir())\"";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return "";
  std::string out;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pclose(pipe);
  if (status != 0) return "";
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::vector<std::filesystem::path> cgal_meshes() {
  static const std::vector<std::filesystem::path> files = [] {
    std::vector<std::filesystem::path> found;
    const std::string dir = cgal_meshes_dir();
    if (dir.empty() || !std::filesystem::is_directory(dir)) return found;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".off" || ext == ".ply") found.push_back(entry.path());
    }
    std::sort(found.begin(), found.end());
    return found;
  }();
  return files;
}

// The counts a header announces, read here independently of the readers: for OFF the first
// two numbers after the keyword, for PLY the "element vertex/face N" lines.
std::pair<long, long> header_counts(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  if (path.extension() == ".ply") {
    long nv = -1, nf = 0;
    while (std::getline(in, line) && line.rfind("end_header", 0) != 0) {
      std::istringstream words(line);
      std::string keyword, name;
      long count = 0;
      if (words >> keyword >> name >> count && keyword == "element") {
        if (name == "vertex") nv = count;
        if (name == "face") nf = count;
      }
    }
    return {nv, nf};
  }
  std::vector<std::string> tokens;
  while (tokens.size() < 3 && std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string word;
    while (words >> word) tokens.push_back(word);
  }
  if (tokens.size() < 3 || tokens[0].find("OFF") == std::string::npos) return {-1, -1};
  return {std::stol(tokens[1]), std::stol(tokens[2])};
}

struct CensusRow {
  long vertices = -1, triangles = -1;
};

std::map<std::string, CensusRow> census() {
  std::map<std::string, CensusRow> rows;
  std::ifstream in(std::string(MANIFOLD_UV_SHARED_DIR) + "/data/cgal_meshes_census.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string file, vertices, triangles;
    std::getline(fields, file, '\t');
    std::getline(fields, vertices, '\t');
    std::getline(fields, triangles, '\t');
    if (vertices == "-" || triangles == "-") continue;
    rows[file] = {std::stol(vertices), std::stol(triangles)};
  }
  return rows;
}

TEST(CgalMeshes, ArchiveIsThere) {
  ASSERT_TRUE(std::filesystem::exists("/usr/share/doc/libcgal-dev/data.tar.gz"))
      << "CGAL's data archive is missing: install Debian's libcgal-demo";
  // 138 OFF and 3 PLY files in Debian 12's libcgal-demo.
  EXPECT_GE(cgal_meshes().size(), 141u) << "the meshes were not extracted";
}

TEST(CgalMeshes, EveryMeshReadsWithItsHeaderCounts) {
  const auto files = cgal_meshes();
  ASSERT_FALSE(files.empty());
  int read = 0;
  for (const auto& path : files) {
    SCOPED_TRACE(path.filename().string());
    PolygonMesh mesh;
    try {
      mesh = read_mesh(path.string());
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    const auto [nv, nf] = header_counts(path);
    EXPECT_EQ(mesh.vertex_count(), nv);
    EXPECT_EQ(mesh.face_count(), nf);
    for (int f = 0; f < mesh.face_count(); ++f) ASSERT_GE(mesh.face_size(f), 3);
    ++read;
  }
  EXPECT_EQ(read, static_cast<int>(files.size()));
  std::printf("[          ] read %d CGAL meshes\n", read);
}

TEST(CgalMeshes, TriangleAndReferencedVertexCountsMatchTheCensus) {
  const auto rows = census();
  ASSERT_GE(rows.size(), 100u) << "census not found";
  int compared = 0;
  for (const auto& path : cgal_meshes()) {
    const auto row = rows.find(path.filename().string());
    if (row == rows.end()) continue;
    SCOPED_TRACE(path.filename().string());
    const PolygonMesh mesh = read_mesh(path.string());
    long triangles = 0;
    for (int f = 0; f < mesh.face_count(); ++f) triangles += mesh.face_size(f) - 2;
    std::vector<char> used(mesh.vertex_count(), 0);
    for (int v : mesh.corner_vertex) used[v] = 1;
    EXPECT_EQ(triangles, row->second.triangles);
    EXPECT_EQ(std::count(used.begin(), used.end(), 1), row->second.vertices);
    ++compared;
  }
  // Polygon meshes (cube_quad.off, cross_quad.off, ...) among them, and the PLY sphere.
  EXPECT_GE(compared, 100);
  std::printf("[          ] compared %d meshes with the census\n", compared);
}

TEST(CgalMeshes, SomePolygonMeshesStayPolygons) {
  // cube_quad.off is a cube of quads: 6 faces of 4 corners, never triangulated.
  const auto files = cgal_meshes();
  const auto cube = std::find_if(files.begin(), files.end(),
                                 [](const auto& p) { return p.filename() == "cube_quad.off"; });
  ASSERT_NE(cube, files.end());
  const PolygonMesh mesh = read_mesh(cube->string());
  ASSERT_EQ(mesh.face_count(), 6);
  for (int f = 0; f < 6; ++f) EXPECT_EQ(mesh.face_size(f), 4);
}

}  // namespace
}  // namespace manifold_uv
