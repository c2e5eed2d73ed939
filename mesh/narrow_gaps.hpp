#pragma once
// A vertex of the input within a few ulps of an edge it is not on: no room at that precision.
#include "geometry/polygon.hpp"

namespace quadra::mesh {

/// Vertices nearer than this many ulps (of the vertex's largest coordinate) to an edge they are
/// not on are refused by check_narrow_gaps.
inline constexpr double kMinUlpsGap = 8.0;

/// Throws geometry::InputError naming the vertex and the edge when a vertex of a valid polygon
/// lies within kMinUlpsGap ulps of an edge it is not an end of: the polygon does not cross
/// itself, but nothing fits between them (a mesh fuzzer finding: a reflex vertex near 32768
/// half an ulp from an edge left decompose_convex without a chord). O(n log n), an rtree of
/// the edges. Input: the validated polygon (outer ring and holes).
void check_narrow_gaps(const geometry::Polygon& polygon);

}  // namespace quadra::mesh
