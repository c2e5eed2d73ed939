// DCEL: the paper's Figure 1 mesh record by record, preconditions, ids, attributes, add_face.
#include "mesh/dcel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace quadra::mesh {
namespace {

static_assert(!std::is_convertible_v<NodeId, FaceId>, "ids must not mix");
static_assert(!std::is_convertible_v<FaceId, HalfedgeId>, "ids must not mix");
static_assert(!std::is_convertible_v<std::uint32_t, NodeId>, "ids are explicit");
static_assert(!NodeId{}.valid() && !FaceId{}.valid() && !HalfedgeId{}.valid());

HalfedgeId H(std::uint32_t i) { return HalfedgeId(i); }
NodeId N(std::uint32_t i) { return NodeId(i); }
FaceId F(std::uint32_t i) { return FaceId(i); }

TEST(Ids, DefaultIsInvalidAndOuterIsDistinct) {
  EXPECT_FALSE(NodeId{}.valid());
  EXPECT_TRUE(NodeId(0).valid());
  EXPECT_TRUE(kOuter.valid());
  EXPECT_NE(kOuter, FaceId{});
}

// Figure 1 in spirit: three faces, ten nodes, twelve segments.
//
//   n7(0,2) --- n6(1,2) --- n5(2,2) ----------- n4(4,2)
//     |          face 1        |                   |
//   n8(0,1) --------------- n9(2,1)      face 0    |
//     |          face 2        |                   |
//   n0(0,0) --- n1(1,0) --- n2(2,0) ----------- n3(4,0)
//
// Built as: from_rings(outer ring n0..n8), split_face(0, h4, h10) (n2-n5), split_edge(h18)
// at (2,1) -> n9, split_face(1, h20, h16) (n9-n8).
Dcel figure_one() {
  Dcel d =
      Dcel::from_rings({{{0, 0}, {1, 0}, {2, 0}, {4, 0}, {4, 2}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}},
                       {{10, 11, 12, 13, 14, 15, 16, 17, 18}});
  EXPECT_EQ(d.split_face(F(0), H(4), H(10)), F(1));
  EXPECT_EQ(d.split_edge(H(18), {2, 1}), H(20));
  EXPECT_EQ(d.split_face(F(1), H(20), H(16)), F(2));
  return d;
}

TEST(DcelFigureOne, RecordsMatchTables) {
  const Dcel d = figure_one();
  ASSERT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.num_nodes(), 10u);
  EXPECT_EQ(d.num_edges(), 12u);
  EXPECT_EQ(d.num_faces(), 3u);
  ASSERT_EQ(d.halfedge_capacity(), 24u);
  const FaceId O = kOuter;
  struct Row {
    std::uint32_t origin, twin, next, prev;
    FaceId face;
  };
  // clang-format off
  const Row expected[24] = {
      {0, 1, 2, 16, F(2)},  {1, 0, 17, 3, O},     // n0-n1
      {1, 3, 18, 0, F(2)},  {2, 2, 1, 5, O},      // n1-n2
      {2, 5, 6, 19, F(0)},  {3, 4, 3, 7, O},      // n2-n3
      {3, 7, 8, 4, F(0)},   {4, 6, 5, 9, O},      // n3-n4
      {4, 9, 21, 6, F(0)},  {5, 8, 7, 11, O},     // n4-n5
      {5, 11, 12, 20, F(1)}, {6, 10, 9, 13, O},   // n5-n6
      {6, 13, 14, 10, F(1)}, {7, 12, 11, 15, O},  // n6-n7
      {7, 15, 23, 12, F(1)}, {8, 14, 13, 17, O},  // n7-n8
      {8, 17, 0, 22, F(2)}, {0, 16, 15, 1, O},    // n8-n0
      {2, 19, 22, 2, F(2)}, {9, 18, 4, 21, F(0)}, // n2-n9
      {9, 21, 10, 23, F(1)}, {5, 20, 19, 8, F(0)}, // n9-n5
      {9, 23, 16, 18, F(2)}, {8, 22, 20, 14, F(1)}, // n9-n8
  };
  // clang-format on
  for (std::uint32_t i = 0; i < 24; ++i) {
    SCOPED_TRACE("h" + std::to_string(i));
    const Halfedge& h = d.halfedge(H(i));
    EXPECT_EQ(h.origin, N(expected[i].origin));
    EXPECT_EQ(h.twin, H(expected[i].twin));
    EXPECT_EQ(h.next, H(expected[i].next));
    EXPECT_EQ(h.prev, H(expected[i].prev));
    EXPECT_EQ(h.face, expected[i].face);
  }
  const std::uint32_t node_he[10] = {0, 2, 4, 6, 8, 10, 12, 14, 16, 20};
  for (std::uint32_t n = 0; n < 10; ++n) {
    EXPECT_EQ(d.node(N(n)).halfedge, H(node_he[n])) << "n" << n;
    EXPECT_EQ(d.origin(d.node(N(n)).halfedge), N(n));
  }
  EXPECT_EQ(d.point(N(9)), (Point2{2, 1}));
  EXPECT_EQ(d.face(F(0)).halfedge, H(4));
  EXPECT_EQ(d.face(F(1)).halfedge, H(20));
  EXPECT_EQ(d.face(F(2)).halfedge, H(22));
  EXPECT_EQ(d.face_nodes(F(0)), (std::vector<NodeId>{N(2), N(3), N(4), N(5), N(9)}));
  EXPECT_EQ(d.face_nodes(F(1)), (std::vector<NodeId>{N(9), N(5), N(6), N(7), N(8)}));
  EXPECT_EQ(d.face_nodes(F(2)), (std::vector<NodeId>{N(9), N(8), N(0), N(1), N(2)}));
  for (std::uint32_t f = 0; f < 3; ++f) EXPECT_EQ(d.face_size(F(f)), 5u);
  // Euler: V - E + F = 1 - #holes, no holes.
  EXPECT_EQ(int(d.num_nodes()) - int(d.num_edges()) + int(d.num_faces()), 1);
  // Boundary tags: both twins, and both pieces of nothing split here; interior edges untagged.
  EXPECT_EQ(d.boundary_tag(H(4)), 12u);
  EXPECT_EQ(d.boundary_tag(H(5)), 12u);
  EXPECT_EQ(d.boundary_tag(H(18)), kNoTag);
  EXPECT_TRUE(d.is_boundary(H(5)));
  EXPECT_FALSE(d.is_boundary(H(22)));
}

