#pragma once
// Stage 6: topological clean-up of the all-quad mesh by edge rotations (docs/algorithms-fill.md,
// "Edge rotations").
#include <cstddef>

#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// What rotate_edges did.
struct RotationStats {
  std::size_t rotations = 0;  ///< edges rotated
  long long cost_before = 0;  ///< summed valence cost before (see rotate_edges)
  long long cost_after = 0;   ///< and after
};

/// Rotates interior edges of an all-quad mesh while that lowers the summed valence cost
/// Σ (quads at n − ideal(n))², ideal 4 for an interior node and max(1, round(θ / 90°)) for a
/// boundary node of interior angle θ: the edge shared by two quads is replaced by one of the two
/// other diagonals of their hexagon when both new quads are strictly convex (exact orientation of
/// every corner), their worst scaled Jacobian is at least the old pair's, and the cost drops.
/// The cost is a non-negative integer that every rotation lowers, so the loop ends; the edges of
/// quads with a corner off its ideal count are visited face by face in id order, then those at
/// the four nodes of each rotation again (a queue: deterministic). Boundary edges, nodes and all
/// positions stay; records are reused in place (Dcel::rotate_edge). Input/Output: an all-quad dcel (removed records may
/// remain, as after remove_edge). Output: counts and costs.
RotationStats rotate_edges(Dcel& dcel);

}  // namespace quadra::mesh
