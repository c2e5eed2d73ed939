#pragma once
// Stage 5: validity-guarded smoothing of interior nodes (DESIGN §7).
#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// Moves interior nodes only (nodes with no boundary half-edge), each move accepted only if
/// every incident quad stays strictly convex and its worst scaled Jacobian does not drop below
/// the old value's (or stays at least 0.8 while their sum rises); `iterations` sweeps, each colour after colour of a fixed colouring of the
/// nodes (no two of one colour share a quad), one colour's nodes on `threads` threads (0: the
/// hardware's). The result is the same for every thread count (deterministic).
/// Input/Output: an all-quad dcel; node coordinates change, topology does not.
void smooth(Dcel& dcel, int iterations, int threads = 0);

}  // namespace quadra::mesh
