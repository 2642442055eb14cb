// PLY after Greg Turk's specification: ASCII and both binary byte orders, any scalar type for
// x, y, z and for the face's index list, every other element and property skipped.
#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "manifold_uv/error.h"
#include "manifold_uv/io/mesh_io.h"
#include "tokens.h"

namespace manifold_uv {
namespace {

using io_detail::is_blank;
using io_detail::quote;

enum class Scalar { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kFloat32, kFloat64 };
enum class Format { kAscii, kBinaryLittle, kBinaryBig };

bool parse_scalar_type(std::string_view word, Scalar& type) {
  static const struct {
    const char* name;
    Scalar type;
  } kNames[] = {
      {"char", Scalar::kInt8},      {"int8", Scalar::kInt8},       {"uchar", Scalar::kUInt8},
      {"uint8", Scalar::kUInt8},    {"short", Scalar::kInt16},     {"int16", Scalar::kInt16},
      {"ushort", Scalar::kUInt16},  {"uint16", Scalar::kUInt16},   {"int", Scalar::kInt32},
      {"int32", Scalar::kInt32},    {"uint", Scalar::kUInt32},     {"uint32", Scalar::kUInt32},
      {"float", Scalar::kFloat32},  {"float32", Scalar::kFloat32}, {"double", Scalar::kFloat64},
      {"float64", Scalar::kFloat64}};
  for (const auto& entry : kNames)
    if (word == entry.name) {
      type = entry.type;
      return true;
    }
  return false;
}

std::size_t byte_size(Scalar type) {
  switch (type) {
    case Scalar::kInt8:
    case Scalar::kUInt8:
      return 1;
    case Scalar::kInt16:
    case Scalar::kUInt16:
      return 2;
    case Scalar::kInt32:
    case Scalar::kUInt32:
    case Scalar::kFloat32:
      return 4;
    case Scalar::kFloat64:
      return 8;
  }
  return 0;
}

bool is_integer(Scalar type) { return type != Scalar::kFloat32 && type != Scalar::kFloat64; }

struct Property {
  std::string name;
  bool is_list = false;
  Scalar count_type = Scalar::kUInt8;  // lists only
  Scalar value_type = Scalar::kFloat32;
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
  std::size_t body = 0;  // offset of the first byte after "end_header"
  int body_line = 0;     // number of the line after "end_header"
};

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

Header parse_header(std::string_view bytes, const std::string& name) {
  io_detail::LineCursor cursor(bytes);
  auto fail = [&](const std::string& what) -> void {
    throw InputError(name + ": header line " + std::to_string(cursor.number()) + ": " + what);
  };
  std::string_view line;
  if (bytes.substr(0, 3) != "ply" || !cursor.next(line) || line != "ply")
    throw InputError(name + ": not a PLY file; expected the first line to be 'ply'");
  Header header;
  bool has_format = false;
  for (;;) {
    if (!cursor.next(line))
      throw InputError(name + ": the file ends inside the PLY header (no 'end_header' line)");
    const std::vector<std::string_view> words = split_words(line);
    if (words.empty()) continue;
    const std::string_view keyword = words[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      if (words.size() != 1) fail("unexpected words after 'end_header'");
      break;
    }
    if (keyword == "format") {
      if (has_format) fail("a second 'format' line");
      if (!header.elements.empty()) fail("'format' must come before the first element");
      if (words.size() != 3)
        fail("expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      if (words[1] == "ascii") {
        header.format = Format::kAscii;
      } else if (words[1] == "binary_little_endian") {
        header.format = Format::kBinaryLittle;
      } else if (words[1] == "binary_big_endian") {
        header.format = Format::kBinaryBig;
      } else {
        fail("unknown PLY format " + quote(words[1]) +
             "; expected ascii, binary_little_endian or binary_big_endian");
      }
      if (words[2] != "1.0") fail("unsupported PLY version " + quote(words[2]) + "; expected 1.0");
      has_format = true;
    } else if (keyword == "element") {
      if (!has_format) fail("an element before the 'format' line");
      long long count = 0;
      if (words.size() != 3 || !io_detail::parse_integer(words[2], count))
        fail("expected 'element <name> <count>'");
      if (count < 0) fail("element " + std::string(words[1]) + " has a negative count");
      for (const Element& other : header.elements)
        if (other.name == words[1]) fail("element " + std::string(words[1]) + " is declared twice");
      header.elements.push_back({std::string(words[1]), count, {}});
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("a property before the first element");
      Property property;
      if (words.size() >= 2 && words[1] == "list") {
        if (words.size() != 5) fail("expected 'property list <count type> <value type> <name>'");
        property.is_list = true;
        if (!parse_scalar_type(words[2], property.count_type))
          fail("unknown scalar type " + quote(words[2]));
        if (!is_integer(property.count_type))
          fail("the count type of a list must be an integer type, not " + quote(words[2]));
        if (!parse_scalar_type(words[3], property.value_type))
          fail("unknown scalar type " + quote(words[3]));
        property.name = std::string(words[4]);
      } else {
        if (words.size() != 3) fail("expected 'property <type> <name>'");
        if (!parse_scalar_type(words[1], property.value_type))
          fail("unknown scalar type " + quote(words[1]));
        property.name = std::string(words[2]);
      }
      Element& element = header.elements.back();
      for (const Property& other : element.properties)
        if (other.name == property.name)
          fail("property " + property.name + " of element " + element.name + " is declared twice");
      element.properties.push_back(std::move(property));
    } else {
      fail("unknown header keyword " + quote(keyword));
    }
  }
  if (!has_format) throw InputError(name + ": the PLY header has no 'format' line");
  header.body = cursor.position();
  header.body_line = cursor.number() + 1;
  return header;
}

// Reads the body's values one at a time: whitespace separated tokens (ASCII) or packed bytes.
class BodyReader {
 public:
  BodyReader(std::string_view bytes, const Header& header, std::string name)
      : bytes_(bytes),
        pos_(header.body),
        line_(header.body_line),
        format_(header.format),
        name_(std::move(name)) {}

