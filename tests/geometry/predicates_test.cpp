// Exact predicates: signs, degenerate cases, a case where the naive double formula is wrong.
#include "geometry/predicates.hpp"

#include <gtest/gtest.h>

#include <vector>

using quadra::geometry::Point2;
using quadra::geometry::RingSide;
namespace g = quadra::geometry;

TEST(Predicates, OrientationSigns) {
  EXPECT_EQ(g::orientation({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(g::orientation({0, 0}, {0, 1}, {1, 0}), -1);
  EXPECT_EQ(g::orientation({0, 0}, {1, 1}, {3, 3}), 0);
}

TEST(Predicates, OrientationIsExactWhereDoublesFail) {
  // (b - a) x (c - a) evaluates to 0 in doubles, but the point is strictly right of the line.
  const Point2 c{0.5000000000000001, 0.5};
  const double naive = (24.0 - 12.0) * (c.y - 12.0) - (24.0 - 12.0) * (c.x - 12.0);
  EXPECT_EQ(naive, 0.0);
  EXPECT_EQ(g::orientation({12, 12}, {24, 24}, c), -1);
}

TEST(Predicates, CollinearOrderAndPointOnSegment) {
  EXPECT_TRUE(g::collinear_are_ordered_along_line({0, 0}, {1, 0}, {2, 0}));
  EXPECT_FALSE(g::collinear_are_ordered_along_line({0, 0}, {2, 0}, {1, 0}));
  EXPECT_TRUE(g::point_on_segment({1, 1}, {0, 0}, {2, 2}));
  EXPECT_TRUE(g::point_on_segment({0, 0}, {0, 0}, {2, 2}));
  EXPECT_FALSE(g::point_on_segment({3, 3}, {0, 0}, {2, 2}));
  EXPECT_FALSE(g::point_on_segment({1, 1.0000000000000002}, {0, 0}, {2, 2}));
}

TEST(Predicates, SegmentIntersection) {
  EXPECT_TRUE(g::segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_TRUE(g::segments_cross_properly({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  // Touching at an endpoint: intersects, but not a proper crossing.
  EXPECT_TRUE(g::segments_intersect({0, 0}, {2, 0}, {1, 0}, {1, 5}));
  EXPECT_FALSE(g::segments_cross_properly({0, 0}, {2, 0}, {1, 0}, {1, 5}));
  // Collinear overlap and disjoint collinear.
  EXPECT_TRUE(g::segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));
  EXPECT_FALSE(g::segments_intersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));
  EXPECT_FALSE(g::segments_intersect({0, 0}, {1, 1}, {0, 1}, {0.4, 0.6}));
  const Point2 p = g::segment_intersection_point({0, 0}, {2, 2}, {0, 2}, {2, 0});
  EXPECT_EQ(p, (Point2{1, 1}));
}

TEST(Predicates, PointInRing) {
  const std::vector<Point2> square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_EQ(g::point_in_ring(square, {2, 2}), RingSide::inside);
  EXPECT_EQ(g::point_in_ring(square, {5, 2}), RingSide::outside);
  EXPECT_EQ(g::point_in_ring(square, {4, 2}), RingSide::on_boundary);
  EXPECT_EQ(g::point_in_ring(square, {0, 0}), RingSide::on_boundary);
  // A ray through a vertex must not double count.
  const std::vector<Point2> diamond{{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  EXPECT_EQ(g::point_in_ring(diamond, {-0.5, 0}), RingSide::inside);
  EXPECT_EQ(g::point_in_ring(diamond, {-2, 0}), RingSide::outside);
  // Orientation does not matter.
  const std::vector<Point2> cw{{0, 0}, {0, 4}, {4, 4}, {4, 0}};
  EXPECT_EQ(g::point_in_ring(cw, {1, 3}), RingSide::inside);
}
