#pragma once
// Stage 2: holes joined and reflex vertices resolved by chords (DESIGN §5).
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
void decompose_convex(Dcel& dcel, const MeshOptions& options);

}  // namespace quadra::mesh
