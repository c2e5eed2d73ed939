#pragma once
// A vertex of the input within a few ulps of an edge it is not on: no room at that precision.
#include "geometry/polygon.hpp"

namespace quadra::mesh {

/// Vertices nearer than this many ulps (of the vertex's largest coordinate) to an edge they are
/// not on are refused by check_narrow_gaps.
inline constexpr double kMinUlpsGap = 8.0;

/// Least width, in ulps, of a slit's cone of chords where a chord from its end can land: one
/// element (or the nearest edge ahead, if nearer) from its end. A slit of 11.6° near 4194304,
/// 15.8 ulps wide one element from its end, left no representable chord (mesh fuzzer run 10,
/// which 8 ulps let through); 32 leaves a margin of 2 over that finding.
inline constexpr double kMinUlpsAtSlit = 32.0;

/// Throws geometry::InputError naming the vertex and the edge when, in a valid polygon,
///  * a vertex lies within kMinUlpsGap ulps of an edge it is not an end of: the polygon does
///    not cross itself, but nothing fits between them (a mesh fuzzer finding: a reflex vertex
///    near 32768 half an ulp from an edge left decompose_convex without a chord);
///  * the end of a slit (a reflex corner of over 270°, slit angle φ) faces an edge at distance
///    D under min(a, its edges) along its bisector, with D · sin φ / sin β under kMinUlpsAtSlit
///    ulps (β the angle at which the bisector meets the edge): a chord from the end must leave
///    both angles under 180°, so it lies within φ of the bisector, and where it meets that edge
///    no double is (mesh fuzzer run 12: slits of 0.1°
///    whose ends are 64 and 114 ulps from a wall). Slits too narrow one element from their end
///    are check_sharp_corners' (quad_mesher.cpp).
/// O(n log n), an rtree of the edges. Input: the validated polygon (outer ring and holes), the
/// element size a.
void check_narrow_gaps(const geometry::Polygon& polygon, double a);

}  // namespace quadra::mesh
