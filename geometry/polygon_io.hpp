#pragma once
// Reading a polygon file of any supported format, chosen by the file name's extension.
//
//   .poly.txt, .txt     Quadra polygon text (geometry/poly_txt_reader.hpp)
//   .poly               Triangle .poly      (geometry/triangle_poly_reader.hpp)
//   .geojson, .json     GeoJSON             (geometry/geojson_reader.hpp)
// Extensions are matched case-insensitively. The result is not validated: call validate().
#include <string>

#include "geometry/polygon.hpp"

namespace quadra::geometry {

/// Reads the polygon file at `path`; RawPolygon::source is `path` as given.
/// Throws InputError for an unreadable file ("FILE: cannot open: <reason>"), an unknown
/// extension, or a parse error in the file.
RawPolygon read_polygon(const std::string& path);

/// Reads and validates in one step: read_polygon(path) then validate(); returns the polygon.
Polygon load_polygon(const std::string& path);

}  // namespace quadra::geometry