  void set_context(const Element& element, long long index) {
    element_ = &element;
    index_ = index;
  }

  // Integer values come back exactly; reals too (float widened to double).
  double read_real(const Property& property, Scalar type) {
    if (format_ == Format::kAscii) {
      const std::string_view token = next_token(property);
      if (is_integer(type)) return static_cast<double>(ascii_integer(token, property, type));
      double value = 0;
      if (!io_detail::parse_real(token, value))
        fail("expected a number for property " + property.name + ", found " + quote(token));
      return value;
    }
    if (is_integer(type)) return static_cast<double>(binary_integer(property, type));
    return binary_real(property, type);
  }

  long long read_integer(const Property& property, Scalar type) {
    if (format_ == Format::kAscii) return ascii_integer(next_token(property), property, type);
    return binary_integer(property, type);
  }

  // Skips a property, list or not, without interpreting its values.
  void skip(const Property& property) {
    long long n = 1;
    if (property.is_list) {
      n = read_integer(property, property.count_type);
      if (n < 0) fail("list property " + property.name + " has a negative length");
    }
    if (format_ == Format::kAscii) {
      for (long long k = 0; k < n; ++k) next_token(property);
    } else {
      const std::size_t size = byte_size(property.value_type);
      if (static_cast<unsigned long long>(n) > (bytes_.size() - pos_) / size) truncated(property);
      pos_ += static_cast<std::size_t>(n) * size;
    }
  }

  // Whatever follows the last element: only blanks may (ASCII), nothing may (binary).
  void finish() {
    if (format_ == Format::kAscii) {
      skip_blanks();
      if (pos_ < bytes_.size())
        throw InputError(name_ + ": line " + std::to_string(line_) +
                         ": unexpected data after the last element the header announces");
    } else if (pos_ < bytes_.size()) {
      throw InputError(name_ + ": " + std::to_string(bytes_.size() - pos_) +
                       " bytes follow the last element the header announces");
    }
  }

  std::size_t remaining() const { return bytes_.size() - pos_; }

  [[noreturn]] void fail(const std::string& what) const {
    std::string where = name_ + ": " + element_->name + " " + std::to_string(index_);
    if (format_ == Format::kAscii) where += " (line " + std::to_string(line_) + ")";
    throw InputError(where + ": " + what);
  }

