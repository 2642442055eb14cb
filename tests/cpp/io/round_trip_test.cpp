// One mesh through every format reads the same; write_obj reads back bit-exactly and writes the
// same bytes on every run.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "io_test_util.h"
#include "manifold_uv/io/mesh_io.h"

namespace manifold_uv {
namespace {

// A mixed polygon mesh with awkward coordinates: a triangle, a quad and a hexagon fan.
PolygonMesh awkward_mesh() {
  PolygonMesh mesh;
  std::mt19937_64 random(12345);  // fixed seed: the same mesh on every run
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int v = 0; v < 12; ++v)
    mesh.positions.emplace_back(uniform(random) * std::pow(10.0, v - 6), uniform(random) / 3.0,
                                std::nextafter(uniform(random), 2.0));
  mesh.positions[0] = Eigen::Vector3d(0.1, -0.0, 1e-310);  // subnormal, negative zero
  mesh.positions[1] =
      Eigen::Vector3d(std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                      std::numeric_limits<double>::denorm_min());
  mesh.add_face({0, 1, 2});
  mesh.add_face({3, 4, 5, 6});
  mesh.add_face({7, 8, 9, 10, 11, 2});
  return mesh;
}

std::string as_off(const PolygonMesh& mesh) {
  std::string text = "OFF\n" + std::to_string(mesh.vertex_count()) + " " +
                     std::to_string(mesh.face_count()) + " 0\n";
  char buffer[96];
  for (const auto& p : mesh.positions) {
    std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    text += buffer;
  }
  for (int f = 0; f < mesh.face_count(); ++f) {
    text += std::to_string(mesh.face_size(f));
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k)
      text += " " + std::to_string(mesh.corner_vertex[k]);
    text += "\n";
  }
  return text;
}

std::string as_binary_ply(const PolygonMesh& mesh, bool big) {
  test::PlyBytes body(big);
  for (const auto& p : mesh.positions)
    body.put<double>(p.x()).put<double>(p.y()).put<double>(p.z());
  for (int f = 0; f < mesh.face_count(); ++f) {
    body.put<std::uint8_t>(static_cast<std::uint8_t>(mesh.face_size(f)));
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k)
      body.put<std::int32_t>(mesh.corner_vertex[k]);
  }
  return "ply\nformat " + std::string(big ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\nelement vertex " + std::to_string(mesh.vertex_count()) +
         "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
         std::to_string(mesh.face_count()) + "\nproperty list uchar int vertex_indices\n" +
         "end_header\n" + body.str();
}

TEST(RoundTrip, SameContentThroughObjOffAndPlyGivesTheSameMesh) {
  const PolygonMesh mesh = awkward_mesh();
  const PolygonMesh from_obj = parse_obj(format_obj(mesh));
  test::expect_same_mesh(from_obj, mesh);
  test::expect_same_mesh(parse_off(as_off(mesh)), mesh);
  test::expect_same_mesh(parse_ply(as_binary_ply(mesh, false)), mesh);
  test::expect_same_mesh(parse_ply(as_binary_ply(mesh, true)), mesh);
  // And through files, chosen by extension.
  test::TempFile obj("m.obj", format_obj(mesh)), off("m.OFF", as_off(mesh)),
      ply("m.ply", as_binary_ply(mesh, true));
  test::expect_same_mesh(read_mesh(obj.path()), mesh);
  test::expect_same_mesh(read_mesh(off.path()), mesh);
  test::expect_same_mesh(read_mesh(ply.path()), mesh);
}

TEST(RoundTrip, WriteObjReadsBackBitExactly) {
  const PolygonMesh mesh = awkward_mesh();
  test::TempFile file("out.obj");
  write_obj(file.path(), mesh);
  test::expect_same_mesh(read_obj(file.path()), mesh);
}

