// Triangle .poly reader: sections, loops, outer/hole classification, errors.
#include "geometry/triangle_poly_reader.hpp"

#include <gtest/gtest.h>

#include "geometry/reader_support.hpp"

#include <sstream>

#include "geometry/input_error.hpp"
#include "geometry/polygon_io.hpp"
#include "geometry/validate.hpp"

namespace g = quadra::geometry;

namespace {
const std::string kData = QUADRA_TEST_SOURCE_DIR "/data/";
g::RawPolygon read(const std::string& text) {
  std::istringstream in(text);
  return g::read_triangle_poly(in, "t.poly");
}
std::string error_of(const std::string& text) { return quadra::test::error_of(read, text); }
}  // namespace

TEST(TrianglePolyReader, SquareWithHoleFromFile) {
  const auto raw = g::read_polygon(kData + "good/square_hole.poly");
  ASSERT_EQ(raw.rings.size(), 2u);
  EXPECT_EQ(raw.rings[0].points, (std::vector<g::Point2>{{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
  EXPECT_EQ(raw.rings[0].lines, (std::vector<std::uint32_t>{3, 4, 5, 6}));
  // The hole loop starts at its lowest-numbered segment (5: 6 -> 7).
  EXPECT_EQ(raw.rings[1].points, (std::vector<g::Point2>{{1, 3}, {3, 3}, {3, 1}, {1, 1}}));
  const auto report = g::validate(raw);
  EXPECT_EQ(report.polygon.holes.size(), 1u);
  EXPECT_TRUE(report.repairs.empty());
}

TEST(TrianglePolyReader, OuterLoopGivenAfterHoleAndZeroBasedIds) {
  const auto raw = read(
      "8 2\n0 1 1\n1 2 1\n2 2 2\n3 1 2\n4 0 0\n5 3 0\n6 3 3\n7 0 3\n8\n0 0 1\n1 1 2\n2 2 3\n3 3 "
      "0\n4 4 5\n5 5 6\n6 6 7\n7 7 4\n1\n0 1.5 1.5\n");
  ASSERT_EQ(raw.rings.size(), 2u);
  EXPECT_EQ(raw.rings[0].points[0], (g::Point2{0, 0}));  // the enclosing loop is outer
  EXPECT_EQ(raw.rings[1].points[0], (g::Point2{1, 1}));
}

TEST(TrianglePolyReader, Errors) {
  EXPECT_EQ(error_of("3 3 0 0\n"), "t.poly:1: dimension is 3, expected 2");
  EXPECT_EQ(error_of("0 2 0 0\n"),
            "t.poly:1: 0 vertices: vertices in a separate .node file are not supported");
  EXPECT_EQ(error_of("3 2 0 0\n1 0 0\n2 1 0\n"),
            "t.poly:3: unexpected end of file, expected vertex 3 of 3");
  EXPECT_EQ(error_of("3 2 0 0\n1 0 0\n3 1 0\n"), "t.poly:3: vertex id 3 out of order, expected 2");
  EXPECT_EQ(error_of("3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0\n0 0 1\n1 1 2\n2 2 5\n"),
            "t.poly:8: segment endpoint 5 is not a vertex id (0..2)");
  EXPECT_EQ(error_of("3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0\n0 0 1\n1 1 2\n2 2 2\n"),
            "t.poly:8: segment joins vertex 2 to itself");
  EXPECT_EQ(error_of("4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 5 5\n3 0\n0 0 1\n1 1 2\n2 2 0\n0\n"),
            "t.poly:5: vertex 3 is on no segment; Quadra meshes closed boundary loops only");
  EXPECT_EQ(error_of("3 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0\n0 0 1\n1 1 2\n2 2 0\n"),
            "t.poly:8: unexpected end of file, expected the hole header '<#holes>'");
}

TEST(TrianglePolyReader, ErrorFiles) {
  auto error_of_file = [](const std::string& name) -> std::string {
    try {
      g::validate(g::read_polygon(kData + name));
    } catch (const g::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of_file("bad/open_loop.poly"),
            kData +
                "bad/open_loop.poly:3: vertex 1 is an endpoint of 1 segment; each vertex must join "
                "exactly 2 (closed, simple loops)");
  EXPECT_EQ(error_of_file("bad/no_hole_point.poly"),
            kData +
                "bad/no_hole_point.poly:7: the boundary loop through this vertex lies inside the "
                "outer loop but contains no hole point; internal boundaries are not supported");
  EXPECT_EQ(error_of_file("bad/bad_vertex.poly"),
            kData + "bad/bad_vertex.poly:3: 'x' is not a number");
  // Two separate squares: no single outer loop.
  EXPECT_EQ(error_of("6 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 5 5\n4 6 5\n5 5 6\n6 0\n0 0 1\n1 1 2\n2 2 "
                     "0\n3 3 4\n4 4 5\n5 5 3\n0\n"),
            "t.poly: 2 boundary loops lie outside one another (loops through lines 2 5); Quadra "
            "meshes one polygon with one outer loop");
}
