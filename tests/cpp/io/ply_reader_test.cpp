// The PLY reader: the three encodings agree, every scalar type reads, other data is skipped,
// and one test per error class.
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "manifold_uv/io/mesh_io.h"

namespace manifold_uv {
namespace {

using test::expect_input_error;
using test::PlyBytes;

// A square pyramid: four triangles and a quad base, with extra data everywhere: a colour per
// vertex, a list per vertex, a material element before the vertices, an edge element after.
std::string pyramid_header(const std::string& format) {
  return "ply\nformat " + format +
         " 1.0\n"
         "comment extra data to skip\n"
         "obj_info made by hand\n"
         "element material 2\n"
         "property uchar red\n"
         "property list ushort float weights\n"
         "element vertex 5\n"
         "property float x\n"
         "property uchar red\n"
         "property double y\n"
         "property list uint8 int32 tags\n"
         "property int16 z\n"
         "element face 5\n"
         "property int flags\n"
         "property list uchar uint vertex_indices\n"
         "property float quality\n"
         "element edge 1\n"
         "property int vertex1\n"
         "property int vertex2\n"
         "end_header\n";
}

const double kX[5] = {0, 1, 1, 0, 0.5};
const double kY[5] = {0, 0, 1, 1, 0.5};
const int kZ[5] = {0, 0, 0, 0, 7};
const std::vector<std::vector<unsigned>> kFaces = {
    {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 3, 2, 1}};

std::string pyramid_ascii() {
  std::string text = pyramid_header("ascii");
  text += "10 2 0.5 0.25\n20 0\n";
  for (int v = 0; v < 5; ++v)
    text += std::to_string(kX[v]) + " 255 " + std::to_string(kY[v]) + " 3 1 2 3 " +
            std::to_string(kZ[v]) + "\n";
  for (const auto& face : kFaces) {
    text += "9 " + std::to_string(face.size());
    for (unsigned v : face) text += " " + std::to_string(v);
    text += " 0.5\n";
  }
  return text + "0 1\n";
}

std::string pyramid_binary(bool big_endian) {
  PlyBytes body(big_endian);
  body.put<std::uint8_t>(10).put<std::uint16_t>(2).put<float>(0.5f).put<float>(0.25f);
  body.put<std::uint8_t>(20).put<std::uint16_t>(0);
  for (int v = 0; v < 5; ++v) {
    body.put<float>(static_cast<float>(kX[v])).put<std::uint8_t>(255).put<double>(kY[v]);
    body.put<std::uint8_t>(3).put<std::int32_t>(1).put<std::int32_t>(-2).put<std::int32_t>(3);
    body.put<std::int16_t>(static_cast<std::int16_t>(kZ[v]));
  }
  for (const auto& face : kFaces) {
    body.put<std::int32_t>(9).put<std::uint8_t>(static_cast<std::uint8_t>(face.size()));
    for (unsigned v : face) body.put<std::uint32_t>(v);
    body.put<float>(0.5f);
  }
  body.put<std::int32_t>(0).put<std::int32_t>(1);
  return pyramid_header(big_endian ? "binary_big_endian" : "binary_little_endian") + body.str();
}

TEST(PlyReader, ReadsThePyramidSkippingEverythingElse) {
  const PolygonMesh mesh = parse_ply(pyramid_ascii());
  ASSERT_EQ(mesh.vertex_count(), 5);
  ASSERT_EQ(mesh.face_count(), 5);
  for (int v = 0; v < 5; ++v) EXPECT_EQ(mesh.positions[v], Eigen::Vector3d(kX[v], kY[v], kZ[v]));
  EXPECT_EQ(mesh.face_size(4), 4);
  EXPECT_EQ(mesh.corner_vertex, (std::vector<int>{0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4, 0, 3, 2, 1}));
  validate(mesh);
}

TEST(PlyReader, AsciiAndBothBinaryEncodingsReadTheSame) {
  const PolygonMesh ascii = parse_ply(pyramid_ascii());
  test::expect_same_mesh(parse_ply(pyramid_binary(false)), ascii);
  test::expect_same_mesh(parse_ply(pyramid_binary(true)), ascii);
}

template <typename T>
std::string triangle_of_type(const std::string& type_name, const std::string& count_type,
                             const std::string& index_type, bool big) {
  PlyBytes body(big);
  const T values[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (T value : values) body.put<T>(value);
  const std::string header =
      "ply\nformat " + std::string(big ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\nelement vertex 3\nproperty " + type_name + " x\nproperty " + type_name +
      " y\nproperty " + type_name + " z\nelement face 1\n" + "property list " + count_type + " " +
      index_type + " vertex_index\nend_header\n";
  return header + body.str();
}

template <typename C, typename I>
std::string append_face(std::string bytes, bool big) {
  PlyBytes face(big);
  face.put<C>(3);
  for (int v = 0; v < 3; ++v) face.put<I>(static_cast<I>(v));
  return bytes + face.str();
}

TEST(PlyReader, EveryScalarTypeAndSpelling) {
  const PolygonMesh expected = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  for (bool big : {false, true}) {
    SCOPED_TRACE(big ? "big endian" : "little endian");
    test::expect_same_mesh(parse_ply(append_face<std::int8_t, std::int8_t>(
                               triangle_of_type<std::int8_t>("char", "char", "int8", big), big)),
                           expected);
    test::expect_same_mesh(
        parse_ply(append_face<std::uint8_t, std::uint8_t>(
            triangle_of_type<std::uint8_t>("uint8", "uchar", "uchar", big), big)),
        expected);
    test::expect_same_mesh(
        parse_ply(append_face<std::int16_t, std::int16_t>(
            triangle_of_type<std::int16_t>("short", "int16", "short", big), big)),
        expected);
    test::expect_same_mesh(
        parse_ply(append_face<std::uint16_t, std::uint16_t>(
            triangle_of_type<std::uint16_t>("uint16", "ushort", "uint16", big), big)),
        expected);
    test::expect_same_mesh(parse_ply(append_face<std::int32_t, std::int32_t>(
                               triangle_of_type<std::int32_t>("int", "int32", "int", big), big)),
                           expected);
    test::expect_same_mesh(
        parse_ply(append_face<std::uint32_t, std::uint32_t>(
            triangle_of_type<std::uint32_t>("uint32", "uint", "uint32", big), big)),
        expected);
    test::expect_same_mesh(parse_ply(append_face<std::uint8_t, std::int32_t>(
                               triangle_of_type<float>("float32", "uchar", "int", big), big)),
                           expected);
    test::expect_same_mesh(parse_ply(append_face<std::uint32_t, std::uint16_t>(
                               triangle_of_type<double>("float64", "uint", "ushort", big), big)),
                           expected);
  }
}

TEST(PlyReader, NegativeAndExactValuesAcrossEncodings) {
  // -1 in a char, 65535 in a ushort and a double that float cannot hold.
  const std::string header =
      "element vertex 3\nproperty char x\nproperty ushort y\nproperty double z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string ascii =
      "ply\nformat ascii 1.0\n" + header + "-1 65535 0.1\n-128 0 -7\n127 1 1e-300\n3 0 1 2\n";
  PlyBytes little(false);
  little.put<std::int8_t>(-1).put<std::uint16_t>(65535).put<double>(0.1);
  little.put<std::int8_t>(-128).put<std::uint16_t>(0).put<double>(-7);
  little.put<std::int8_t>(127).put<std::uint16_t>(1).put<double>(1e-300);
  little.put<std::uint8_t>(3).put<std::int32_t>(0).put<std::int32_t>(1).put<std::int32_t>(2);
  const PolygonMesh a = parse_ply(ascii);
  EXPECT_EQ(a.positions[0], Eigen::Vector3d(-1, 65535, 0.1));
  EXPECT_EQ(a.positions[1], Eigen::Vector3d(-128, 0, -7));
  EXPECT_EQ(a.positions[2][2], 1e-300);
  test::expect_same_mesh(
      parse_ply("ply\nformat binary_little_endian 1.0\n" + header + little.str()), a);
}

TEST(PlyReader, CrlfHeaderAndPointCloud) {
  const PolygonMesh mesh = parse_ply(
      "ply\r\nformat ascii 1.0\r\nelement vertex 2\r\nproperty float x\r\nproperty float y\r\n"
      "property float z\r\nelement face 0\r\nproperty list uchar int vertex_indices\r\n"
      "end_header\r\n1 2 3\r\n4 5 6\r\n");
  EXPECT_EQ(mesh.vertex_count(), 2);
  EXPECT_EQ(mesh.face_count(), 0);
  EXPECT_EQ(mesh.positions[1], Eigen::Vector3d(4, 5, 6));
}

const std::string kTriangleHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(PlyReaderErrors, NotAPlyFile) {
  expect_input_error([] { parse_ply("OFF\n3 1 0\n", "a.ply"); }, {"a.ply", "not a PLY file"});
  expect_input_error([] { parse_ply(""); }, {"not a PLY file"});
  expect_input_error([] { parse_ply("plyx\n"); }, {"not a PLY file"});
}

TEST(PlyReaderErrors, UnknownFormat) {
  expect_input_error([] { parse_ply("ply\nformat binary_middle_endian 1.0\nend_header\n"); },
                     {"header line 2", "unknown PLY format", "'binary_middle_endian'"});
  expect_input_error([] { parse_ply("ply\nformat ascii 2.0\nend_header\n"); },
                     {"header line 2", "version", "'2.0'"});
  expect_input_error([] { parse_ply("ply\nformat ascii\nend_header\n"); }, {"header line 2"});
}

TEST(PlyReaderErrors, MissingOrRepeatedFormat) {
  expect_input_error([] { parse_ply("ply\nend_header\n"); }, {"no 'format' line"});
  expect_input_error([] { parse_ply("ply\nelement vertex 0\nend_header\n"); },
                     {"header line 2", "before the 'format' line"});
  expect_input_error([] { parse_ply("ply\nformat ascii 1.0\nformat ascii 1.0\nend_header\n"); },
                     {"header line 3", "second 'format'"});
}

TEST(PlyReaderErrors, HeaderWithoutEnd) {
  expect_input_error([] { parse_ply("ply\nformat ascii 1.0\nelement vertex 0\n"); },
                     {"no 'end_header'"});
}

TEST(PlyReaderErrors, MalformedHeaderLines) {
  expect_input_error([] { parse_ply("ply\nformat ascii 1.0\nelemnt vertex 3\nend_header\n"); },
                     {"header line 3", "unknown header keyword", "'elemnt'"});
  expect_input_error([] { parse_ply("ply\nformat ascii 1.0\nproperty float x\nend_header\n"); },
                     {"header line 3", "property before the first element"});
  expect_input_error([] { parse_ply("ply\nformat ascii 1.0\nelement vertex\nend_header\n"); },
                     {"header line 3", "element <name> <count>"});
  expect_input_error(
      [] { parse_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n"); },
      {"header line 4", "unknown scalar type 'real'"});
  expect_input_error(
      [] {
        parse_ply(
            "ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\n"
            "end_header\n");
      },
      {"header line 4", "count type of a list"});
  expect_input_error(
      [] {
        parse_ply(
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float x\n"
            "end_header\n");
      },
      {"header line 5", "declared twice"});
  expect_input_error(
      [] { parse_ply("ply\nformat ascii 1.0\nelement vertex 0\nelement vertex 0\nend_header\n"); },
      {"header line 4", "declared twice"});
}

TEST(PlyReaderErrors, NegativeCount) {
  expect_input_error([] { parse_ply("ply\nformat ascii 1.0\nelement vertex -3\nend_header\n"); },
                     {"header line 3", "negative count"});
}

TEST(PlyReaderErrors, AbsurdCountsAreBoundedByTheFileSize) {
  expect_input_error(
      [] {
        parse_ply(
            "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
            "property float x\nproperty float y\nproperty float z\nend_header\n1234");
      },
      {"4000000000 vertex elements of at least 12 bytes", "only 4 bytes"});
  expect_input_error(
      [] {
        parse_ply(
            "ply\nformat ascii 1.0\nelement vertex 1000\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n0 0 0\n");
      },
      {"1000 vertex elements"});
}

TEST(PlyReaderErrors, MissingCoordinateProperty) {
  expect_input_error(
      [] {
        parse_ply(
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
            "end_header\n0 0\n");
      },
      {"element vertex has no property z"});
  expect_input_error(
      [] {
        parse_ply(
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
            "property list uchar float y\nproperty float z\nend_header\n0 1 0 0\n");
      },
      {"property y of element vertex is a list"});
}

TEST(PlyReaderErrors, FaceWithoutIndexList) {
  expect_input_error(
      [] {
        parse_ply(
            "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int indices\n"
            "end_header\n3 0 1 2\n");
      },
      {"element face has no list property vertex_indices"});
  expect_input_error(
      [] {
        parse_ply(
            "ply\nformat ascii 1.0\nelement face 1\nproperty int vertex_indices\n"
            "end_header\n3\n");
      },
      {"vertex_indices of element face is not a list"});
  expect_input_error(
      [] {
        parse_ply(
            "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar float "
            "vertex_indices\nend_header\n3 0 1 2\n");
      },
      {"must hold integers"});
}

TEST(PlyReaderErrors, FacesWithoutVertices) {
  expect_input_error(
      [] {
        parse_ply(
            "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n3 0 1 2\n");
      },
      {"faces but no element vertex"});
}

TEST(PlyReaderErrors, NonNumericToken) {
  expect_input_error([] { parse_ply(kTriangleHeader + "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"); },
                     {"vertex 1 (line 11)", "property y", "'zero'"});
  expect_input_error([] { parse_ply(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n"); },
                     {"face 0 (line 13)", "integer", "'1.5'"});
}

TEST(PlyReaderErrors, ValueDoesNotFitItsType) {
  expect_input_error([] { parse_ply(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n256 0 1 2\n"); },
                     {"face 0", "value 256", "does not fit"});
}

TEST(PlyReaderErrors, TruncatedAscii) {
  expect_input_error([] { parse_ply(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n"); },
                     {"face 0", "ends in the middle of property vertex_indices"});
}

TEST(PlyReaderErrors, TruncatedBinary) {
  const std::string whole = append_face<std::uint8_t, std::int32_t>(
      triangle_of_type<float>("float", "uchar", "int", false), false);
  // Cut inside the last vertex, inside the list count's run, inside the last index.
  const std::size_t header = whole.size() - 36 - 13;
  expect_input_error([&] { parse_ply(whole.substr(0, header + 30)); }, {"bytes follow the header"});
  expect_input_error([&] { parse_ply(whole.substr(0, whole.size() - 1)); },
                     {"face 0", "ends in the middle of property vertex_index"});
  expect_input_error([&] { parse_ply(whole.substr(0, whole.size() - 12)); },
                     {"face 0", "ends in the middle of property vertex_index"});
  EXPECT_EQ(parse_ply(whole).face_count(), 1);
}

TEST(PlyReaderErrors, IndexListTooLong) {
  // A uint count of 2^32 - 1 in a binary face: no allocation, an error naming the face.
  PlyBytes body(false);
  for (int k = 0; k < 9; ++k) body.put<float>(0);
  body.put<std::uint32_t>(0xffffffffu).put<std::int32_t>(0);
  expect_input_error(
      [&] {
        parse_ply(
            "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
            "property float y\nproperty float z\nelement face 1\n"
            "property list uint int vertex_indices\nend_header\n" +
            body.str());
      },
      {"face 0", "index list has 4294967295 entries", "only 3 vertices"});
}

TEST(PlyReaderErrors, FaceWithFewerThanThreeCorners) {
  expect_input_error([] { parse_ply(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n"); },
                     {"face 0", "2 corners"});
}

TEST(PlyReaderErrors, IndexOutOfRange) {
  expect_input_error([] { parse_ply(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"); },
                     {"face 0", "corner 2 uses vertex 3", "< 3"});
  expect_input_error([] { parse_ply(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"); },
                     {"face 0", "vertex -1"});
}

TEST(PlyReaderErrors, NegativeListLengthOfASkippedList) {
  expect_input_error(
      [] {
        parse_ply(
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
            "property float z\nproperty list char int tags\nend_header\n0 0 0 -1\n");
      },
      {"vertex 0", "negative length"});
}

TEST(PlyReaderErrors, DataAfterTheLastElement) {
  expect_input_error([] { parse_ply(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n"); },
                     {"line 14", "unexpected data after the last element"});
  const std::string whole = append_face<std::uint8_t, std::int32_t>(
      triangle_of_type<float>("float", "uchar", "int", true), true);
  expect_input_error([&] { parse_ply(whole + "xy"); }, {"2 bytes follow the last element"});
}

}  // namespace
}  // namespace manifold_uv