TEST(DcelFigureOne, RotationIsCounterClockwise) {
  const Dcel d = figure_one();
  // n9 (2,1): outgoing to n2 (south, h19), n5 (north, h20), n8 (west, h22). CCW from h20: west,
  // then south.
  std::vector<HalfedgeId> out;
  d.for_each_outgoing(N(9), [&](HalfedgeId h) { out.push_back(h); });
  EXPECT_EQ(out, (std::vector<HalfedgeId>{H(20), H(22), H(19)}));
  EXPECT_EQ(d.degree(N(9)), 3u);
  // Boundary node n2 (2,0): east h4, north h18, west h3.
  out.clear();
  d.for_each_outgoing(N(2), [&](HalfedgeId h) { out.push_back(h); });
  EXPECT_EQ(out, (std::vector<HalfedgeId>{H(4), H(18), H(3)}));
  EXPECT_EQ(d.find_halfedge(N(9), N(8)), H(22));
  EXPECT_FALSE(d.find_halfedge(N(9), N(0)).valid());
}

TEST(DcelFigureOne, RemoveEdgeAndCompact) {
  Dcel d = figure_one();
  auto fa = d.face_attribute<int>("material", -1);
  for (std::uint32_t f = 0; f < 3; ++f) fa[F(f)] = int(f) * 10;
  d.remove_edge(H(22));  // merges face 1 (n8->n9 side) into face 2
  ASSERT_EQ(d.check_invariants(), "");
  EXPECT_TRUE(d.is_removed(H(22)));
  EXPECT_TRUE(d.is_removed(H(23)));
  EXPECT_TRUE(d.is_removed(F(1)));
  EXPECT_EQ(d.num_faces(), 2u);
  EXPECT_EQ(d.face_size(F(2)), 8u);
  EXPECT_EQ(d.node(N(9)).halfedge, H(20));  // h22 was not n9's halfedge; n8's was h16
  d.compact();
  ASSERT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.halfedge_capacity(), 22u);
  EXPECT_EQ(d.face_capacity(), 2u);
  EXPECT_EQ(fa[F(0)], 0);
  EXPECT_EQ(fa[F(1)], 20);  // old face 2
  EXPECT_EQ(fa.vector().size(), 2u);
}

