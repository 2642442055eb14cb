// The OFF reader: variants, layout, and one test per error class.
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "manifold_uv/io/mesh_io.h"

namespace manifold_uv {
namespace {

using test::expect_input_error;

const char* const kSquare =
    "OFF\n"
    "4 1 0\n"
    "0 0 0\n"
    "1 0 0\n"
    "1 1 0\n"
    "0 1 0\n"
    "4 0 1 2 3\n";

TEST(OffReader, ReadsAQuadAsOnePolygon) {
  const PolygonMesh mesh = parse_off(kSquare);
  ASSERT_EQ(mesh.vertex_count(), 4);
  ASSERT_EQ(mesh.face_count(), 1);
  EXPECT_EQ(mesh.face_size(0), 4);
  EXPECT_EQ(mesh.corner_vertex, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(mesh.positions[2], Eigen::Vector3d(1, 1, 0));
  validate(mesh);
}

TEST(OffReader, CommentsBlankLinesCrlfAndAnyWhitespace) {
  const std::string text =
      "# a comment before the header\r\n"
      "\r\n"
      "  OFF   # trailing comment\r\n"
      "\t4\t1   0\r\n"
      "# between vertices\r\n"
      "0 0 0\r\n"
      "   1\t0   0  \r\n"
      "\r\n"
      "1 1 0 # comment after a vertex\r\n"
      "0 1 0\r\n"
      "4   0 1\t2 3";  // no final line ending
  test::expect_same_mesh(parse_off(text), parse_off(kSquare));
}

TEST(OffReader, Utf8ByteOrderMark) {
  test::expect_same_mesh(parse_off(std::string("\xEF\xBB\xBF") + kSquare), parse_off(kSquare));
}

TEST(OffReader, CountsOnTheKeywordLine) {
  test::expect_same_mesh(parse_off("OFF 4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"),
                         parse_off(kSquare));
}

TEST(OffReader, VariantsSkipExtrasAndFaceColours) {
  // COFF: colour after each vertex; NOFF: a normal; STOFF: texture coordinates; and faces with
  // a colour after their index list.
  const std::string coff =
      "COFF\n4 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n0 1 0 9 9 9 9\n"
      "4 0 1 2 3 0.5 0.5 0.5\n";
  const std::string noff =
      "NOFF\n4 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n4 0 1 2 3\n";
  const std::string stcnoff =
      "STCNOFF\n4 1 0\n0 0 0 0 0 1 1 1 1 1 0 0\n1 0 0 0 0 1 1 1 1 1 1 0\n1 1 0 0 0 1 1 1 1 1 1 1\n"
      "0 1 0 0 0 1 1 1 1 1 0 1\n4 0 1 2 3 255 0 0\n";
  for (const std::string& text : {coff, noff, stcnoff})
    test::expect_same_mesh(parse_off(text), parse_off(kSquare));
}

TEST(OffReader, HomogeneousAndDimensionVariants) {
  // 4OFF divides by w; nOFF gives the dimension (3) first.
  const std::string four = "4OFF\n4 1 0\n0 0 0 2\n2 0 0 2\n3 3 0 3\n0 0.5 0 0.5\n4 0 1 2 3\n";
  test::expect_same_mesh(parse_off(four), parse_off(kSquare));
  const std::string n = "nOFF\n3\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  test::expect_same_mesh(parse_off(n), parse_off(kSquare));
}

TEST(OffReader, CountsWithoutTheEdgeNumber) {
  test::expect_same_mesh(parse_off("OFF\n4 1\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"),
                         parse_off(kSquare));
}

TEST(OffReader, ExactCoordinates) {
  // Correctly rounded parsing: 0.1 is the double nearest 1/10, and 17-digit values round-trip.
  const PolygonMesh mesh =
      parse_off("OFF\n3 1 0\n0.1 -2.5e-300 +7\n0.30000000000000004 1e308 -0\n1 2 3\n3 0 1 2\n");
  EXPECT_EQ(mesh.positions[0][0], 0.1);
  EXPECT_EQ(mesh.positions[0][1], -2.5e-300);
  EXPECT_EQ(mesh.positions[0][2], 7.0);
  EXPECT_EQ(mesh.positions[1][0], 0.30000000000000004);
  EXPECT_NE(mesh.positions[1][0], 0.3);
  EXPECT_EQ(mesh.positions[1][1], 1e308);
  EXPECT_TRUE(std::signbit(mesh.positions[1][2]));
}

TEST(OffReaderErrors, EmptyFile) {
  expect_input_error([] { parse_off("", "empty.off"); }, {"empty.off", "empty"});
  expect_input_error([] { parse_off("# only a comment\n\n"); }, {"empty"});
}

TEST(OffReaderErrors, MissingHeader) {
  expect_input_error([] { parse_off("4 1 0\n0 0 0\n", "a.off"); },
                     {"a.off", "line 1", "OFF header keyword", "'4'"});
  expect_input_error([] { parse_off("OFFX\n"); }, {"line 1", "'OFFX'"});
  expect_input_error([] { parse_off("XOFF\n"); }, {"line 1", "'XOFF'"});
}

TEST(OffReaderErrors, BinaryOff) {
  expect_input_error([] { parse_off("OFF BINARY\n"); }, {"line 1", "binary"});
}

TEST(OffReaderErrors, BadDimension) {
  expect_input_error([] { parse_off("nOFF\n4\n3 1 0\n"); }, {"line 2", "dimension 3"});
}

TEST(OffReaderErrors, MissingCounts) {
  expect_input_error([] { parse_off("OFF\n"); }, {"counts"});
  expect_input_error([] { parse_off("OFF\n4\n"); }, {"line 2", "counts", "found 1"});
  expect_input_error([] { parse_off("OFF\n4 1 0 7\n"); }, {"line 2", "found 4"});
}

TEST(OffReaderErrors, NonNumericCount) {
  expect_input_error([] { parse_off("OFF\nfour 1 0\n"); },
                     {"line 2", "number of vertices", "'four'"});
  expect_input_error([] { parse_off("OFF\n4 1.5 0\n"); }, {"line 2", "number of faces", "'1.5'"});
}

TEST(OffReaderErrors, NegativeCount) {
  expect_input_error([] { parse_off("OFF\n-4 1 0\n"); }, {"line 2", "vertices", "negative"});
  expect_input_error([] { parse_off("OFF\n4 -1 0\n"); }, {"line 2", "faces", "negative"});
}

TEST(OffReaderErrors, AbsurdCountsAllocateNothing) {
  // 2^31 - 1 vertices announced in a 30-byte file: an error at the end of the data, with
  // reservations bounded by the file's size (this would need 48 GB otherwise).
  expect_input_error([] { parse_off("OFF\n2147483647 2147483647 0\n0 0 0\n"); },
                     {"ends after 1 of the 2147483647 vertices"});
  expect_input_error([] { parse_off("OFF\n99999999999 1 0\n"); }, {"line 2", "too large"});
  expect_input_error([] { parse_off("OFF\n99999999999999999999999 1 0\n"); },
                     {"line 2", "number of vertices"});
}

TEST(OffReaderErrors, TooFewVertices) {
  expect_input_error([] { parse_off("OFF\n4 1 0\n0 0 0\n1 0 0\n"); },
                     {"ends after 2 of the 4 vertices"});
}

TEST(OffReaderErrors, TooFewFaces) {
  expect_input_error([] { parse_off("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"); },
                     {"ends after 1 of the 2 faces"});
}

TEST(OffReader, ContentAfterTheAnnouncedFacesIsIgnored) {
  // As in CGAL's prim.off, whose header announces 7 faces before 8: the counts rule.
  const PolygonMesh mesh = parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n");
  EXPECT_EQ(mesh.face_count(), 1);
}

TEST(OffReaderErrors, MissingCoordinate) {
  // The brief's own example: line 7, vertex 4.
  expect_input_error(
      [] { parse_off("OFF\n5 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5\n3 0 1 2\n", "m.off"); },
      {"m.off: line 7: expected 3 coordinates for vertex 4, found 2"});
}

TEST(OffReaderErrors, NonNumericCoordinate) {
  expect_input_error([] { parse_off("OFF\n3 1 0\n0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n"); },
                     {"line 4", "coordinate 1 of vertex 1", "'abc'"});
  expect_input_error([] { parse_off("OFF\n3 1 0\n0 0 0\n1 1e999 0\n0 1 0\n3 0 1 2\n"); },
                     {"line 4", "'1e999'"});
}

TEST(OffReaderErrors, HomogeneousZero) {
  expect_input_error([] { parse_off("4OFF\n3 1 0\n0 0 0 0\n1 0 0 1\n0 1 0 1\n3 0 1 2\n"); },
                     {"line 3", "vertex 0", "homogeneous coordinate 0"});
}

TEST(OffReaderErrors, NonNumericCornerCount) {
  expect_input_error([] { parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\nthree 0 1 2\n"); },
                     {"line 6", "corner count of face 0", "'three'"});
}

TEST(OffReaderErrors, FaceWithFewerThanThreeCorners) {
  expect_input_error([] { parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"); },
                     {"line 6", "face 0 has 2 corners"});
}

TEST(OffReaderErrors, IndexListTooLong) {
  // More corners than the mesh has vertices can never be a polygon.
  expect_input_error([] { parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2 0\n"); },
                     {"line 6", "face 0 lists 4 corners", "only 3 vertices"});
  expect_input_error([] { parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"); },
                     {"line 6", "4000000000"});
}

TEST(OffReaderErrors, IndexListTooShort) {
  expect_input_error([] { parse_off("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2\n"); },
                     {"line 7", "expected 4 vertex indices for face 0, found 3"});
}

TEST(OffReaderErrors, NonNumericIndex) {
  expect_input_error([] { parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 x 2\n"); },
                     {"line 6", "corner 1 of face 0", "'x'"});
  expect_input_error([] { parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1.0 2\n"); },
                     {"line 6", "'1.0'"});
}

TEST(OffReaderErrors, IndexOutOfRange) {
  expect_input_error([] { parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"); },
                     {"line 6", "face 0 uses vertex 3", "< 3"});
  expect_input_error([] { parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"); },
                     {"line 6", "vertex -1"});
}

}  // namespace
}  // namespace manifold_uv
