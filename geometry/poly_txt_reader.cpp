// .poly.txt reader.
#include "geometry/poly_txt_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string_view>
#include <vector>

#include "geometry/input_error.hpp"
#include "geometry/number_parse.hpp"

namespace quadra::geometry {
namespace {

bool is_hole_marker(std::string_view s) {
  if (s.size() != 4) return false;
  std::string lower(s);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower == "hole";
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\f\v");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\f\v");
  return s.substr(first, last - first + 1);
}

}  // namespace

RawPolygon read_poly_txt(std::istream& in, const std::string& source) {
  RawPolygon poly;
  poly.source = source;
  RawRing current;
  auto end_ring = [&] {
    if (!current.points.empty()) poly.rings.push_back(std::move(current));
    current = RawRing{};
  };
  std::string line;
  std::uint32_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::string_view text(line);
    if (number == 1 && text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 BOM
    if (const auto hash = text.find('#'); hash != std::string_view::npos)
      text = text.substr(0, hash);
    text = trim(text);
    if (text.empty()) {
      end_ring();
      continue;
    }
    const std::string where = source + ":" + std::to_string(number) + ": ";
    if (is_hole_marker(text)) {
      if (poly.rings.empty() && current.points.empty()) {
        throw InputError(where + "'hole' before the outer ring");
      }
      end_ring();
      continue;
    }
    std::vector<std::string_view> tokens = split_coordinates(text);
    std::vector<double> values;
    for (std::string_view tok : tokens) values.push_back(parse_number(tok, where));
    if (values.size() != 2) {
      throw InputError(where + "expected 2 coordinates 'x y', found " +
                       std::to_string(values.size()));
    }
    current.points.push_back(Point2{values[0], values[1]});
    current.lines.push_back(number);
  }
  if (in.bad()) throw InputError(source + ": read error");
  end_ring();
  return poly;
}

}  // namespace quadra::geometry