TEST(DcelFigureOne, RemoveEdgeRepointsNodeHalfedge) {
  Dcel d = figure_one();
  ASSERT_EQ(d.node(N(9)).halfedge, H(20));
  d.remove_edge(H(20));  // n9 -> n5, between faces 1 and 0
  EXPECT_EQ(d.node(N(9)).halfedge, H(19));
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.face_size(F(1)), 8u);
}

TEST(DcelFigureOne, DanglingEdgeAfterRemoval) {
  Dcel d = figure_one();
  const HalfedgeId hn = d.split_edge(H(22), {1, 1});  // n9 -> n10 -> n8
  const NodeId m = d.origin(hn);
  d.remove_edge(H(22));  // n9 - n10 goes: n10 now hangs off n8 inside the merged face
  ASSERT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.degree(m), 1u);
  EXPECT_EQ(d.face_of(hn), d.face_of(d.twin(hn)));
  EXPECT_THROW(d.remove_edge(hn), std::logic_error);
  // Split the dangling edge from both ends (next(h) == twin(h) at the dead end).
  const HalfedgeId a = d.split_edge(d.twin(hn), {0.5, 1});
  ASSERT_EQ(d.check_invariants(), "");
  d.split_edge(hn, {1.5, 1});
  ASSERT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.degree(d.origin(a)), 2u);
  EXPECT_TRUE(d.is_removed(F(1)));
  EXPECT_EQ(d.face_size(F(2)), 14u);  // 6 + 6 - 2, then +2 per split of the dangling edge
}

TEST(DcelPreconditions, SplitFaceRejectsBadArguments) {
  Dcel d = figure_one();
  const std::string before = d.check_invariants();
  EXPECT_THROW(d.split_face(F(0), H(4), H(10)), std::logic_error);  // h10 is on face 1
  EXPECT_THROW(d.split_face(F(0), H(4), H(6)), std::logic_error);   // ej == next(ei)
  EXPECT_THROW(d.split_face(F(0), H(6), H(4)), std::logic_error);   // ei == next(ej)
  EXPECT_THROW(d.split_face(F(0), H(4), H(4)), std::logic_error);   // same origin
  EXPECT_THROW(d.split_face(kOuter, H(1), H(5)), std::logic_error);
  EXPECT_THROW(d.split_face(F(0), H(5), H(8)), std::logic_error);  // h5 is kOuter
  EXPECT_EQ(d.check_invariants(), before);
  EXPECT_EQ(d.num_faces(), 3u);
}

TEST(DcelPreconditions, RemoveEdgeRejectsBoundaryAndRemoved) {
  Dcel d = figure_one();
  EXPECT_THROW(d.remove_edge(H(4)), std::logic_error);
  EXPECT_THROW(d.remove_edge(H(5)), std::logic_error);
  d.remove_edge(H(18));
  EXPECT_THROW(d.remove_edge(H(18)), std::logic_error);
  // Interior edge n2-n9 merged face 0 into face 2.
  EXPECT_TRUE(d.is_removed(F(0)));
  EXPECT_EQ(d.check_invariants(), "");
}

TEST(DcelPreconditions, RemoveEdgeOnSameFaceThrows) {
  Dcel d = Dcel::from_rings(
      {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0.4, 0.4}, {0.4, 0.6}, {0.6, 0.6}, {0.6, 0.4}}});
  const HalfedgeId bridge = d.connect_hole(F(0), H(0), H(8));
  ASSERT_EQ(d.check_invariants(), "");
  EXPECT_THROW(d.remove_edge(bridge), std::logic_error);  // face 0 on both sides
}

// Merging away the face that holds a hole moves the hole to the survivor, its half-edges too.
TEST(DcelHole, RemoveEdgeMovesTheHoleOfTheRemovedFace) {
  Dcel d = Dcel::from_rings(
      {{{0, 0}, {3, 0}, {3, 3}, {0, 3}}, {{0.2, 2.2}, {0.2, 2.8}, {0.6, 2.8}, {0.6, 2.2}}});
  const FaceId g = d.split_face(F(0), H(0), H(4));  // diagonal n0 -> n2
  ASSERT_EQ(d.check_invariants(), "");
  const FaceId holder = d.inner_cycles(F(0)).empty() ? g : F(0);
  const FaceId other = holder == g ? F(0) : g;
  ASSERT_EQ(d.inner_cycles(holder).size(), 1u);
  HalfedgeId chord = d.prev(H(0));  // n2 -> n0 or its twin: the chord, in one of the two faces
  if (d.face_of(d.twin(chord)) != holder) chord = d.twin(chord);
  ASSERT_EQ(d.face_of(chord), other);
  d.remove_edge(chord);  // the holder is removed, other survives
  EXPECT_TRUE(d.is_removed(holder));
  EXPECT_EQ(d.inner_cycles(other).size(), 1u);
  EXPECT_TRUE(d.inner_cycles(holder).empty());
  EXPECT_EQ(d.face_of(H(8)), other);
  EXPECT_EQ(d.check_invariants(), "");
}

