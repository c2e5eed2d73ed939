// Signed area, ring orientation and reflex counts.
#include "geometry/polygon_measures.hpp"

#include <gtest/gtest.h>

#include <vector>

using quadra::geometry::Point2;
namespace g = quadra::geometry;

TEST(PolygonMeasures, SignedAreaAndOrientation) {
  const std::vector<Point2> ccw{{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  const std::vector<Point2> cw{{0, 0}, {0, 1}, {2, 1}, {2, 0}};
  EXPECT_DOUBLE_EQ(g::signed_area(ccw), 2.0);
  EXPECT_DOUBLE_EQ(g::signed_area(cw), -2.0);
  EXPECT_EQ(g::ring_orientation(ccw), 1);
  EXPECT_EQ(g::ring_orientation(cw), -1);
  // Collinear vertex at the lexicographic minimum's neighbour does not confuse the decision.
  const std::vector<Point2> with_flat{{1, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}};
  EXPECT_EQ(g::ring_orientation(with_flat), 1);
}

TEST(PolygonMeasures, ReflexCountLShapeAndHoles) {
  const std::vector<Point2> lshape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_EQ(g::reflex_count(lshape), 1u);
  // Collinear vertices are not reflex.
  const std::vector<Point2> flat{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_EQ(g::reflex_count(flat), 0u);
  g::Polygon poly;
  poly.outer.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  poly.holes.push_back({});
  poly.holes[0].points = {{1, 1}, {1, 2}, {2, 2}, {2, 1}};  // clockwise
  EXPECT_DOUBLE_EQ(g::signed_area(poly), 15.0);
  EXPECT_EQ(g::reflex_count(poly), 4u);  // the hole's corners are reflex for the domain
}
