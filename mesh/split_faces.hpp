#pragma once
// Stage 4: splitting convex faces by diagonal, peel and Y splitters (DESIGN §6; why no separate
// X splitter: docs/algorithms.md §3).
#include "mesh/dcel.hpp"
#include "mesh/mesh_options.hpp"

namespace quadra::mesh {

/// Gives the facing boundary walls of four-corner faces matching counts (match_wall_counts),
/// then splits every convex face that is neither small (<= 10 nodes) nor a structured patch
/// by the cheapest splitter under the weighted cost, recursively, until each face is small or
/// structured. Keeps every face even. Wave by wave: the faces of a wave are planned on
/// options.threads threads (0: the hardware's), then split in order; the mesh is the same for
/// any thread count. Input/Output: dcel after decompose_convex.
void split_faces(Dcel& dcel, const MeshOptions& options);

}  // namespace quadra::mesh