TEST(DcelHole, FromRingsAndConnectHole) {
  Dcel d = Dcel::from_rings({{{0, 0}, {3, 0}, {3, 3}, {0, 3}}, {{1, 1}, {1, 2}, {2, 2}, {2, 1}}},
                            {{0, 1, 2, 3}, {4, 5, 6, 7}});
  ASSERT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.inner_cycles(F(0)), (std::vector<HalfedgeId>{H(8)}));
  EXPECT_EQ(d.face_of(H(9)), kOuter);
  EXPECT_EQ(d.boundary_tag(H(9)), 4u);
  // split_face must refuse the hole cycle.
  EXPECT_THROW(d.split_face(F(0), H(8), H(12)), std::logic_error);
  EXPECT_THROW(d.split_face(F(0), H(0), H(12)), std::logic_error);
  EXPECT_THROW(d.connect_hole(F(0), H(8), H(0)), std::logic_error);
  const HalfedgeId b = d.connect_hole(F(0), H(0), H(8));
  EXPECT_EQ(d.origin(b), N(0));
  EXPECT_EQ(d.target(b), N(4));
  EXPECT_TRUE(d.inner_cycles(F(0)).empty());
  EXPECT_EQ(d.face_size(F(0)), 10u);
  ASSERT_EQ(d.check_invariants(), "");
  // Now the face can be split across the former hole: n2 (3,3) to n6 (2,2).
  const FaceId g = d.split_face(F(0), H(4), H(12));
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.face_size(F(0)) + d.face_size(g), 12u);
}

TEST(DcelAttributes, GrowCopyAndDeepCopy) {
  Dcel d = figure_one();
  auto hl = d.halfedge_attribute<int>("label", -7);
  auto nl = d.node_attribute<double>("w", 2.5);
  for (std::uint32_t i = 0; i < d.halfedge_capacity(); ++i) hl[H(i)] = int(i);
  const HalfedgeId hn = d.split_edge(H(4), {3, 0});
  EXPECT_EQ(hl[hn], 4);
  EXPECT_EQ(hl[d.twin(hn)], 5);
  EXPECT_EQ(nl[d.origin(hn)], 2.5);
  EXPECT_EQ(d.boundary_tag(hn), 12u);
  EXPECT_EQ(d.boundary_tag(d.twin(hn)), 12u);
  const FaceId g = d.split_face(F(0), H(6), d.prev(H(4)));
  EXPECT_EQ(hl[d.face(g).halfedge], -7);
  EXPECT_EQ(d.check_invariants(), "");
  // Same name, same array; another type is an error.
  EXPECT_EQ(d.halfedge_attribute<int>("label")[H(3)], 3);
  EXPECT_THROW(d.halfedge_attribute<double>("label"), std::logic_error);
  // Deep copy: changing the copy leaves the original alone.
  Dcel c = d;
  auto chl = c.halfedge_attribute<int>("label");
  chl[H(0)] = 1000;
  EXPECT_EQ(hl[H(0)], 0);
  c.split_edge(H(0), {0.5, 0});
  EXPECT_EQ(chl.vector().size(), c.halfedge_capacity());
  EXPECT_EQ(hl.vector().size(), d.halfedge_capacity());
  // Move keeps the views pointing into the moved-to mesh.
  Dcel m = std::move(c);
  EXPECT_EQ(chl[H(0)], 1000);
  m.split_edge(H(2), {1.5, 0});
  EXPECT_EQ(chl.vector().size(), m.halfedge_capacity());
  EXPECT_EQ(m.check_invariants(), "");
  d = m;  // copy-assign
  EXPECT_EQ(d.halfedge_attribute<int>("label")[H(0)], 1000);
}

