// face_shape: turns, corners and the to_turn distances; chord_is_interior on flat runs.
#include "mesh/face_shape.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace quadra::mesh {
namespace {

/// The unit square with each side in 3 sub-edges: nodes 0, 3, 6, 9 are the corners, the others
/// are flat (on the sides).
FaceShape square_shape(Dcel& d) {
  std::vector<Point2> ring;
  const Point2 corner[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int c = 0; c < 4; ++c) {
    const Point2 p = corner[c], q = corner[(c + 1) % 4];
    for (int k = 0; k < 3; ++k)
      ring.push_back({p.x + (q.x - p.x) * k / 3, p.y + (q.y - p.y) * k / 3});
  }
  d = Dcel::from_rings({ring});
  return face_shape(d, FaceId{0});
}

TEST(FaceShape, TurnsCornersAndDistancesToTheNextTurn) {
  Dcel d;
  const FaceShape s = square_shape(d);
  ASSERT_EQ(s.size(), 12u);
  EXPECT_EQ(s.corners, (std::vector<std::uint32_t>{0, 3, 6, 9}));
  const std::vector<std::uint32_t> to_turn{0, 2, 1, 0, 2, 1, 0, 2, 1, 0, 2, 1};
  EXPECT_EQ(s.to_turn, to_turn);
}

TEST(FaceShape, ChordIsInteriorOnlyAcrossATurn) {
  Dcel d;
  const FaceShape s = square_shape(d);
  EXPECT_FALSE(chord_is_interior(s, 1, 2));   // neighbours
  EXPECT_FALSE(chord_is_interior(s, 0, 3));   // along one side: no turn strictly between
  EXPECT_FALSE(chord_is_interior(s, 10, 0));  // along the last side, across index 0
  EXPECT_TRUE(chord_is_interior(s, 1, 5));    // across the corner 3 (and 6, 9, 0 the other way)
  EXPECT_TRUE(chord_is_interior(s, 11, 1));   // around corner 0, across index 0
  EXPECT_TRUE(chord_is_interior(s, 2, 8));    // side to side
  EXPECT_FALSE(chord_is_interior(s, 4, 4));
}

}  // namespace
}  // namespace quadra::mesh
