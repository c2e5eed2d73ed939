#pragma once
// Validation of a polygon as read: exact-predicate checks, small repairs, source maps.
//
// Numbering in messages is the file's own: ring 0 is the outer ring, ring r >= 1 is hole r-1
// (written "ring 1 (hole 0)"); vertex i is the i-th vertex of that ring as read (0-based, the
// repeated closing vertex of GeoJSON included); edge j joins file vertices j and j+1 (mod the
// ring's file size). Where the format has line numbers the message says FILE:LINE (the line of
// the vertex concerned) or lists the lines of an edge's two vertices.
//
// Rejected (InputError): no ring; a ring with fewer than 3 distinct vertices; non-finite
// coordinates; a ring whose vertices are all collinear (zero area); a spike (the boundary folds
// back on itself at a vertex); a repeated non-consecutive vertex; two edges crossing (both edges
// and the crossing point, computed in doubles); a vertex touching a non-adjacent edge; a hole
// crossing, touching or outside the outer ring; a hole inside, crossing or touching another hole.
// Every decision uses exact predicates (geometry/predicates.hpp), never an epsilon.
//
// Repaired (and reported in ValidationReport::repairs, in file order):
//   "ring R (...): dropped duplicate vertex K (equal to vertex J)"  consecutive duplicates; the
//       first vertex of a run of equal vertices is kept;
//   "ring R (...): dropped closing vertex K (equal to vertex 0)"   repeats of vertex 0 at the end;
//   "ring 0 (outer): reversed clockwise ring to counter-clockwise";
//   "ring R (hole H): reversed counter-clockwise hole to clockwise".
// Exactly collinear (180 degree) vertices are kept.
//
// Source maps of each validated Ring:
//   source_vertex[i] = file index of points[i] (the kept first vertex of its run);
//   source_edge[i]   = the file edge that actually runs between the file vertices of points[i]
//       and points[i+1]: when duplicates of a vertex were dropped, that is the edge that ends at
//       the first vertex of the next run (the one leaving the last duplicate). Reversal keeps
//       vertex 0 first and maps each reversed edge to the same file edge.
//
// Cost: O(n log n) for n vertices overall (an R-tree on edge bounding boxes gives the candidate
// pairs for the exact crossing tests; point-in-ring for hole containment uses the same tree).
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/polygon.hpp"

namespace quadra::geometry {

/// The result of validate(): the usable polygon and what was changed to get it.
struct ValidationReport {
  Polygon polygon;                            ///< validated polygon (outer CCW, holes CW)
  std::vector<std::string> repairs;           ///< one line per repair, in file order
  std::vector<int> orientation_as_read;       ///< per file ring: +1 counter-clockwise, -1 clockwise
  std::vector<std::size_t> vertices_as_read;  ///< per file ring: vertex count in the file
};

/// Checks and repairs a polygon as read.
/// Inputs: raw, rings as read (raw.source names the file in messages, "<inline>" if empty).
/// Output: the validated polygon with source maps, the repairs made and the orientations as read.
/// Throws InputError for unusable input; the message names file, ring, vertex/edge and point.
ValidationReport validate(const RawPolygon& raw);

/// Name of file ring r in messages: "ring 0 (outer)" or "ring r (hole r-1)".
std::string ring_label(std::size_t r);

}  // namespace quadra::geometry
