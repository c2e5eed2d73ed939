// .poly.txt reader: rings, separators, comments, errors with file:line.
#include "geometry/poly_txt_reader.hpp"

#include <gtest/gtest.h>

#include "geometry/reader_support.hpp"

#include <cmath>
#include <sstream>

#include "geometry/input_error.hpp"

namespace g = quadra::geometry;

namespace {
g::RawPolygon read(const std::string& text) {
  std::istringstream in(text);
  return g::read_poly_txt(in, "t.poly.txt");
}
std::string error_of(const std::string& text) { return quadra::test::error_of(read, text); }
}  // namespace

TEST(PolyTxtReader, RingsCommentsSeparatorsAndLines) {
  const auto poly = read(
      "# header\n0 0\n1,0\n 1 , 1  # comment\n0\t1\n\n\n\nHole\n0.25 0.25\n+0.25 0.5\n0.5 "
      "0.5\nhole\n\n0.6 0.6\n0.7 0.6\n0.7 0.7\n");
  EXPECT_EQ(poly.source, "t.poly.txt");
  ASSERT_EQ(poly.rings.size(), 3u);  // blank lines and "hole" in a row start only one ring
  ASSERT_EQ(poly.rings[0].points.size(), 4u);
  EXPECT_EQ(poly.rings[0].points[1], (g::Point2{1, 0}));
  EXPECT_EQ(poly.rings[0].points[2], (g::Point2{1, 1}));
  EXPECT_EQ(poly.rings[0].lines, (std::vector<std::uint32_t>{2, 3, 4, 5}));
  ASSERT_EQ(poly.rings[1].points.size(), 3u);
  EXPECT_EQ(poly.rings[1].lines[0], 10u);
  EXPECT_EQ(poly.rings[1].points[1], (g::Point2{0.25, 0.5}));
  EXPECT_EQ(poly.rings[2].points.size(), 3u);
  EXPECT_EQ(poly.rings[2].lines[0], 15u);
}

TEST(PolyTxtReader, EmptyInputHasNoRing) {
  EXPECT_TRUE(read("").rings.empty());
  EXPECT_TRUE(read("# only a comment\n\n").rings.empty());
}

TEST(PolyTxtReader, TokenThatIsNotANumber) {
  EXPECT_EQ(error_of("0 0\n1 0\n1 abc\n"), "t.poly.txt:3: 'abc' is not a number");
  EXPECT_EQ(error_of("0 0\n1x 0\n"), "t.poly.txt:2: '1x' is not a number");
  EXPECT_EQ(error_of("0 0\n1e999 0\n"), "t.poly.txt:2: '1e999' is out of the range of a double");
}

TEST(PolyTxtReader, ControlBytesInATokenAreShownEscaped) {
  // A NUL byte cut the message short where it was printed ("t.poly.txt:1: '").
  EXPECT_EQ(error_of(std::string("0 0\n1 \0\x01z\n", 10)),
            "t.poly.txt:2: '\\x00\\x01z' is not a number");
  EXPECT_EQ(error_of("0 " + std::string(50, '9') + "x\n"),
            "t.poly.txt:1: '" + std::string(40, '9') + "...' is not a number");
}

TEST(PolyTxtReader, ACommentOnlyLineEndsTheRingAsABlankLineDoes) {
  // As meshcheck.py reads it: the line is blank once its comment is removed.
  const auto poly = read("0 0\n1 0\n# between\n1 1\n0 1\n2 2\n");
  ASSERT_EQ(poly.rings.size(), 2u);
  EXPECT_EQ(poly.rings[1].lines[0], 4u);
}

TEST(PolyTxtReader, WrongNumberOfCoordinates) {
  EXPECT_EQ(error_of("0 0\n1\n"), "t.poly.txt:2: expected 2 coordinates 'x y', found 1");
  EXPECT_EQ(error_of("0 0 0\n"), "t.poly.txt:1: expected 2 coordinates 'x y', found 3");
  EXPECT_EQ(error_of("hole\n0 0\n"), "t.poly.txt:1: 'hole' before the outer ring");
}

TEST(PolyTxtReader, NanAndInfinityParseForValidation) {
  const auto poly = read("nan 0\n1 inf\n-infinity 2\n");
  ASSERT_EQ(poly.rings.size(), 1u);
  EXPECT_TRUE(std::isnan(poly.rings[0].points[0].x));
  EXPECT_TRUE(std::isinf(poly.rings[0].points[1].y));
  EXPECT_TRUE(std::isinf(poly.rings[0].points[2].x));
}

TEST(PolyTxtReader, ByteOrderMarkAndCrLf) {
  const auto poly = read(
      "\xEF\xBB\xBF"
      "0 0\r\n1 0\r\nhole\r\n0.5 0.5\r\n");
  ASSERT_EQ(poly.rings.size(), 2u);
  EXPECT_EQ(poly.rings[0].points[0], (g::Point2{0, 0}));
  EXPECT_EQ(poly.rings[1].points[0], (g::Point2{0.5, 0.5}));
}
