#pragma once
// Chords: the edges that the decomposition and the splitters add, subdivided with parity.
#include <cstdint>
#include <vector>

#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// Name of the Dcel half-edge attribute (uint32) naming the straight construction line a
/// half-edge lies on: an input side (consecutive input edges through an exactly flat vertex
/// share one) or a chord; kNoTag if none. Steiner nodes are placed on such lines in doubles,
/// so they are flat only up to rounding; a corner whose two half-edges carry the same line id
/// is flat by construction (see is_reflex_corner in convex_decomposition.hpp).
inline constexpr const char* kLineAttribute = "line";

/// Line id given to a chord whose first piece is the half-edge h (unique while h lives).
[[nodiscard]] inline std::uint32_t chord_line_id(HalfedgeId h) {
  return 0x80000000u | (h.idx() >> 1);
}

/// Node k (0..m) of a chord p -> q of m segments, exactly as subdivide_chord_edge places it
/// (the same double expression, so exact tests on it predict the built geometry). Symmetric:
/// chord_point(p, q, k, m) == chord_point(q, p, m - k, m) bit for bit, since the point is
/// always interpolated from the lexicographically smaller end; a chord built from either end
/// gets the nodes its validity was checked on.
[[nodiscard]] inline Point2 chord_point(Point2 p, Point2 q, std::uint32_t k, std::uint32_t m) {
  if (k == 0) return p;
  if (k == m) return q;
  if (q.x < p.x || (q.x == p.x && q.y < p.y)) return chord_point(q, p, m - k, m);
  const double t = double(k) / m;
  return Point2{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
}

/// Splits the straight edge of h into m equal pieces (m − 1 new nodes, evenly spaced from
/// origin(h)) and gives all pieces, both sides, the line id chord_line_id(h). Returns the
/// last piece (the one ending at the old target(h)); h stays the first piece. O(m).
HalfedgeId subdivide_chord_edge(Dcel& dcel, HalfedgeId h, std::uint32_t m);

/// Like subdivide_chord_edge, but the new nodes are the given points (in order from origin(h);
/// they must lie on the segment, strictly ordered): interior.size() + 1 pieces. O(pieces).
HalfedgeId subdivide_chord_edge_through(Dcel& dcel, HalfedgeId h,
                                        const std::vector<Point2>& interior);

/// Parity-correct segment count of a chord of the given length: the count m >= 1 nearest
/// length / a with m ≡ n1 (mod 2), where n1 is the number of sub-edges the chord leaves on
/// one side of the face (DESIGN §4). Inputs: length, a > 0 in polygon units; n1 >= 1.
std::uint32_t parity_chord_count(double length, double a, std::uint32_t n1);

/// Splits face f by a straight chord from origin(ei) to origin(ej) made of m equal segments
/// (m − 1 new interior nodes). Returns the new face (see Dcel::split_face for which side).
FaceId add_chord(Dcel& dcel, FaceId f, HalfedgeId ei, HalfedgeId ej, std::uint32_t m);

/// Like add_chord, with the chord's nodes at the given points (from origin(ei) to origin(ej)).
FaceId add_chord_through(Dcel& dcel, FaceId f, HalfedgeId ei, HalfedgeId ej,
                         const std::vector<Point2>& interior);

// Conditioning of chords (floating point, a preference; validity stays exact). A collinear run
// of the input, rounded off its line, lets an exactly valid chord pass a node at 1e-17 and
// leave a sliver no double fits in. A well-conditioned chord keeps chord_clearance from every
// node and edge it does not end on, the neighbours of its ends included. The clearance is in
// ulps (plus a tiny share of a), not an angle: a needle of the input is thin but meshable,
// and every chord across it is nearly parallel to its sides.

/// True if the chord from `at` towards q passes the node e (a neighbour of `at`, ahead of it
/// along the chord) closer than clearance; a node behind `at` (the chord continues an edge)
/// is never near.
[[nodiscard]] bool passes_near(Point2 at, Point2 e, Point2 q, double clearance);

/// Least distance of a well-conditioned chord from nodes and edges it does not end on:
/// max(1e-6 · a, 256 ulps of `magnitude`), magnitude the largest |coordinate| near the chord.
/// (1e-9 · a let a chord pass 4.5e-11 from an input vertex, where a later ray put a node that a
/// float checker, at 1e-9 of the diagonal, read as the vertex itself.)
[[nodiscard]] double chord_clearance(double a, double magnitude);

/// Number of half-edges from ei (inclusive) to ej (exclusive) along their common cycle.
std::uint32_t cycle_distance(const Dcel& dcel, HalfedgeId ei, HalfedgeId ej);

}  // namespace quadra::mesh