 private:
  void skip_blanks() {
    while (pos_ < bytes_.size() && is_blank(bytes_[pos_])) {
      if (bytes_[pos_] == '\n' ||
          (bytes_[pos_] == '\r' && (pos_ + 1 == bytes_.size() || bytes_[pos_ + 1] != '\n')))
        ++line_;
      ++pos_;
    }
  }

  std::string_view next_token(const Property& property) {
    skip_blanks();
    if (pos_ >= bytes_.size()) truncated(property);
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !is_blank(bytes_[pos_])) ++pos_;
    return bytes_.substr(start, pos_ - start);
  }

  [[noreturn]] void truncated(const Property& property) const {
    fail("the file ends in the middle of property " + property.name);
  }

  long long ascii_integer(std::string_view token, const Property& property, Scalar type) const {
    long long value = 0;
    if (!io_detail::parse_integer(token, value))
      fail("expected an integer for property " + property.name + ", found " + quote(token));
    long long lo = 0, hi = 0;
    switch (type) {
      case Scalar::kInt8:
        lo = INT8_MIN, hi = INT8_MAX;
        break;
      case Scalar::kUInt8:
        lo = 0, hi = UINT8_MAX;
        break;
      case Scalar::kInt16:
        lo = INT16_MIN, hi = INT16_MAX;
        break;
      case Scalar::kUInt16:
        lo = 0, hi = UINT16_MAX;
        break;
      case Scalar::kInt32:
        lo = INT32_MIN, hi = INT32_MAX;
        break;
      default:
        lo = 0, hi = UINT32_MAX;
        break;
    }
    if (value < lo || value > hi)
      fail("value " + std::to_string(value) + " of property " + property.name +
           " does not fit its type");
    return value;
  }

  std::uint64_t raw(const Property& property, std::size_t size) {
    if (bytes_.size() - pos_ < size) truncated(property);
    std::uint64_t bits = 0;
    for (std::size_t k = 0; k < size; ++k) {
      const std::size_t at = format_ == Format::kBinaryLittle ? size - 1 - k : k;
      bits = (bits << 8) | static_cast<unsigned char>(bytes_[pos_ + at]);
    }
    pos_ += size;
    return bits;
  }

  long long binary_integer(const Property& property, Scalar type) {
    const std::uint64_t bits = raw(property, byte_size(type));
    switch (type) {
      case Scalar::kInt8:
        return static_cast<std::int8_t>(bits);
      case Scalar::kInt16:
        return static_cast<std::int16_t>(bits);
      case Scalar::kInt32:
        return static_cast<std::int32_t>(bits);
      default:
        return static_cast<long long>(bits);
    }
  }

  double binary_real(const Property& property, Scalar type) {
    const std::uint64_t bits = raw(property, byte_size(type));
    if (type == Scalar::kFloat32) {
      const std::uint32_t narrow = static_cast<std::uint32_t>(bits);
      float value;
      std::memcpy(&value, &narrow, sizeof value);
      return value;
    }
    double value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }

  std::string_view bytes_;
  std::size_t pos_;
  int line_;
  Format format_;
  std::string name_;
  const Element* element_ = nullptr;
  long long index_ = 0;
};

int find_property(const Element& element, std::string_view name) {
  for (std::size_t k = 0; k < element.properties.size(); ++k)
    if (element.properties[k].name == name) return static_cast<int>(k);
  return -1;
}

// Fewest bytes one instance of the element takes: a header cannot announce more instances than
// the body could hold, so reservations stay within the file's size.
std::size_t min_bytes(const Element& element, Format format) {
  std::size_t bytes = 0;
  for (const Property& property : element.properties)
    bytes += format == Format::kAscii
                 ? 2
                 : byte_size(property.is_list ? property.count_type : property.value_type);
  return bytes;
}

}  // namespace

