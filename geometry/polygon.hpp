#pragma once
// Polygons as read from a file (RawPolygon) and after validation (Polygon).
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/point.hpp"

namespace quadra::geometry {

/// One ring exactly as read: points in file order, with the line each came from (0 if unknown).
struct RawRing {
  std::vector<Point2> points;        ///< vertices in file order (a repeated closing vertex may be present)
  std::vector<std::uint32_t> lines;  ///< 1-based source line of each vertex, or 0 when the format has none
};

/// A polygon as read: rings[0] is the outer ring, the others are holes; nothing is checked yet.
struct RawPolygon {
  std::string source;          ///< file name (or "<inline>") used in messages
  std::vector<RawRing> rings;  ///< outer ring first, then holes
};

/// A validated ring: no consecutive duplicates, no closing repeat. The outer ring is counter-
/// clockwise and holes are clockwise, so the domain is always on the left of each ring.
struct Ring {
  std::vector<Point2> points;              ///< vertices, in meshing order
  std::vector<std::uint32_t> source_vertex;  ///< index of each vertex in the file's own ring
  /// File edge index of edge i (points[i] -> points[i+1 mod n]): the edge of the file's ring that
  /// joins the same two vertices (edge j of the file joins file vertices j and j+1).
  std::vector<std::uint32_t> source_edge;
};

/// A validated polygon with holes, ready for meshing.
struct Polygon {
  Ring outer;               ///< counter-clockwise outer boundary
  std::vector<Ring> holes;  ///< clockwise holes, strictly inside the outer ring, disjoint
};

}  // namespace quadra::geometry
