#pragma once
// Exact geometric predicates on double-precision points (CGAL
// Exact_predicates_inexact_constructions kernel behind a CGAL-free interface). Every *decision* in
// Quadra goes through these; only the constructions (e.g. segment_intersection_point) are computed
// in doubles.
#include <span>

#include "geometry/point.hpp"

namespace quadra::geometry {

/// Exact orientation of the triple (a, b, c).
/// Inputs: a, b, c points (any units). Output: +1 if c is left of the directed line a->b
/// (counter-clockwise turn), -1 if right (clockwise turn), 0 if the three points are collinear.
int orientation(const Point2& a, const Point2& b, const Point2& c);

/// Exact test that q lies on the closed segment [p, r], given that p, q, r are collinear
/// (CGAL's collinear_are_ordered_along_line). Inputs: p, q, r. Output: true if q is between.
bool collinear_are_ordered_along_line(const Point2& p, const Point2& q, const Point2& r);

/// Exact test that point p lies on the closed segment [a, b] (endpoints included).
/// Inputs: p, segment endpoints a, b (a may equal b). Output: true if p is on the segment.
bool point_on_segment(const Point2& p, const Point2& a, const Point2& b);

/// Exact test that the closed segments [a, b] and [c, d] share at least one point.
/// Inputs: endpoints of both segments. Output: true if they intersect or touch.
bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// Exact test that [a, b] and [c, d] cross properly: a single common point interior to both,
/// with the four endpoints in strictly general position (no endpoint on the other segment).
/// Inputs: endpoints of both segments. Output: true for a proper crossing.
bool segments_cross_properly(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// Intersection point of the supporting lines of [a, b] and [c, d], constructed in doubles.
/// Inputs: endpoints of two non-parallel segments. Output: the crossing point (a construction,
/// not exact; use only for messages and Steiner points). Parallel input returns a's coordinates.
Point2 segment_intersection_point(const Point2& a, const Point2& b, const Point2& c,
                                  const Point2& d);

/// Where a point lies with respect to a closed ring.
enum class RingSide { inside, on_boundary, outside };

/// Exact point-in-ring test (even-odd crossing rule with exact orientations, so it is defined
/// for any ring, simple or not). Inputs: ring vertices (implicitly closed, any orientation, no
/// repeated closing vertex needed), query point p. Output: inside / on_boundary / outside.
RingSide point_in_ring(std::span<const Point2> ring, const Point2& p);

}  // namespace quadra::geometry
