#pragma once
// Structured fill: quad-like faces with matching opposite side counts, by transfinite
// interpolation (a discrete Coons patch), planned before the DCEL is touched.
#include <array>
#include <optional>
#include <vector>

#include "mesh/dcel.hpp"
#include "mesh/fill_plan.hpp"

namespace quadra::mesh {

/// Interior angle (degrees) below which a node counts as a corner of a structured patch.
inline constexpr double kCornerAngleDeg = 150.0;

/// The 4 corners of a quad-like ring (positions in the ring, CCW) when exactly 4 nodes have an
/// interior angle below kCornerAngleDeg (and are strictly convex, exactly) and opposite sides
/// have equal sub-edge counts; std::nullopt otherwise.
std::optional<std::array<std::size_t, 4>> structured_corners(const std::vector<Point2>& ring);

/// Transfinite-interpolation plan of a quad-like ring with the given corners: (n × m) quads,
/// (n − 1)(m − 1) interior nodes. Not validated (call plan_is_valid).
FillPlan structured_plan(const std::vector<Point2>& ring, const std::array<std::size_t, 4>& c);

/// Inserts a structured plan of n x m quads (as structured_plan builds it for face f, with the
/// face's nodes in face_halfedges order) into the DCEL: one chord per grid row, then the columns
/// of each row strip from right to left, so every split_face relabels O(n) or O(1) half-edges:
/// O(n·m) in all, without the general peeler's hash maps. The geometry is the plan's, checked
/// beforehand. Input: f, the plan, n = quads per row, m = rows. Output: f and new faces = quads.
void insert_structured_plan(Dcel& dcel, FaceId f, const FillPlan& plan, std::size_t n,
                            std::size_t m);

}  // namespace quadra::mesh
