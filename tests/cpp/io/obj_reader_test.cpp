// The OBJ reader (tinyobjloader underneath): merging, relative indices, large polygons, and one
// test per error class, including the inputs that tinyobjloader alone gets wrong.
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "manifold_uv/io/mesh_io.h"

namespace manifold_uv {
namespace {

using test::expect_input_error;

TEST(ObjReader, QuadStaysAPolygon) {
  const PolygonMesh mesh = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  ASSERT_EQ(mesh.face_count(), 1);
  EXPECT_EQ(mesh.corner_vertex, (std::vector<int>{0, 1, 2, 3}));
  validate(mesh);
}

TEST(ObjReader, ObjectsAndGroupsMergeInFileOrder) {
  const std::string text =
      "# two objects, three groups, materials and smoothing groups\n"
      "mtllib missing.mtl\n"
      "o first\n"
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "g a\nusemtl red\ns 1\n"
      "f 1 2 3\n"
      "g b\nusemtl blue\n"
      "f 1 3 4\n"
      "o second\ng c\ns off\n"
      "f 1 4 2\n"
      "usemtl red\n"
      "f 2 4 3\n";
  const PolygonMesh mesh = parse_obj(text);
  ASSERT_EQ(mesh.vertex_count(), 4);
  ASSERT_EQ(mesh.face_count(), 4);
  EXPECT_EQ(mesh.corner_vertex, (std::vector<int>{0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2}));
  validate(mesh);
}

TEST(ObjReader, NegativeIndicesCountBackFromTheLastVertexRead) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "f -3 -2 -1\n"
      "v 0 0 1\n"
      "f -4 -2 -1\n"  // vertices 0, 2, 3
      "f 2 -1 -2\n";  // mixed: vertices 1, 3, 2
  const PolygonMesh mesh = parse_obj(text);
  EXPECT_EQ(mesh.corner_vertex, (std::vector<int>{0, 1, 2, 0, 2, 3, 1, 3, 2}));
}

TEST(ObjReader, TextureAndNormalIndicesAreAccepted) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
      "f 1/1/1 2/2/1 3/3/1\nf 1//1 3//1 2//1\nf 1/1 2/2 3/3\n";
  const PolygonMesh mesh = parse_obj(text);
  EXPECT_EQ(mesh.corner_vertex, (std::vector<int>{0, 1, 2, 0, 2, 1, 0, 1, 2}));
}

TEST(ObjReader, PolygonsOfAnySize) {
  // tinyobjloader stores face sizes in an unsigned char; 256 and 300 corners must survive.
  for (int n : {3, 255, 256, 300, 1000}) {
    std::string text;
    for (int k = 0; k < n; ++k)
      text += "v " + std::to_string(std::cos(k * 0.001)) + " " + std::to_string(k) + " 0\n";
    text += "f";
    for (int k = 1; k <= n; ++k) text += " " + std::to_string(k);
    text += "\nf 1 2 3\n";
    const PolygonMesh mesh = parse_obj(text);
    ASSERT_EQ(mesh.face_count(), 2) << n;
    EXPECT_EQ(mesh.face_size(0), n);
    EXPECT_EQ(mesh.face_size(1), 3);
    EXPECT_EQ(mesh.corner_vertex[n - 1], n - 1);
  }
}

TEST(ObjReader, ExactCoordinatesAndColours) {
  // Vertex colours (x y z r g b) and weights are ignored; tinyobjloader's own number parser
  // would give 0.30000000000000004 and 1e-310 inexactly.
  const PolygonMesh mesh = parse_obj(
      "v 0.30000000000000004 1e-310 -0 1 0 0\nv +1.5 2 3 1.0\nv 1e308 4.9406564584124654e-324 7\n"
      "f 1 2 3\n");
  EXPECT_EQ(mesh.positions[0][0], 0.30000000000000004);
  EXPECT_EQ(mesh.positions[0][1], 1e-310);
  EXPECT_TRUE(std::signbit(mesh.positions[0][2]));
  EXPECT_EQ(mesh.positions[1], Eigen::Vector3d(1.5, 2, 3));
  EXPECT_EQ(mesh.positions[2][0], 1e308);
  EXPECT_EQ(mesh.positions[2][1], 4.9406564584124654e-324);
}

