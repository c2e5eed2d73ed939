#pragma once
// The guaranteed fallback (DESIGN §6): a ring of quads along the boundary, then the strictly
// convex inner polygon cut into quads by a ladder of diagonals. Proof: docs/algorithms-fill.md.
#include <optional>
#include <vector>

#include "mesh/fill_plan.hpp"

namespace quadra::mesh {

/// A point strictly inside a convex ring (exact check against every edge), or std::nullopt.
std::optional<Point2> strict_interior_point(const std::vector<Point2>& ring);

/// Quads (ladder of diagonals) of a strictly convex polygon with an even number of vertices,
/// given by indices: (v[s+j], v[s+j+1], v[s−2−j], v[s−1−j]) for the start s of best quality.
std::vector<PlanQuad> ladder_quads(const std::vector<Point2>& pts,
                                   const std::vector<std::uint32_t>& v);

/// The ring-and-ladder plan of a convex ring with an even number >= 4 of nodes (flat nodes
/// allowed): every variant tried is checked exactly and the best kept; the circle ring is valid
/// by construction. Throws std::logic_error if no variant passes the exact check.
FillPlan ring_fan_plan(const std::vector<Point2>& ring);

}  // namespace quadra::mesh
