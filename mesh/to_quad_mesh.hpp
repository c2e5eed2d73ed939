#pragma once
// Export: the flat QuadMesh of a finished all-quad Dcel.
#include <cstdint>

#include "mesh/boundary_subdivision.hpp"  // kRingAttribute: the ring of a boundary half-edge
#include "mesh/dcel.hpp"
#include "mesh/quad_mesh.hpp"

namespace quadra::mesh {

/// Flattens dcel into a QuadMesh. Input: a Dcel whose bounded faces all have exactly 4
/// half-edges and no inner cycles; ring, if not null, the ring attribute (see
/// kRingAttribute (mesh/boundary_subdivision.hpp)), else every boundary segment gets ring 0.
/// Output: live nodes renumbered densely in id order (isolated ones included); one CCW quad per
/// live bounded face, in face id order, starting at the face's half-edge; one BoundarySegment per
/// half-edge whose twin has face kOuter (a -> b along that half-edge, so the domain is on its
/// left), in half-edge id order, edge = boundary_tag of the half-edge (of its twin if the half-edge
/// has kNoTag), ring likewise from the attribute (kNoTag counts as 0). Throws std::logic_error
/// naming the face if a face is not a quad. O(total size).
[[nodiscard]] QuadMesh to_quad_mesh(const Dcel& dcel,
                                    const Attribute<HalfedgeId, std::uint32_t>* ring);

/// Flattens dcel, reading its "ring" half-edge attribute (created as all 0 if it does not exist
/// yet, which means "every boundary segment is on the outer ring"); see the overload above.
[[nodiscard]] QuadMesh to_quad_mesh(Dcel& dcel);

}  // namespace quadra::mesh
