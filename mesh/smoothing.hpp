#pragma once
// Stage 5: validity-guarded smoothing of interior nodes (DESIGN §7).
#include <vector>

#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// Moves interior nodes only (nodes with no boundary half-edge), each move accepted only if
/// every incident quad stays strictly convex and its worst scaled Jacobian does not drop below
/// the old value's (or stays at least 0.8 while their sum rises); `iterations` sweeps, each colour
/// after colour of a fixed colouring of the nodes (no two of one colour share a quad), one colour's
/// nodes on `threads` threads (0: the hardware's). The result is the same for every thread count
/// (deterministic). Input/Output: an all-quad dcel; node coordinates change, topology does not.
void smooth(Dcel& dcel, int iterations, int threads = 0);

namespace detail {
/// Gradient (per unit length) of the score smoothing's ascent step climbs, at a node placed at p
/// whose link ring is `link` (A_0, B_0, A_1, B_1, …, counter-clockwise: quad j is
/// (p, A_j, B_j, A_{j+1})): the sum over the quads of s − 4 (0.8 − s)² below 0.8, s else, s
/// the quad's scaled Jacobian. Every quad strictly convex at p; NaN if the ring is not 3 or more
/// quads or a far corner B_j is not a strict left turn. For tests.
Point2 smoothing_score_gradient(const Point2& p, const std::vector<Point2>& link);
}  // namespace detail

}  // namespace quadra::mesh
