#pragma once
// Stage 3: holes joined and reflex vertices resolved by chords (DESIGN §5).
#include "mesh/dcel.hpp"
#include "mesh/mesh_options.hpp"

namespace quadra::mesh {

/// Joins every hole to the outer cycle and resolves every reflex node (interior angle > 180°)
/// of every face by a chord from it to another node of its face, visible by exact predicates,
/// that leaves both angles at the reflex node below 180°, chosen by the weighted cost; chords
/// are subdivided with parity-correct counts so every face keeps an even number of sub-edges.
/// Input: dcel from make_boundary_dcel (faces with even boundary counts). Output: every
/// bounded face is a simple polygon with no reflex node (flat 180° nodes allowed) and no
/// inner cycle. Near-linear: candidates come from a spatial index.
/// Deterministic: fixed processing order (node ids), ties broken by ids. Throws
/// std::logic_error naming the node if a reflex node has no valid chord (a bug, not a triangle).
void decompose_convex(Dcel& dcel, const MeshOptions& options);

/// Exact reflex test of the corner at origin(h) in face_of(h): the turn origin(prev h) ->
/// origin(h) -> target(h) is clockwise (exact orientation < 0, or a 360° spike). A corner whose
/// two half-edges carry the same kLineAttribute id is flat by construction (its Steiner node
/// was placed on that straight line in doubles, so it may sit off it by a rounding error) and
/// is never reflex. Creates the line attribute if missing.
[[nodiscard]] bool is_reflex_corner(Dcel& dcel, HalfedgeId h);

}  // namespace quadra::mesh
