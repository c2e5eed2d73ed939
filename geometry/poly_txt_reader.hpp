#pragma once
// Reader for Quadra's polygon text format (.poly.txt).
//
// Format: one vertex "x y" a line (separated by blanks and/or one comma: "x, y"); '#' starts a
// comment to the end of the line; a blank line or a line "hole" (any case) ends the current
// ring and starts the next one. The first ring is the outer ring, the others are holes. Several
// blank lines (or "hole" lines) in a row start only one ring; a "hole" line before any vertex is
// an error. A UTF-8 byte-order mark and CR-LF line ends are accepted. Numbers are read with
// std::from_chars (locale independent; "nan" and "inf" parse and are rejected later by validate(),
// naming FILE:LINE).
//
// Errors (InputError): "FILE:LINE: 'tok' is not a number";
// "FILE:LINE: expected 2 coordinates 'x y', found N"; "FILE:LINE: 'hole' before the outer ring".
#include <istream>
#include <string>

#include "geometry/polygon.hpp"

namespace quadra::geometry {

/// Reads a polygon text stream. Inputs: in, source name used in messages.
/// Output: the rings as read, with the 1-based line of each vertex. Throws InputError.
RawPolygon read_poly_txt(std::istream& in, const std::string& source);

}  // namespace quadra::geometry