TEST(ObjReader, CrlfLoneCrTabsAndMissingFinalNewline) {
  const PolygonMesh a = parse_obj("v 0 0 0\r\nv 1 0 0\rv\t0\t1\t0\r\n\t f  1 2\t3");
  const PolygonMesh b = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  test::expect_same_mesh(a, b);
}

TEST(ObjReader, Utf8ByteOrderMark) {
  test::expect_same_mesh(parse_obj("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
                         parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
}

TEST(ObjReader, IgnoresOtherStatementsThatTinyobjloaderWouldAllocateFor) {
  // 't' tags make tinyobjloader allocate up to 3 x 8192 values per line; they never reach it.
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int k = 0; k < 200; ++k) text += "t crease 8192/8192/8192\n";
  text += "vw 0 1 0.5\nl 1 2\np 1\nf 1 2 3\n";
  EXPECT_EQ(parse_obj(text).face_count(), 1);
}

TEST(ObjReaderErrors, MissingCoordinate) {
  expect_input_error([] { parse_obj("v 0 0 0\nv 1 0\nf 1 2 1\n", "m.obj"); },
                     {"m.obj: line 2: expected 3 coordinates for vertex 1, found 2"});
}

TEST(ObjReaderErrors, NonNumericCoordinate) {
  // tinyobjloader alone reads 'abc' as 0.
  expect_input_error([] { parse_obj("v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n"); },
                     {"line 2", "coordinate 1 of vertex 1", "'abc'"});
  expect_input_error([] { parse_obj("v 0 0 0\nv 1 1e400 0\nv 0 1 0\nf 1 2 3\n"); },
                     {"line 2", "'1e400'"});
}

TEST(ObjReaderErrors, FaceWithFewerThanThreeCorners) {
  // tinyobjloader alone drops it with a warning.
  expect_input_error([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n"); },
                     {"line 5", "face 1 has 2 corners"});
}

TEST(ObjReaderErrors, ZeroIndex) {
  expect_input_error([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"); },
                     {"line 4", "corner 0 of face 0", "'0'"});
}

TEST(ObjReaderErrors, NonNumericIndex) {
  expect_input_error([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 two 3\n"); },
                     {"line 4", "corner 1 of face 0", "'two'"});
  expect_input_error([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2x 3\n"); },
                     {"line 4", "'2x'"});
}

TEST(ObjReaderErrors, HugeIndexDoesNotWrapIntoARelativeOne) {
  // atoi("99999999999") is -1 after the cast in tinyobjloader: the last vertex, silently.
  expect_input_error([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n"); },
                     {"line 4", "corner 2 of face 0", "'99999999999'"});
}

TEST(ObjReaderErrors, IndexOutOfRange) {
  expect_input_error([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n"); },
                     {"line 5", "corner 2 of face 1 uses vertex 4", "has 3 vertices"});
}

TEST(ObjReaderErrors, RelativeIndexBeforeTheFirstVertex) {
  // tinyobjloader alone returns index -2 here.
  expect_input_error([] { parse_obj("v 0 0 0\nf -1 -2 -3\nv 1 0 0\nv 0 1 0\n"); },
                     {"line 2", "corner 1 of face 0", "index -2", "before the first vertex"});
}

TEST(ObjReaderErrors, BadTextureIndexReportedByTinyobjloader) {
  expect_input_error([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/0 2/0 3/0\n", "t.obj"); },
                     {"t.obj", "line 4"});
  expect_input_error([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n"); }, {"line 4"});
}

TEST(ObjReaderErrors, UnreadableFile) {
  expect_input_error([] { read_obj("/nonexistent/folder/mesh.obj"); },
                     {"cannot open", "/nonexistent/folder/mesh.obj"});
  expect_input_error([] { read_mesh("/tmp"); }, {"unknown extension"});
  test::TempFile folder("dir.obj");
  std::filesystem::create_directories(folder.path());
  expect_input_error([&] { read_mesh(folder.path()); }, {"directory"});
}

TEST(ObjReaderErrors, UnknownExtension) {
  expect_input_error([] { read_mesh("mesh.stl"); }, {"mesh.stl", "'.stl'", ".obj, .off or .ply"});
}

}  // namespace
}  // namespace manifold_uv