TEST(DcelReserve, KeepsContentsAndViewsAndGrowsInPlace) {
  Dcel d = figure_one();
  auto hl = d.halfedge_attribute<int>("label", -7);
  auto nl = d.node_attribute<double>("w", 2.5);
  for (std::uint32_t i = 0; i < d.halfedge_capacity(); ++i) hl[H(i)] = int(i);
  const Dcel before = d;
  const std::uint32_t nodes = d.node_capacity(), hes = d.halfedge_capacity();
  d.reserve_more(100, 400, 100);
  // Nothing observable changes: sizes, records, attribute values and sizes.
  EXPECT_EQ(d.node_capacity(), nodes);
  EXPECT_EQ(d.halfedge_capacity(), hes);
  EXPECT_EQ(hl.vector().size(), hes);
  EXPECT_EQ(nl.vector().size(), nodes);
  for (std::uint32_t i = 0; i < hes; ++i) {
    EXPECT_EQ(hl[H(i)], int(i));
    EXPECT_EQ(d.next(H(i)), before.next(H(i)));
  }
  EXPECT_EQ(d.check_invariants(), "");
  // The arrays grow without moving: the attribute's storage stays where it is.
  const int* storage = hl.vector().data();
  HalfedgeId h = H(0);
  for (int k = 0; k < 100; ++k) h = d.split_edge(h, {0.001 * (k + 1), 0.0});
  EXPECT_EQ(hl.vector().data(), storage);
  EXPECT_EQ(hl[h], 0);  // copied from the split half-edge
  EXPECT_EQ(nl[d.origin(h)], 2.5);
  EXPECT_EQ(d.check_invariants(), "");
  d.reserve_more(0, 0, 0);  // no-op
  EXPECT_EQ(d.check_invariants(), "");
}

// A nx x ny grid of unit quads built by add_face in the given cell order.
Dcel grid_by_add_face(int nx, int ny, const std::vector<int>& order) {
  Dcel d;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) d.add_node({double(i), double(j)});
  auto id = [&](int i, int j) { return NodeId(std::uint32_t(j * (nx + 1) + i)); };
  for (int c : order) {
    const int i = c % nx, j = c / nx;
    const NodeId q[4] = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
    d.add_face(q);
    EXPECT_EQ(d.check_invariants(), "") << "after cell " << c;
  }
  return d;
}

TEST(DcelAddFace, GridInRowOrder) {
  const Dcel d = grid_by_add_face(2, 2, {0, 1, 2, 3});
  EXPECT_EQ(d.num_edges(), 12u);
  EXPECT_EQ(d.num_faces(), 4u);
  EXPECT_EQ(d.degree(NodeId(4)), 4u);
  EXPECT_EQ(d.degree(NodeId(0)), 2u);
  for (std::uint32_t f = 0; f < 4; ++f) EXPECT_EQ(d.face_size(F(f)), 4u);
}

// Two unit squares side by side, (0,1,4,5) and (1,2,3,4), sharing the edge 1-4.
Dcel two_squares() {
  Dcel d;
  for (Point2 p : {Point2{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}}) d.add_node(p);
  const std::vector<NodeId> q1{N(0), N(1), N(4), N(5)}, q2{N(1), N(2), N(3), N(4)};
  d.add_face(q1);
  d.add_face(q2);
  return d;
}

TEST(DcelRotateEdge, TurnsTheSharedEdgeInPlace) {
  Dcel d = two_squares();
  const HalfedgeId h = d.find_halfedge(N(1), N(4));
  const FaceId f1 = d.face_of(h), f2 = d.face_of(d.twin(h));
  const std::uint32_t capacity = d.halfedge_capacity();
  const HalfedgeId ei = d.next(d.next(h)), ej = d.next(d.next(d.twin(h)));  // 5->0, 2->3
  d.rotate_edge(h, ei, ej);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.halfedge_capacity(), capacity);
  EXPECT_EQ(d.num_faces(), 2u);
  EXPECT_FALSE(d.find_halfedge(N(1), N(4)).valid());
  EXPECT_EQ(d.find_halfedge(N(2), N(5)), h);
  EXPECT_EQ(d.face_of(h), f1);
  EXPECT_EQ(d.face_nodes(f1), (std::vector<NodeId>{N(5), N(0), N(1), N(2)}));
  EXPECT_EQ(d.face_nodes(f2), (std::vector<NodeId>{N(2), N(3), N(4), N(5)}));
  EXPECT_EQ(d.degree(N(1)), 2u);
  EXPECT_EQ(d.degree(N(4)), 2u);
  EXPECT_EQ(d.degree(N(5)), 3u);
}

