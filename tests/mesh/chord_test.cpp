// Chords: parity-correct counts and subdivided chords keeping every face even.
#include "mesh/chord.hpp"

#include <gtest/gtest.h>

#include "mesh/ring_support.hpp"

#include <cmath>

#include "mesh/boundary_subdivision.hpp"

namespace quadra::mesh {
namespace {

TEST(ParityChordCount, NearestWithParity) {
  EXPECT_EQ(parity_chord_count(3.3, 1.0, 1), 3u);
  EXPECT_EQ(parity_chord_count(3.3, 1.0, 2), 4u);  // 2 is 1.3 away, 4 is 0.7 away
  EXPECT_EQ(parity_chord_count(2.6, 1.0, 7), 3u);
  EXPECT_EQ(parity_chord_count(2.6, 1.0, 8), 2u);
  EXPECT_EQ(parity_chord_count(0.2, 1.0, 3), 1u);  // never 0 or below
  EXPECT_EQ(parity_chord_count(0.2, 1.0, 4), 2u);
  EXPECT_EQ(parity_chord_count(5.0, 1.0, 2), 6u);  // tie 4 / 6: the larger (finer)
  EXPECT_EQ(parity_chord_count(5.0, 1.0, 1), 5u);
  EXPECT_EQ(parity_chord_count(10.0, 2.5, 2), 4u);  // length in units of a
}

TEST(ParityChordCount, AlwaysMatchesParity) {
  for (double len = 0.01; len < 20.0; len += 0.173)
    for (std::uint32_t n1 = 1; n1 < 6; ++n1) {
      const std::uint32_t m = parity_chord_count(len, 0.7, n1);
      EXPECT_GE(m, 1u);
      EXPECT_EQ(m % 2, n1 % 2);
      if (len / 0.7 >= 1.0) {  // below, m is 1 or 2
        EXPECT_LE(std::abs(len / 0.7 - m), 1.0 + 1e-12);
      }
    }
}

using test::ring;

/// The half-edge of a bounded face leaving the node at p.
HalfedgeId corner_at(const Dcel& d, Point2 p) {
  for (std::uint32_t h = 0; h < d.halfedge_capacity(); ++h)
    if (d.face_of(HalfedgeId{h}) != kOuter && d.point(d.origin(HalfedgeId{h})) == p)
      return HalfedgeId{h};
  return {};
}

TEST(AddChord, DiagonalOfSubdividedSquare) {
  const geometry::Polygon sq{ring({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), {}};
  Dcel d = make_boundary_dcel(sq, subdivide_boundary(sq, 0.25));  // 4 per side, 16 in all
  const HalfedgeId ei = corner_at(d, {0, 0}), ej = corner_at(d, {1, 1});
  const std::uint32_t n1 = cycle_distance(d, ei, ej);
  EXPECT_EQ(n1, 8u);
  EXPECT_EQ(cycle_distance(d, ej, ei), 8u);
  const std::uint32_t m = parity_chord_count(std::sqrt(2.0), 0.25, n1);
  EXPECT_EQ(m, 6u);  // 5.66 -> even 6
  const FaceId g = add_chord(d, FaceId{0}, ei, ej, m);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.num_faces(), 2u);
  EXPECT_EQ(d.face_size(g), 14u);
  EXPECT_EQ(d.face_size(FaceId{0}), 14u);
  EXPECT_EQ(d.num_nodes(), 16u + 5u);
  // The chord pieces run from (0,0) to (1,1), evenly spaced, all on one construction line.
  auto line = d.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  HalfedgeId h = d.prev(ej);
  for (std::uint32_t k = 1; k < m; ++k) h = d.prev(h);
  EXPECT_EQ(d.point(d.origin(h)), (Point2{0, 0}));
  const std::uint32_t id = line[h];
  EXPECT_NE(id, kNoTag);
  for (std::uint32_t k = 0; k < m; ++k, h = d.next(h)) {
    const Point2 s = d.point(d.origin(h)), t = d.point(d.target(h));
    EXPECT_NEAR(s.x, double(k) / m, 1e-15);
    EXPECT_NEAR(t.x - s.x, 1.0 / m, 1e-15);
    EXPECT_EQ(line[h], id);
    EXPECT_EQ(line[d.twin(h)], id);
    EXPECT_EQ(d.boundary_tag(h), kNoTag);
  }
  EXPECT_EQ(d.point(d.origin(h)), (Point2{1, 1}));
}

TEST(AddChord, OddSideGetsOddChord) {
  const geometry::Polygon sq{ring({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), {}};
  Dcel d = make_boundary_dcel(sq, subdivide_boundary(sq, 0.25));
  const HalfedgeId ei = corner_at(d, {0, 0}), ej = corner_at(d, {1, 0.75});
  const std::uint32_t n1 = cycle_distance(d, ei, ej);
  EXPECT_EQ(n1, 7u);
  const std::uint32_t m = parity_chord_count(1.25, 0.25, n1);
  EXPECT_EQ(m, 5u);
  const FaceId g = add_chord(d, FaceId{0}, ei, ej, m);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.face_size(g) % 2, 0u);
  EXPECT_EQ(d.face_size(FaceId{0}) % 2, 0u);
  EXPECT_EQ(d.face_size(g) + d.face_size(FaceId{0}), 16u + 2 * m);
}

TEST(AddChord, SingleSegment) {
  const geometry::Polygon sq{ring({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), {}};
  Dcel d = make_boundary_dcel(sq, subdivide_boundary(sq, 0.5));  // 2 per side
  const HalfedgeId ei = corner_at(d, {0.5, 0}), ej = corner_at(d, {0.5, 1});
  ASSERT_EQ(cycle_distance(d, ei, ej), 4u);
  add_chord(d, FaceId{0}, ei, ej, 2);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.num_nodes(), 9u);
  EXPECT_THROW(subdivide_chord_edge(d, ei, 0), std::invalid_argument);
}

}  // namespace
}  // namespace quadra::mesh
