#pragma once
// Templates for faces of 4, 6, 8 and 10 nodes (DESIGN §6): centre-node patterns and chord
// splits into smaller even pieces, searched exhaustively, checked exactly, best kept.
#include <optional>
#include <vector>

#include "mesh/fill_plan.hpp"

namespace quadra::mesh {

/// Largest ring size handled by templates.
inline constexpr std::size_t kMaxTemplateNodes = 10;

/// The best valid template plan (highest plan_score, every quad strictly convex, exact) of a
/// ring of 4, 6, 8 or 10 nodes; std::nullopt if none is valid or the size is not handled.
std::optional<FillPlan> best_template_plan(const std::vector<Point2>& ring);

}  // namespace quadra::mesh
