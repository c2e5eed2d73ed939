// Export: the flat QuadMesh of a finished all-quad Dcel.
#include "mesh/to_quad_mesh.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace quadra::mesh {

QuadMesh to_quad_mesh(const Dcel& dcel, const Attribute<HalfedgeId, std::uint32_t>* ring) {
  QuadMesh out;
  constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<std::uint32_t> index(dcel.node_capacity(), kNone);
  out.nodes.reserve(dcel.node_capacity());
  out.quads.reserve(dcel.face_capacity());
  for (std::uint32_t i = 0; i < dcel.node_capacity(); ++i) {
    const NodeId n{i};
    if (dcel.is_removed(n)) continue;
    index[i] = std::uint32_t(out.nodes.size());
    out.nodes.push_back(dcel.point(n));
  }
  auto node_index = [&](NodeId n) {
    if (!n.valid() || n.idx() >= index.size() || index[n.idx()] == kNone)
      throw std::logic_error("to_quad_mesh: a half-edge refers to node " + std::to_string(n.idx()) +
                             ", which is not live");
    return index[n.idx()];
  };

  for (std::uint32_t i = 0; i < dcel.face_capacity(); ++i) {
    const FaceId f{i};
    if (dcel.is_removed(f)) continue;
    // The four half-edges walked here (no per-face vector: this loop runs a million times); a
    // cycle of 1 or 2 half-edges would also come back to h0 after four steps.
    const HalfedgeId h0 = dcel.face(f).halfedge, h1 = dcel.next(h0), h2 = dcel.next(h1),
                     h3 = dcel.next(h2);
    if (dcel.next(h3) != h0 || h1 == h0 || h2 == h0)
      throw std::logic_error("to_quad_mesh: face " + std::to_string(i) + " has " +
                             std::to_string(dcel.face_size(f)) + " half-edges, not 4 (not a quad)");
    if (!dcel.inner_cycles(f).empty())
      throw std::logic_error("to_quad_mesh: face " + std::to_string(i) +
                             " still has an inner (hole) cycle, not a quad");
    out.quads.push_back({node_index(dcel.origin(h0)), node_index(dcel.origin(h1)),
                         node_index(dcel.origin(h2)), node_index(dcel.origin(h3))});
  }

  for (std::uint32_t i = 0; i < dcel.halfedge_capacity(); ++i) {
    const HalfedgeId h{i};
    if (dcel.is_removed(h) || dcel.face_of(h) == kOuter) continue;
    const HalfedgeId t = dcel.twin(h);
    if (dcel.face_of(t) != kOuter) continue;
    BoundarySegment s;
    s.a = node_index(dcel.origin(h));
    s.b = node_index(dcel.origin(t));
    s.edge = dcel.boundary_tag(h) != kNoTag ? dcel.boundary_tag(h) : dcel.boundary_tag(t);
    if (ring != nullptr) {
      std::uint32_t r = (*ring)[h];
      if (r == kNoTag) r = (*ring)[t];
      s.ring = r == kNoTag ? 0 : r;
    }
    out.boundary.push_back(s);
  }
  return out;
}

QuadMesh to_quad_mesh(Dcel& dcel) {
  const auto ring = dcel.halfedge_attribute<std::uint32_t>(kRingAttribute, 0u);
  return to_quad_mesh(dcel, &ring);
}

}  // namespace quadra::mesh
