#pragma once
// Measures of rings and polygons: signed area (a construction, in doubles) and the decisions
// orientation / reflex count (exact predicates).
#include <cstddef>
#include <span>

#include "geometry/point.hpp"
#include "geometry/polygon.hpp"

namespace quadra::geometry {

/// Signed area of a ring by the shoelace formula, in doubles.
/// Inputs: ring vertices (implicitly closed). Output: area in squared input units, positive for a
/// counter-clockwise ring, negative for a clockwise one.
double signed_area(std::span<const Point2> ring);

/// Signed area of a validated polygon: outer area minus the hole areas (squared input units).
double signed_area(const Polygon& polygon);

/// Exact orientation of a simple ring, decided at its lexicographically smallest vertex.
/// Inputs: vertices of a ring without consecutive duplicates or spikes. Output: +1 counter-
/// clockwise, -1 clockwise, 0 if undecidable there (all vertices collinear or degenerate ring).
int ring_orientation(std::span<const Point2> ring);

/// Number of reflex vertices of a ring whose domain lies on its left (validated outer rings and
/// holes alike): vertices where the boundary turns right (exact orientation < 0). Collinear
/// (180 degree) vertices are not reflex. Inputs: ring vertices. Output: the count.
std::size_t reflex_count(std::span<const Point2> ring);

/// Number of reflex vertices of a validated polygon, over the outer ring and all holes
/// (a convex corner of a hole is a reflex corner of the domain).
std::size_t reflex_count(const Polygon& polygon);

}  // namespace quadra::geometry
