// read_polygon: extension dispatch to the format readers.
#include "geometry/polygon_io.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "geometry/geojson_reader.hpp"
#include "geometry/input_error.hpp"
#include "geometry/poly_txt_reader.hpp"
#include "geometry/triangle_poly_reader.hpp"
#include "geometry/validate.hpp"

namespace quadra::geometry {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

RawPolygon read_polygon(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  enum class Format { text, triangle, geojson } format;
  if (ends_with(lower, ".txt")) {
    format = Format::text;  // .poly.txt included
  } else if (ends_with(lower, ".poly")) {
    format = Format::triangle;
  } else if (ends_with(lower, ".geojson") || ends_with(lower, ".json")) {
    format = Format::geojson;
  } else {
    throw InputError(
        path + ": unknown polygon format (expected .poly.txt, .txt, .poly, .geojson or .json)");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open: " +
                     (errno ? std::string(std::strerror(errno)) : std::string("unreadable file")));
  }
  switch (format) {
    case Format::text:
      return read_poly_txt(in, path);
    case Format::triangle:
      return read_triangle_poly(in, path);
    default:
      return read_geojson(in, path);
  }
}

Polygon load_polygon(const std::string& path) { return validate(read_polygon(path)).polygon; }

}  // namespace quadra::geometry
