#pragma once
// Reader for Jonathan Shewchuk's Triangle .poly files
// (https://www.cs.cmu.edu/~quake/triangle.poly.html).
//
// Sections: "<#vertices> <dim=2> <#attributes> <#markers>", vertex lines "<id> <x> <y> [attrs]
// [marker]" (ids consecutive from 0 or 1), "<#segments> <#markers>", segment lines "<id> <v1>
// <v2> [marker]", "<#holes>", hole lines "<id> <x> <y>"; the optional regional-attribute section
// is ignored. '#' starts a comment; blank lines are skipped.
//
// Rings: segments are chained into closed loops (each vertex must end exactly two segments).
// The loop that is inside no other loop is the outer ring (there must be exactly one); every
// other loop must contain a hole point (exact point-in-ring test) and becomes a hole. Rings are
// listed outer first, then holes in order of their first segment. A ring's vertex i is the i-th
// vertex met walking the loop from its lowest-numbered segment, in that segment's direction;
// RawRing::lines gives each vertex's line, so validation messages point into the file.
//
// Errors (InputError, "FILE:LINE: ..."): malformed or missing numbers and counts, dimension not
// 2, vertices in a separate .node file (#vertices 0), ids out of order, segment endpoints out of
// range or equal, a vertex on no segment or on 1 or more than 2 segments, no segments, several
// outer loops, an inner loop with no hole point, a hole point in the domain but in no hole loop.
#include <istream>
#include <string>

#include "geometry/polygon.hpp"

namespace quadra::geometry {

/// Reads a Triangle .poly stream. Inputs: in, source name used in messages.
/// Output: outer ring then holes, with vertex lines. Throws InputError.
RawPolygon read_triangle_poly(std::istream& in, const std::string& source);

}  // namespace quadra::geometry
