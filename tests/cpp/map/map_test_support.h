#pragma once
// Shared by the map tests: the CGAL disks (read with a small OFF reader of the tests' own,
// so these tests do not depend on the io stage) and generated disks with known geometry.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "manifold_uv/io/mesh_io.h"
#include "manifold_uv/map/disk_mesh.h"
#include "manifold_uv/mesh/polygon_mesh.h"
#include "manifold_uv/mesh/triangulation.h"
#include "manifold_uv/topology/topology.h"

namespace manifold_uv::testing {

/// OFF (and COFF/NOFF) with polygons; extra values on a line (colours) are ignored.
inline PolygonMesh read_off_for_tests(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
  }
  std::size_t at = 0;
  std::istringstream header(lines.at(at++));
  std::string magic;
  header >> magic;
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF")
    throw std::runtime_error(path + ": not an OFF file");
  long nv = -1, nf = -1;
  if (!(header >> nv >> nf)) {
    std::istringstream counts(lines.at(at++));
    counts >> nv >> nf;
  }
  PolygonMesh mesh;
  for (long i = 0; i < nv; ++i) {
    std::istringstream row(lines.at(at++));
    double x, y, z;
    row >> x >> y >> z;
    mesh.positions.push_back({x, y, z});
  }
  for (long i = 0; i < nf; ++i) {
    std::istringstream row(lines.at(at++));
    int n;
    row >> n;
    std::vector<int> face(n);
    for (int& v : face) row >> v;
    mesh.add_face(face);
  }
  return mesh;
}

/// CGAL's data/meshes folder, extracted by tests/cgal_data.py with Debian's interpreter.
inline std::string cgal_meshes_dir() {
  static const std::string dir = [] {
    const std::string tests = std::string(MANIFOLD_UV_TEST_DATA) + "/..";
    const std::string command = "/usr/bin/python3 -c \"import sys; sys.path.insert(0, '" + tests +
                                "'); import cgal_data; print(cgal_data.meshes_dir())\"";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return std::string();
    char buffer[4096];
    std::string out;
    while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
    pclose(pipe);
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
  }();
  return dir;
}

/// One of CGAL's meshes, read by the library's own reader (name as in data/meshes/).
inline PolygonMesh read_cgal_mesh(const std::string& name) {
  const std::string dir = cgal_meshes_dir();
  if (dir.empty()) throw std::runtime_error("tests/cgal_data.py could not extract CGAL's meshes");
  return read_mesh(dir + "/" + name);
}

/// The census rows of single-component, one-loop, genus-0 meshes with no non-manifold
/// elements: CGAL's disks.
inline std::vector<std::string> cgal_disks() {
  std::ifstream in(std::string(MANIFOLD_UV_SHARED_DIR) + "/data/cgal_meshes_census.tsv");
  std::vector<std::string> header, names;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, '\t');) cells.push_back(cell);
    if (cells.empty()) continue;
    if (cells[0].rfind("# file", 0) == 0) {
      cells[0] = "file";
      header = cells;
      continue;
    }
    if (cells[0][0] == '#' || cells.size() != header.size()) continue;
    auto get = [&](const std::string& key) {
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == key) return cells[i];
      return std::string("?");
    };
    if (get("components") == "1" && get("boundary_loops") == "1" && get("genus") == "0" &&
        get("nonmanifold_edges") == "0" && get("nonmanifold_vertices") == "0")
      names.push_back(cells[0]);
  }
  return names;
}

/// The disk of a mesh file's only component, as the pipeline builds it.
inline DiskMesh disk_of(const PolygonMesh& mesh) {
  const Topology topology = analyze(mesh);
  const Triangulation triangulation = triangulate(mesh);
  return make_disk(mesh, topology, 0, triangulation);
}

/// An n by n grid of the unit square, each cell cut along alternating diagonals, with
/// the interior vertices moved by up to `jitter` cells at random and lifted to the height
/// z = bump * sin(πx) sin(πy) (0 keeps it planar). A jitter below 1/4 keeps every triangle
/// counter-clockwise in the xy plane.
inline DiskMesh grid_disk(int n, double jitter, double bump = 0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<Eigen::Vector3d> p;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = double(i) / n, y = double(j) / n;
      if (i > 0 && i < n && j > 0 && j < n) {
        x += jitter * uniform(rng) / n;
        y += jitter * uniform(rng) / n;
      }
      p.push_back({x, y, bump * std::sin(M_PI * x) * std::sin(M_PI * y)});
    }
  std::vector<std::array<int, 3>> t;
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2) {
        t.push_back({a, b, c});
        t.push_back({a, c, d});
      } else {
        t.push_back({a, b, d});
        t.push_back({b, c, d});
      }
    }
  return make_disk(p, t);
}

}  // namespace manifold_uv::testing
