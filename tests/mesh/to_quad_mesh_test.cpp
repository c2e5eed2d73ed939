// to_quad_mesh: dense renumbering, CCW quads, tagged boundary, ring attribute, errors.
#include "mesh/to_quad_mesh.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "mesh/quality.hpp"
#include "mesh/structured_grid.hpp"

namespace quadra::mesh {
namespace {

using geometry::Point2;

double signed_area(const QuadMesh& m, const std::array<std::uint32_t, 4>& q) {
  double s = 0;
  for (int i = 0; i < 4; ++i) {
    const Point2 a = m.nodes[q[i]], b = m.nodes[q[(i + 1) % 4]];
    s += a.x * b.y - b.x * a.y;
  }
  return 0.5 * s;
}

TEST(ToQuadMesh, SingleQuadFromRings) {
  Dcel d = Dcel::from_rings({{{0, 0}, {2, 0}, {2, 1}, {0, 1}}}, {{10, 11, 12, 13}});
  const QuadMesh m = to_quad_mesh(d);
  ASSERT_EQ(m.nodes.size(), 4u);
  ASSERT_EQ(m.quads.size(), 1u);
  EXPECT_GT(signed_area(m, m.quads[0]), 0.0);
  ASSERT_EQ(m.boundary.size(), 4u);
  for (const BoundarySegment& s : m.boundary) {
    EXPECT_EQ(s.ring, 0u);
    // Edge i of the ring runs from point i to point i + 1 and has tag 10 + i.
    const Point2 a = m.nodes[s.a];
    const std::uint32_t i = s.edge - 10;
    const Point2 ring[] = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
    EXPECT_EQ(a, ring[i]);
    EXPECT_EQ(m.nodes[s.b], ring[(i + 1) % 4]);
  }
}

TEST(ToQuadMesh, NonQuadFaceThrowsNamingTheFace) {
  Dcel d = Dcel::from_rings({{{0, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 1}}});
  try {
    (void)to_quad_mesh(d);
    FAIL() << "no error for a pentagon";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("face 0 has 5 half-edges"), std::string::npos) << e.what();
  }
  Dcel t = Dcel::from_rings({{{0, 0}, {1, 0}, {0, 1}}});
  EXPECT_THROW((void)to_quad_mesh(t), std::logic_error);
}

TEST(ToQuadMesh, HoleRingsFromTheRingAttribute) {
  // A 3 × 3 square with a 1 × 1 hole, cut into 4 quads by 4 chords corner to corner.
  const std::vector<Point2> outer = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
  const std::vector<Point2> hole = {{1, 1}, {1, 2}, {2, 2}, {2, 1}};  // clockwise
  Dcel d = Dcel::from_rings({outer, hole}, {{0, 1, 2, 3}, {0, 1, 2, 3}});
  auto ring = d.halfedge_attribute<std::uint32_t>(kRingAttribute, kNoTag);
  const FaceId f{0};
  ASSERT_EQ(d.inner_cycles(f).size(), 1u);
  for (HalfedgeId h : d.face_halfedges(f)) ring[h] = ring[d.twin(h)] = 0;
  {
    HalfedgeId h = d.inner_cycles(f)[0];
    const HalfedgeId start = h;
    do {
      ring[h] = ring[d.twin(h)] = 1;
      h = d.next(h);
    } while (h != start);
  }
  auto find = [&](Point2 p, FaceId in) {
    HalfedgeId found;
    for (std::uint32_t i = 0; i < d.halfedge_capacity(); ++i) {
      const HalfedgeId h{i};
      if (!d.is_removed(h) && d.face_of(h) == in && d.point(d.origin(h)) == p) found = h;
    }
    return found;
  };
  // Join the hole to the outer cycle at (0,0)-(1,1), then split off the other three corners.
  (void)d.connect_hole(f, find({0, 0}, f), find({1, 1}, f));
  ASSERT_EQ(d.check_invariants(), "");
  const std::pair<Point2, Point2> chords[] = {{{3, 0}, {2, 1}}, {{3, 3}, {2, 2}}, {{0, 3}, {1, 2}}};
  for (const auto& [a, b] : chords) {
    FaceId host;
    for (std::uint32_t i = 0; i < d.face_capacity(); ++i)
      if (!d.is_removed(FaceId{i}) && find(a, FaceId{i}).valid() && find(b, FaceId{i}).valid())
        host = FaceId{i};
    ASSERT_TRUE(host.valid());
    (void)d.split_face(host, find(a, host), find(b, host));
    ASSERT_EQ(d.check_invariants(), "");
  }
  const QuadMesh m = to_quad_mesh(d);
  ASSERT_EQ(m.quads.size(), 4u);
  for (const auto& q : m.quads) EXPECT_GT(signed_area(m, q), 0.0);
  ASSERT_EQ(m.boundary.size(), 8u);
  int on_hole = 0;
  for (const BoundarySegment& s : m.boundary) {
    const Point2 a = m.nodes[s.a];
    const bool hole_node = a.x >= 1 && a.x <= 2 && a.y >= 1 && a.y <= 2;
    EXPECT_EQ(s.ring, hole_node ? 1u : 0u);
    on_hole += hole_node;
    EXPECT_LT(s.edge, 4u);
  }
  EXPECT_EQ(on_hole, 4);
  // Without the attribute everything is ring 0.
  for (const BoundarySegment& s : to_quad_mesh(d, nullptr).boundary) EXPECT_EQ(s.ring, 0u);
  const QualityReport r = mesh_quality(m);
  EXPECT_EQ(r.invalid, 0u);
  EXPECT_EQ(r.interior_nodes, 0u);
}

TEST(ToQuadMesh, DenseRenumberingSkipsRemovedRecords) {
  Dcel d = structured_grid({0, 0}, {2, 1}, 2, 1);
  // Merge the two quads into a hexagon, then split it again: a removed face and edge remain.
  HalfedgeId inner;
  for (std::uint32_t i = 0; i < d.halfedge_capacity(); ++i) {
    const HalfedgeId h{i};
    if (!d.is_removed(h) && !d.is_boundary(h)) inner = h;
  }
  ASSERT_TRUE(inner.valid());
  const FaceId kept = d.face_of(inner);
  d.remove_edge(inner);
  ASSERT_EQ(d.check_invariants(), "");
  EXPECT_THROW((void)to_quad_mesh(d), std::logic_error);  // a hexagon now
  HalfedgeId a, b;
  for (HalfedgeId h : d.face_halfedges(kept)) {
    if (d.point(d.origin(h)) == Point2{1, 0}) a = h;
    if (d.point(d.origin(h)) == Point2{1, 1}) b = h;
  }
  (void)d.split_face(kept, a, b);
  ASSERT_EQ(d.check_invariants(), "");
  const QuadMesh m = to_quad_mesh(d);
  EXPECT_EQ(m.nodes.size(), 6u);
  EXPECT_EQ(m.quads.size(), 2u);
  EXPECT_EQ(m.boundary.size(), 6u);
  for (const auto& q : m.quads) {
    EXPECT_GT(signed_area(m, q), 0.0);
    for (std::uint32_t v : q) EXPECT_LT(v, 6u);
  }
  EXPECT_DOUBLE_EQ(mesh_quality(m).scaled_jacobian.min, 1.0);
}

}  // namespace
}  // namespace quadra::mesh
