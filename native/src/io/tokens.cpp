#include "tokens.h"

#include <charconv>
#include <limits>

namespace manifold_uv::io_detail {

bool parse_real(std::string_view token, double& value) {
  // from_chars rejects a leading '+', which OBJ, OFF and PLY writers do emit.
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value, std::chars_format::general);
  if (result.ec == std::errc::result_out_of_range && result.ptr == end) {
    // from_chars leaves value unset out of range. Too small to represent reads as a signed
    // zero, as strtod gives; too large is an error (no coordinate is meant to be infinite).
    const std::size_t e = token.find_first_of("eE");
    const bool negative_exponent =
        e != std::string_view::npos && e + 1 < token.size() && token[e + 1] == '-';
    const std::string_view integer_part = token.substr(0, token.find_first_of(".eE"));
    const bool below_one = e == std::string_view::npos &&
                           integer_part.find_first_not_of("+-0") == std::string_view::npos;
    if (!negative_exponent && !below_one) return false;
    value = token[0] == '-' ? -0.0 : 0.0;
    return true;
  }
  return result.ec == std::errc() && result.ptr == end;
}

bool parse_integer(std::string_view token, long long& value) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value, 10);
  return result.ec == std::errc() && result.ptr == end;
}

std::string quote(std::string_view token) {
  constexpr std::size_t kShown = 32;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    out += (c < 0x20 || c >= 0x7f) ? '?' : static_cast<char>(c);
  }
  if (token.size() > kShown) out += "...";
  return out + "'";
}

bool LineCursor::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t end = pos_;
  while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
  line = text_.substr(pos_, end - pos_);
  if (end < text_.size()) {
    const bool crlf = text_[end] == '\r' && end + 1 < text_.size() && text_[end + 1] == '\n';
    pos_ = end + (crlf ? 2 : 1);
  } else {
    pos_ = end;
  }
  ++number_;
  return true;
}

}  // namespace manifold_uv::io_detail
