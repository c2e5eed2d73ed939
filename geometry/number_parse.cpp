// Token splitting and number parsing for the text readers.
#include "geometry/number_parse.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "geometry/input_error.hpp"

namespace quadra::geometry {

namespace {

/// The token as it goes into a message: control and non-ASCII bytes as \xHH (a NUL byte cut
/// the message short where it was printed), at most 40 characters of it.
std::string printable(std::string_view token) {
  static const char* kHex = "0123456789abcdef";
  std::string out;
  for (const char ch : token.substr(0, 40)) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out += ch;
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (token.size() > 40) out += "...";
  return out;
}

}  // namespace

std::vector<std::string_view> split_coordinates(std::string_view text) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  auto is_sep = [](char c) {
    return c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\f' || c == '\v';
  };
  while (i < text.size()) {
    while (i < text.size() && is_sep(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !is_sep(text[i])) ++i;
    if (i > start) tokens.push_back(text.substr(start, i - start));
  }
  return tokens;
}

double parse_number(std::string_view token, const std::string& where) {
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec == std::errc::invalid_argument || ptr != digits.data() + digits.size()) {
    throw InputError(where + "'" + printable(token) + "' is not a number");
  }
  if (ec == std::errc::result_out_of_range) {
    // Underflow is a tiny number (keep strtod's rounding); overflow is an error.
    value = std::strtod(std::string(digits).c_str(), nullptr);
    if (std::isinf(value)) {
      throw InputError(where + "'" + printable(token) + "' is out of the range of a double");
    }
  }
  return value;
}

long long parse_count(std::string_view token, const std::string& where) {
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || ec != std::errc() || ptr != token.data() + token.size() || value < 0) {
    throw InputError(where + "'" + printable(token) + "' is not a non-negative integer");
  }
  return value;
}

}  // namespace quadra::geometry
