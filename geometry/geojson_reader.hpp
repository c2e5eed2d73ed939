#pragma once
// Reader for GeoJSON (RFC 7946) polygons.
//
// Accepted top levels: a geometry "Polygon" or "MultiPolygon"; a "Feature" whose geometry is one
// of those; a "FeatureCollection", of which the FIRST feature with a Polygon/MultiPolygon
// geometry is read (later features are ignored; features with other or null geometry are
// skipped). A MultiPolygon must hold exactly one polygon. Rings are read as given (the repeated
// closing position stays in the RawRing and is dropped by validate()); a position's third and
// further numbers (altitude) are ignored. GeoJSON has no line numbers: RawRing::lines are 0 and
// validation messages use ring r = coordinates[r] and vertex i = coordinates[r][i].
//
// Errors (InputError) name the file and the JSON path, e.g.
// "FILE: $.features[0].geometry.coordinates: MultiPolygon with 3 polygons; Quadra meshes one
// polygon", "FILE: $.coordinates[0][2][1]: expected a number, found string",
// "FILE: invalid JSON: <parser message with line and column>".
#include <istream>
#include <string>

#include "geometry/polygon.hpp"

namespace quadra::geometry {

/// Reads a GeoJSON stream. Inputs: in, source name used in messages.
/// Output: outer ring then holes as read. Throws InputError.
RawPolygon read_geojson(std::istream& in, const std::string& source);

}  // namespace quadra::geometry
