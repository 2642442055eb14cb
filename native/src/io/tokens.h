#pragma once
// Private to the readers: exact number parsing and quoting of offending tokens.
#include <string>
#include <string_view>

namespace manifold_uv::io_detail {

/// Parses the whole token as a decimal real (optional sign, "inf"/"nan" allowed), correctly
/// rounded, independent of the C locale. False if any character is left over or the value is
/// too large for a double; values too small for one read as zero.
bool parse_real(std::string_view token, double& value);

/// Parses the whole token as a decimal integer (optional sign). False on overflow or junk.
bool parse_integer(std::string_view token, long long& value);

/// The token for an error message: quoted, at most 32 characters, control bytes as '?'.
std::string quote(std::string_view token);

/// Whitespace between tokens in OFF and ASCII PLY.
inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

/// The text without a leading UTF-8 byte order mark, which some Windows tools write.
inline std::string_view without_bom(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

/// Lines of a text as tinyobjloader splits them: "\n", "\r\n" and a lone "\r" end a line, and a
/// last line without an ending still counts.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  /// The next line without its ending, or false at the end of the text.
  bool next(std::string_view& line);
  /// 1-based number of the line last returned.
  int number() const { return number_; }
  /// Offset of the first byte after the line last returned (and its ending).
  std::size_t position() const { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

}  // namespace manifold_uv::io_detail
