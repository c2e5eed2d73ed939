#pragma once
// The shape of one face as the splitters see it: its cycle, exact turns, corners and sides.
#include <cstdint>
#include <vector>

#include "mesh/dcel.hpp"
#include "mesh/structured_fill.hpp"  // kCornerAngleDeg: one notion of corner for split and fill

namespace quadra::mesh {

/// k mod n for k < 2n (a cycle index one lap ahead at most), without a division: the planners
/// step around face cycles in their innermost loops.
[[nodiscard]] inline std::uint32_t wrap(std::uint32_t k, std::uint32_t n) {
  return k >= n ? k - n : k;
}

/// A snapshot of a face's outer cycle with per-node geometry.
struct FaceShape {
  std::vector<HalfedgeId> halfedges;  ///< cycle, halfedges[i] leaves node i
  std::vector<Point2> points;         ///< points[i] = origin of halfedges[i]
  std::vector<int> turn;      ///< exact orientation(prev, cur, next): +1 convex, 0 flat, -1 reflex
  std::vector<double> angle;  ///< interior angle at node i, degrees
  std::vector<std::uint32_t> corners;  ///< indices with angle < kCornerAngleDeg, ascending
  /// to_turn[i]: steps from node i to the first node at or after it (cyclically) with a strict
  /// turn (turn != 0), n if there is none; chord_is_interior's arcs in O(1).
  std::vector<std::uint32_t> to_turn;
  double area = 0.0;  ///< signed area (> 0 for a bounded face)

  /// Number of nodes (= half-edges) of the cycle.
  [[nodiscard]] std::uint32_t size() const { return std::uint32_t(points.size()); }
};

/// Reads face f of dcel into a FaceShape; O(size f). A node whose two half-edges lie on the
/// same construction line (kLineAttribute) is flat by construction: turn 0, angle 180°.
FaceShape face_shape(Dcel& dcel, FaceId f);

/// Sub-edge counts of the sides between consecutive corners (side j runs from corners[j] to
/// corners[j + 1 mod k]); empty when the face has fewer than 2 corners.
std::vector<std::uint32_t> side_counts(const FaceShape& shape);

/// True if the open chord between nodes i and j of a face with no reflex node lies strictly
/// inside it: both arcs between i and j contain a node with a strict (exact) turn.
bool chord_is_interior(const FaceShape& shape, std::uint32_t i, std::uint32_t j);

/// Floating point, for a chord that chord_is_interior accepts: it is well-conditioned
/// (chord.hpp): the four nodes next to its ends keep chord_clearance(a, ·) from it, so neither
/// piece is a rounding-level sliver, and neither piece has angles under 1° at both of the
/// chord's ends (a piece inside that thin a triangle). O(1).
bool chord_is_conditioned(const FaceShape& shape, std::uint32_t i, std::uint32_t j, double a);

}  // namespace quadra::mesh