PolygonMesh parse_ply(const std::string& bytes, const std::string& name) {
  const Header header = parse_header(bytes, name);
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  int x = -1, y = -1, z = -1, indices = -1;
  std::size_t needed = 0;
  for (const Element& element : header.elements) {
    const std::size_t each = min_bytes(element, header.format);
    const std::size_t available = bytes.size() - header.body;
    // The last ASCII value needs no separator after it.
    const std::size_t body = available + (header.format == Format::kAscii ? 1 : 0);
    if (each > 0 && static_cast<unsigned long long>(element.count) > body / each)
      throw InputError(name + ": the header announces " + std::to_string(element.count) + " " +
                       element.name + " elements of at least " + std::to_string(each) +
                       " bytes each, but only " + std::to_string(available) +
                       " bytes follow the header");
    needed += each * static_cast<std::size_t>(element.count);
    if (needed > body)
      throw InputError(name + ": the header announces more elements than the " +
                       std::to_string(available) + " bytes after it can hold");
    if (element.name == "vertex") {
      vertex = &element;
      x = find_property(element, "x");
      y = find_property(element, "y");
      z = find_property(element, "z");
      for (const auto& [index, axis] : {std::pair{x, "x"}, std::pair{y, "y"}, std::pair{z, "z"}}) {
        if (index < 0) throw InputError(name + ": element vertex has no property " + axis);
        if (element.properties[index].is_list)
          throw InputError(name + ": property " + axis + " of element vertex is a list; " +
                           "expected a scalar");
      }
      if (element.count > INT_MAX)
        throw InputError(name + ": too many vertices (" + std::to_string(element.count) + ")");
    } else if (element.name == "face") {
      face = &element;
      indices = find_property(element, "vertex_indices");
      if (indices < 0) indices = find_property(element, "vertex_index");
      if (indices < 0)
        throw InputError(name + ": element face has no list property vertex_indices " +
                         "(or vertex_index)");
      const Property& list = element.properties[indices];
      if (!list.is_list)
        throw InputError(name + ": property " + list.name + " of element face is not a list");
      if (!is_integer(list.value_type))
        throw InputError(name + ": property " + list.name +
                         " of element face must hold integers, not reals");
      if (element.count > INT_MAX)
        throw InputError(name + ": too many faces (" + std::to_string(element.count) + ")");
    }
  }
  if (face && face->count > 0 && !vertex)
    throw InputError(name + ": the file has faces but no element vertex");
  const long long nv = vertex ? vertex->count : 0;

  PolygonMesh mesh;
  BodyReader body(bytes, header, name);
  std::vector<int> corners;
  for (const Element& element : header.elements) {
    const bool is_vertex = &element == vertex, is_face = &element == face;
    if (is_vertex) mesh.positions.reserve(static_cast<std::size_t>(element.count));
    if (is_face) mesh.face_start.reserve(static_cast<std::size_t>(element.count) + 1);
    // An element without properties occupies no bytes, whatever its count.
    if (element.properties.empty()) continue;
    for (long long i = 0; i < element.count; ++i) {
      body.set_context(element, i);
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int k = 0; k < static_cast<int>(element.properties.size()); ++k) {
        const Property& property = element.properties[k];
        if (is_vertex && (k == x || k == y || k == z)) {
          p[k == x ? 0 : k == y ? 1 : 2] = body.read_real(property, property.value_type);
        } else if (is_face && k == indices) {
          const long long n = body.read_integer(property, property.count_type);
          if (n < 3)
            body.fail("the face has " + std::to_string(n) + " corners; a polygon needs at least 3");
          if (n > nv)
            body.fail("the index list has " + std::to_string(n) +
                      " entries but the mesh has only " + std::to_string(nv) + " vertices");
          corners.clear();
          for (long long c = 0; c < n; ++c) {
            const long long v = body.read_integer(property, property.value_type);
            if (v < 0 || v >= nv)
              body.fail("corner " + std::to_string(c) + " uses vertex " + std::to_string(v) +
                        "; expected 0 <= index < " + std::to_string(nv));
            corners.push_back(static_cast<int>(v));
          }
          mesh.add_face(corners);
        } else {
          body.skip(property);
        }
      }
      if (is_vertex) mesh.positions.push_back(p);
    }
  }
  body.finish();
  return mesh;
}

}  // namespace manifold_uv
