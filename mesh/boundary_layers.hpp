#pragma once
// Stage 2: graded boundary layers along rings subdivided much finer than the size a (DESIGN §6,
// "Grading"; docs/algorithms.md §1b).
#include <cstdint>

#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// What add_boundary_layers built.
struct BoundaryLayerStats {
  std::uint32_t rings = 0;   ///< rings that got at least one layer
  std::uint32_t layers = 0;  ///< layers over all rings
  std::uint32_t quads = 0;   ///< quads in the layers
};

/// Along every ring subdivided much finer than a (a smooth hole whose mean sub-edge is under
/// 0.55·a; the outer ring, or a ring with a corner over 40°, under a/8), builds layers of quads
/// into the domain, each coarsening its inner ring 2:1 where four consecutive sub-edges span at
/// most 2.5·a and turn little (a 2-to-1 transition of five quads), 1:1 elsewhere (one quad),
/// until the mean spacing reaches 0.55·a or a layer would coarsen too little. Each cell is
/// checked on its own: its quads strictly convex (exact orientation), its edges meeting no edge
/// of the mesh or of an earlier layer (exact segment tests through rtrees), its outer edges
/// keeping a clearance, no other ring inside; a cell that fails, or a stretch of six plain cells
/// or more, is dropped, and the new ring steps down to the old one there. The rest of the
/// pipeline then meshes the domain bounded by each ring's outermost layer ring.
/// Input: the dcel of make_boundary_dcel (one bounded face, its holes as inner cycles), a > 0.
/// Output: the dcel with the layers' quads as faces of their own and the remaining face's rings
/// replaced by the layers' outer rings; the rings' sub-edges keep their tags and attributes.
/// A dcel with no such ring is left unchanged.
BoundaryLayerStats add_boundary_layers(Dcel& dcel, double a);

}  // namespace quadra::mesh
