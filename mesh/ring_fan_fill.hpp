#pragma once
// The guaranteed fallback (DESIGN §6): a ring of quads along the boundary, then the strictly
// convex inner polygon cut into quads by a ladder of diagonals. Proof: docs/algorithms-fill.md.
#include <optional>
#include <vector>

#include "mesh/fill_plan.hpp"

namespace quadra::mesh {

/// A point strictly left of every edge line of the ring (exact check), i.e. in the open kernel:
/// tried are the mean of the strictly convex corners, of the sharp corners, the area centroid and
/// the vertex mean. std::nullopt if none qualifies.
std::optional<Point2> strict_interior_point(const std::vector<Point2>& ring);

/// Quads (ladder of diagonals) of a convex polygon with an even number of vertices, given by
/// indices: (v[s+j], v[s+j+1], v[s−2−j], v[s−1−j]) for the start s of best quality among
/// evenly spaced starts and those at the corners; every rung is checked exactly (flat runs can
/// give degenerate ones), and the result is empty when no start gives only convex rungs.
std::vector<PlanQuad> ladder_quads(const std::vector<Point2>& pts,
                                   const std::vector<std::uint32_t>& v);

/// The ring-and-ladder plan of a ring with an even number >= 4 of nodes, convex (flat nodes
/// allowed) or star-shaped about strict_interior_point (the proof needs only that point): every
/// variant tried is checked exactly and the best kept; the circle ring is valid by construction.
/// Throws std::logic_error if no variant passes the exact check.
FillPlan ring_fan_plan(const std::vector<Point2>& ring);

/// False if every plan ring_fan_plan can return for this ring has a quad whose scaled Jacobian
/// is below min_jacobian: no variant it tries, about either centre it may use, has ring quads
/// (between the ring and the variant's inner ring, the plan's outer layer) all reaching it.
/// True otherwise, and when the ring has no strictly interior point. Costs the ring quads only.
bool ring_fan_may_reach(const std::vector<Point2>& ring, double min_jacobian);

}  // namespace quadra::mesh
