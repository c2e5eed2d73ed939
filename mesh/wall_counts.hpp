#pragma once
// Part of stage 3: facing boundary walls of a four-corner face given matching sub-edge counts.
#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// For every four-corner face (corners as the splitters see them, kCornerAngleDeg) whose two
/// opposite sides are both boundary walls (every half-edge's twin in kOuter) with counts
/// differing by 2 or more, adds sub-edges to the side with fewer, so the counts match (or come
/// as close as an even number of new sub-edges allows without making any run of the side's
/// sub-edges shorter than 0.6·a), when one grid loses less than the transitions it saves.
/// The new nodes go onto the side's input edges, and the side's movable nodes (not input
/// vertices, not where the input edge changes) are spaced evenly between the fixed ones. Only
/// nodes of that face and kOuter move, the face stays convex and even. Skipped when every
/// boundary edge is axis-parallel (the orthogonal stations match already).
/// Input/Output: dcel after decompose_convex; a > 0 the element size (polygon units).
void match_wall_counts(Dcel& dcel, double a);

}  // namespace quadra::mesh