TEST(RoundTrip, RandomMeshesRoundTrip) {
  // Random bit patterns cover every exponent; NaN and infinity are left out (validate rejects
  // them, and NaN has no bit-exact text form).
  std::mt19937_64 random(2026);
  for (int trial = 0; trial < 20; ++trial) {
    PolygonMesh mesh;
    while (mesh.vertex_count() < 50) {
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) {
        std::uint64_t bits = random();
        std::memcpy(&p[k], &bits, sizeof bits);
      }
      if (p.allFinite()) mesh.positions.push_back(p);
    }
    for (int f = 0; f < 20; ++f) {
      const int n = 3 + static_cast<int>(random() % 5);
      std::vector<int> face;
      for (int k = 0; k < n; ++k) face.push_back(static_cast<int>(random() % 50));
      mesh.add_face(face);
    }
    test::expect_same_mesh(parse_obj(format_obj(mesh)), mesh);
  }
}

TEST(RoundTrip, CornerUvsAreOnePerCorner) {
  const PolygonMesh mesh = awkward_mesh();
  std::vector<Eigen::Vector2d> uv;
  for (int k = 0; k < mesh.corner_count(); ++k) uv.emplace_back(k * 0.1, 1.0 / (k + 3));
  const std::string text = format_obj(mesh, &uv);
  // Faces read back the same; each corner k names vt k+1, which holds uv[k] exactly.
  test::expect_same_mesh(parse_obj(text), mesh);
  std::vector<Eigen::Vector2d> vt;
  std::vector<std::string> face_lines;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("vt ", 0) == 0) {
      double u, v;
      ASSERT_EQ(std::sscanf(line.c_str(), "vt %lf %lf", &u, &v), 2);
      vt.emplace_back(u, v);
    } else if (line.rfind("f ", 0) == 0) {
      face_lines.push_back(line);
    }
  }
  ASSERT_EQ(vt.size(), uv.size());
  for (std::size_t k = 0; k < uv.size(); ++k) EXPECT_EQ(vt[k], uv[k]) << k;
  ASSERT_EQ(static_cast<int>(face_lines.size()), mesh.face_count());
  for (int f = 0; f < mesh.face_count(); ++f) {
    std::string expected = "f";
    for (int k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k)
      expected += " " + std::to_string(mesh.corner_vertex[k] + 1) + "/" + std::to_string(k + 1);
    EXPECT_EQ(face_lines[f], expected);
  }
}

TEST(RoundTrip, WrittenFilesAreTheSameByteForByte) {
  const PolygonMesh mesh = awkward_mesh();
  std::vector<Eigen::Vector2d> uv(mesh.corner_count(), Eigen::Vector2d(1.0 / 3.0, 2.0 / 3.0));
  test::TempFile a("a.obj"), b("b.obj");
  write_obj(a.path(), mesh, &uv);
  write_obj(b.path(), parse_obj(test::read_bytes(a.path())), &uv);
  const std::string first = test::read_bytes(a.path());
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, test::read_bytes(b.path()));
  // Shortest round-trip numbers: 0.1 is written as "0.1", not "0.10000000000000001".
  EXPECT_NE(first.find("v 0.1 -0 1e-310\n"), std::string::npos);
}

TEST(RoundTripErrors, WrongNumberOfCornerUvs) {
  const PolygonMesh mesh = awkward_mesh();
  std::vector<Eigen::Vector2d> uv(3);
  test::expect_input_error([&] { format_obj(mesh, &uv); },
                           {"3 corner texture coordinates", "(13)"});
}

TEST(RoundTripErrors, IndexOutOfRangeOrBrokenOffsets) {
  PolygonMesh mesh = awkward_mesh();
  mesh.corner_vertex[4] = 12;
  test::expect_input_error([&] { format_obj(mesh); }, {"face 1 uses vertex 12"});
  mesh = awkward_mesh();
  mesh.face_start.back() = 5;
  test::expect_input_error([&] { format_obj(mesh); }, {"face offsets"});
}

TEST(RoundTripErrors, UnwritablePath) {
  test::expect_input_error([] { write_obj("/nonexistent/folder/out.obj", awkward_mesh()); },
                           {"cannot write", "/nonexistent/folder/out.obj"});
}

}  // namespace
}  // namespace manifold_uv