TEST(DcelRotateEdge, RejectsBadArguments) {
  Dcel d = two_squares();
  const HalfedgeId h = d.find_halfedge(N(1), N(4)), t = d.twin(h);
  const HalfedgeId boundary = d.find_halfedge(N(0), N(1));
  EXPECT_THROW(d.rotate_edge(boundary, d.next(d.next(boundary)), d.next(d.next(t))),
               std::logic_error);
  EXPECT_THROW(d.rotate_edge(h, d.next(h), d.next(d.next(t))), std::logic_error);  // shares v
  EXPECT_THROW(d.rotate_edge(h, d.next(d.next(h)), d.next(t)), std::logic_error);  // shares u
  EXPECT_THROW(d.rotate_edge(h, d.next(d.next(t)), d.next(d.next(h))), std::logic_error);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_TRUE(d.find_halfedge(N(1), N(4)).valid());  // nothing changed
}

TEST(DcelAddFace, DiagonalFirstMakesPinchedNode) {
  // Cells 0 and 3 touch only at the centre node: two boundary gaps there.
  const Dcel d = grid_by_add_face(2, 2, {0, 3, 1, 2});
  EXPECT_EQ(d.degree(NodeId(4)), 4u);
  std::uint32_t outer = 0;
  for (std::uint32_t i = 0; i < d.halfedge_capacity(); ++i) outer += d.face_of(H(i)) == kOuter;
  EXPECT_EQ(outer, 8u);
}

TEST(DcelAddFace, RandomOrdersOfAGrid) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<int> order(16);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    const Dcel d = grid_by_add_face(4, 4, order);
    ASSERT_EQ(d.num_edges(), 40u);
    ASSERT_EQ(d.degree(NodeId(6)), 4u);
  }
}

TEST(DcelAddFace, RejectsBadFaces) {
  Dcel d = grid_by_add_face(2, 1, {0});
  // The same cell clockwise would close the outside into a sphere: refused by orientation.
  const NodeId cw[4] = {N(0), N(3), N(4), N(1)};
  EXPECT_THROW(d.add_face(cw), std::logic_error);
  const NodeId again[4] = {N(0), N(1), N(4), N(3)};  // edges already bound face 0 on that side
  EXPECT_THROW(d.add_face(again), std::logic_error);
  const NodeId cw_new[4] = {N(1), N(4), N(5), N(2)};  // the free cell, clockwise
  EXPECT_THROW(d.add_face(cw_new), std::logic_error);
  const NodeId rep[4] = {N(1), N(2), N(1), N(4)};
  EXPECT_THROW(d.add_face(rep), std::logic_error);
  const NodeId two[2] = {N(1), N(2)};
  EXPECT_THROW(d.add_face(two), std::logic_error);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.num_faces(), 1u);
}

TEST(DcelAddFace, ASmallFaceFarFromTheOriginKeepsItsOrientation) {
  // A 1e-3 square at (1e9, 1e9), counter-clockwise: the shoelace on absolute coordinates rounds
  // to zero or less there (found by the corpus with a boundary layer); relative to the first node
  // it is exact enough. Clockwise it is still refused.
  Dcel d;
  const double x = 1e9, y = 1e9, h = 1e-3;
  const NodeId a = d.add_node({x, y}), b = d.add_node({x + h, y}), c = d.add_node({x + h, y + h}),
               e = d.add_node({x, y + h});
  const NodeId cw[4] = {a, e, c, b};
  EXPECT_THROW(d.add_face(cw), std::logic_error);
  const NodeId ccw[4] = {a, b, c, e};
  EXPECT_NO_THROW(d.add_face(ccw));
  EXPECT_EQ(d.check_invariants(), "");
}

TEST(DcelInvariants, EmptyAndIsolatedNodes) {
  EXPECT_EQ(Dcel().check_invariants(), "");
  Dcel iso;
  iso.add_node({0, 0});
  EXPECT_EQ(iso.check_invariants(), "");  // isolated nodes do not count as V
  EXPECT_EQ(iso.num_nodes(), 1u);
}

}  // namespace
}  // namespace quadra::mesh
