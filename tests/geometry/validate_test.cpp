// validate(): every rejection with its exact message, every repair, source maps, performance.
#include "geometry/validate.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "geometry/input_error.hpp"
#include "geometry/polygon_io.hpp"
#include "geometry/polygon_measures.hpp"

namespace g = quadra::geometry;
using g::Point2;

namespace {

const std::string kBad = QUADRA_TEST_SOURCE_DIR "/data/bad/";
const std::string kGood = QUADRA_TEST_SOURCE_DIR "/data/good/";

/// The InputError message of reading + validating a file, or "no error".
std::string error_of(const std::string& path) {
  try {
    g::validate(g::read_polygon(path));
  } catch (const g::InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string error_of(const g::RawPolygon& raw) {
  try {
    g::validate(raw);
  } catch (const g::InputError& e) {
    return e.what();
  }
  return "no error";
}

g::RawPolygon raw_of(std::vector<std::vector<Point2>> rings) {
  g::RawPolygon raw;
  raw.source = "mem";
  for (auto& r : rings) raw.rings.push_back(g::RawRing{std::move(r), {}});
  return raw;
}

}  // namespace

// ---- rejections -----------------------------------------------------------------------------

TEST(Validate, EmptyFile) {
  EXPECT_EQ(error_of(kBad + "empty.poly.txt"),
            kBad + "empty.poly.txt: empty polygon: no ring and no vertex found");
  EXPECT_EQ(error_of(g::RawPolygon{}), "<inline>: empty polygon: no ring and no vertex found");
}

TEST(Validate, FewerThanThreeDistinctVertices) {
  EXPECT_EQ(
      error_of(kBad + "two_vertices.poly.txt"),
      kBad + "two_vertices.poly.txt:1: ring 0 (outer) has fewer than 3 distinct vertices (2)");
  EXPECT_EQ(error_of(raw_of({{{1, 1}, {1, 1}, {1, 1}}})),
            "mem: ring 0 (outer) has fewer than 3 distinct vertices (1)");
}

TEST(Validate, NonFiniteCoordinates) {
  EXPECT_EQ(error_of(kBad + "nan.poly.txt"),
            kBad + "nan.poly.txt:3: non-finite coordinate: ring 0 (outer) vertex 2 is (nan, 1)");
  EXPECT_EQ(error_of(kBad + "inf.poly.txt"),
            kBad + "inf.poly.txt:3: non-finite coordinate: ring 0 (outer) vertex 2 is (1, inf)");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of(raw_of({{{0, 0}, {1, 0}, {1, 1}}, {{-inf, 0}, {1, 0}, {0, 1}}})),
            "mem: non-finite coordinate: ring 1 (hole 0) vertex 0 is (-inf, 0)");
}

TEST(Validate, TokenThatIsNotANumber) {
  EXPECT_EQ(error_of(kBad + "not_a_number.poly.txt"),
            kBad + "not_a_number.poly.txt:3: 'abc' is not a number");
  EXPECT_EQ(error_of(kBad + "one_number.poly.txt"),
            kBad + "one_number.poly.txt:2: expected 2 coordinates 'x y', found 1");
  EXPECT_EQ(error_of(kBad + "three_numbers.poly.txt"),
            kBad + "three_numbers.poly.txt:2: expected 2 coordinates 'x y', found 3");
}

TEST(Validate, BowTie) {
  EXPECT_EQ(error_of(kBad + "bowtie.poly.txt"),
            kBad +
                "bowtie.poly.txt: self-intersection: ring 0 (outer) edge 0 (lines 2-3) crosses "
                "edge 2 (lines 4-5) at (0.5, 0.5)");
}

TEST(Validate, VertexTouchingAnotherEdge) {
  EXPECT_EQ(error_of(kBad + "touch.poly.txt"),
            kBad +
                "touch.poly.txt:5: self-touching: ring 0 (outer) vertex 3 at (2, 0) touches edge "
                "0 (lines 2-3)");
}

TEST(Validate, RepeatedNonConsecutiveVertex) {
  EXPECT_EQ(error_of(kBad + "repeated_vertex.poly.txt"),
            kBad +
                "repeated_vertex.poly.txt:7: self-touching: ring 0 (outer) vertex 5 repeats "
                "vertex 2 at (1, 1)");
}

TEST(Validate, Spike) {
  EXPECT_EQ(error_of(kBad + "spike.poly.txt"),
            kBad +
                "spike.poly.txt:3: spike: ring 0 (outer) vertex 1 at (2, 0): the boundary folds "
                "back on itself (edge 0 (lines 2-3) and edge 1 (lines 3-4) overlap)");
  // Back and forth to the same point (u == w).
  EXPECT_EQ(error_of(raw_of({{{0, 0}, {2, 0}, {0, 0}, {0, 1}, {-1, 1}}})),
            "mem: spike: ring 0 (outer) vertex 1 at (2, 0): the boundary folds back on itself "
            "(edge 0 and edge 1 overlap)");
}

TEST(Validate, AllVerticesCollinear) {
  EXPECT_EQ(error_of(kBad + "collinear.poly.txt"),
            kBad + "collinear.poly.txt: zero area: all 4 vertices of ring 0 (outer) are collinear");
}

TEST(Validate, HoleOutsideOuterRing) {
  EXPECT_EQ(error_of(kBad + "hole_outside.poly.txt"),
            kBad +
                "hole_outside.poly.txt:6: hole outside the outer ring: ring 1 (hole 0) vertex 0 "
                "at (5, 5) is outside ring 0 (outer)");
  // A "hole" that encloses the outer ring is outside it too.
  EXPECT_EQ(
      error_of(raw_of({{{1, 1}, {2, 1}, {2, 2}, {1, 2}}, {{0, 0}, {0, 4}, {4, 4}, {4, 0}}})),
      "mem: hole outside the outer ring: ring 1 (hole 0) vertex 0 at (0, 0) is outside ring 0 "
      "(outer)");
}

TEST(Validate, HoleCrossingOuterRing) {
  EXPECT_EQ(error_of(kBad + "hole_crossing.poly.txt"),
            kBad +
                "hole_crossing.poly.txt: hole crosses the outer ring: ring 0 (outer) edge 1 "
                "(lines 2-3) crosses ring 1 (hole 0) edge 1 (lines 7-8) at (4, 2)");
}

TEST(Validate, HoleTouchingOuterRing) {
  EXPECT_EQ(error_of(kBad + "hole_touching.poly.txt"),
            kBad +
                "hole_touching.poly.txt:6: hole touches the outer ring: ring 1 (hole 0) vertex 0 "
                "at (2, 0) touches ring 0 (outer) edge 0 (lines 1-2)");
}

TEST(Validate, HoleInsideAnotherHole) {
  EXPECT_EQ(error_of(kBad + "hole_in_hole.poly.txt"),
            kBad +
                "hole_in_hole.poly.txt:11: hole inside another hole: ring 2 (hole 1) vertex 0 "
                "at (2, 2) is inside ring 1 (hole 0)");
}

TEST(Validate, TwoHolesCrossing) {
  EXPECT_EQ(error_of(kBad + "holes_crossing.poly.txt"),
            kBad +
                "holes_crossing.poly.txt: holes cross: ring 1 (hole 0) edge 1 (lines 7-8) "
                "crosses ring 2 (hole 1) edge 0 (lines 11-12) at (3, 4)");
}

TEST(Validate, TwoHolesTouching) {
  EXPECT_EQ(error_of(kBad + "holes_touching.poly.txt"),
            kBad +
                "holes_touching.poly.txt:11: holes touch: ring 2 (hole 1) vertex 0 coincides "
                "with ring 1 (hole 0) vertex 2 at (4, 4)");
}

TEST(Validate, CrossingPointIsComputedInDoubles) {
  // Edges 0 and 2 cross at (1/3, 1/3) (not representable): the message prints the double.
  EXPECT_EQ(error_of(raw_of({{{0, 0}, {1, 1}, {1, 0}, {0, 0.5}}})),
            "mem: self-intersection: ring 0 (outer) edge 0 crosses edge 2 at (0.3333333333333333, "
            "0.3333333333333333)");
}

TEST(Validate, CollinearOverlapOfNonAdjacentEdges) {
  // Edge 3 runs back along edge 0's line and overlaps it: a touch, named by a vertex.
  EXPECT_EQ(error_of(raw_of({{{0, 0}, {4, 0}, {4, 2}, {3, 0}, {1, 0}, {1, 2}, {0, 2}}})),
            "mem: self-touching: ring 0 (outer) vertex 3 at (3, 0) touches edge 0");
}

TEST(Validate, UnknownExtensionAndMissingFile) {
  EXPECT_EQ(error_of(kBad + "unknown_extension.xyz"),
            kBad +
                "unknown_extension.xyz: unknown polygon format (expected .poly.txt, .txt, .poly, "
                ".geojson or .json)");
  EXPECT_EQ(error_of(kBad + "does_not_exist.poly.txt"),
            kBad + "does_not_exist.poly.txt: cannot open: No such file or directory");
}

// ---- repairs ----------------------------------------------------------------------------------

TEST(Validate, ConsecutiveDuplicatesAreDropped) {
  const auto report = g::validate(g::read_polygon(kGood + "duplicates.poly.txt"));
  EXPECT_EQ(report.repairs, (std::vector<std::string>{
                                "ring 0 (outer): dropped duplicate vertex 2 (equal to vertex 1)",
                                "ring 0 (outer): dropped duplicate vertex 5 (equal to vertex 4)"}));
  const g::Ring& ring = report.polygon.outer;
  EXPECT_EQ(ring.points, (std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(ring.source_vertex, (std::vector<std::uint32_t>{0, 1, 3, 4}));
  // Edge 1 runs (1,0) -> (1,1): file edge 2 joins the dropped duplicate 2 and vertex 3.
  // Edge 3 runs (0,1) -> (0,0): file edge 5 joins the dropped duplicate 5 and vertex 0.
  EXPECT_EQ(ring.source_edge, (std::vector<std::uint32_t>{0, 2, 3, 5}));
}

TEST(Validate, ClockwiseOuterRingIsReversed) {
  const auto report = g::validate(g::read_polygon(kGood + "clockwise.poly.txt"));
  EXPECT_EQ(
      report.repairs,
      (std::vector<std::string>{"ring 0 (outer): reversed clockwise ring to counter-clockwise"}));
  EXPECT_EQ(report.orientation_as_read, (std::vector<int>{-1}));
  const g::Ring& ring = report.polygon.outer;
  EXPECT_EQ(ring.points, (std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(ring.source_vertex, (std::vector<std::uint32_t>{0, 3, 2, 1}));
  EXPECT_EQ(ring.source_edge, (std::vector<std::uint32_t>{3, 2, 1, 0}));
  EXPECT_GT(g::signed_area(report.polygon), 0.0);
}

TEST(Validate, RepeatedClosingVertexIsDropped) {
  const auto report = g::validate(g::read_polygon(kGood + "closing.poly.txt"));
  EXPECT_EQ(
      report.repairs,
      (std::vector<std::string>{"ring 0 (outer): dropped closing vertex 4 (equal to vertex 0)"}));
  EXPECT_EQ(report.polygon.outer.source_vertex, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(report.polygon.outer.source_edge, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(report.vertices_as_read, (std::vector<std::size_t>{5}));
}

TEST(Validate, CounterClockwiseHoleIsReversed) {
  const auto report = g::validate(g::read_polygon(kGood + "hole_ccw.poly.txt"));
  EXPECT_EQ(
      report.repairs,
      (std::vector<std::string>{"ring 1 (hole 0): reversed counter-clockwise hole to clockwise"}));
  ASSERT_EQ(report.polygon.holes.size(), 1u);
  EXPECT_EQ(report.orientation_as_read, (std::vector<int>{1, 1}));
  EXPECT_EQ(g::ring_orientation(report.polygon.holes[0].points), -1);
  EXPECT_DOUBLE_EQ(g::signed_area(report.polygon), 15.0);
}

TEST(Validate, AllRepairsTogetherWithSourceMaps) {
  // Clockwise, duplicate of vertex 1 and a closing repeat: file vertices 0..5.
  const auto report = g::validate(raw_of({{{0, 0}, {0, 1}, {0, 1}, {1, 1}, {1, 0}, {0, 0}}}));
  EXPECT_EQ(report.repairs, (std::vector<std::string>{
                                "ring 0 (outer): dropped duplicate vertex 2 (equal to vertex 1)",
                                "ring 0 (outer): dropped closing vertex 5 (equal to vertex 0)",
                                "ring 0 (outer): reversed clockwise ring to counter-clockwise"}));
  const g::Ring& ring = report.polygon.outer;
  EXPECT_EQ(ring.points, (std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(ring.source_vertex, (std::vector<std::uint32_t>{0, 4, 3, 1}));
  // (0,0)->(1,0) is file edge 4 (vertex 4 -> closing vertex 5); (0,1)->(1,1) is file edge 2.
  EXPECT_EQ(ring.source_edge, (std::vector<std::uint32_t>{4, 3, 2, 0}));
}

TEST(Validate, CollinearVerticesAreKept) {
  const auto report = g::validate(g::read_polygon(kGood + "collinear_kept.poly.txt"));
  EXPECT_TRUE(report.repairs.empty());
  EXPECT_EQ(report.polygon.outer.points.size(), 6u);
  EXPECT_EQ(g::reflex_count(report.polygon), 0u);
}

// ---- performance: no all-pairs test -------------------------------------------------------

namespace {
std::vector<Point2> wavy_ring(std::size_t n) {
  std::vector<Point2> pts;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const double r = 1 + 0.3 * std::sin(37 * t);
    pts.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return pts;
}
double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

TEST(ValidatePerformance, HundredThousandVertexRing) {
  const auto raw = raw_of({wavy_ring(100000)});
  g::ValidationReport report;
  const double s = seconds_of([&] { report = g::validate(raw); });
  EXPECT_EQ(report.polygon.outer.points.size(), 100000u);
  EXPECT_LT(s, 2.0) << "validate took " << s << " s";
  // The same ring with its last vertex moved across the ring: found, and fast.
  auto bad = raw;
  bad.rings[0].points.back() = {0.5, 0.9};
  const double s2 = seconds_of([&] { EXPECT_NE(error_of(bad), "no error"); });
  EXPECT_LT(s2, 2.0);
}

TEST(ValidatePerformance, NorwayInAFewMilliseconds) {
  const auto raw = g::read_polygon(QUADRA_TEST_DATA_DIR "/norway.poly.txt");
  g::validate(raw);  // warm up
  const double s = seconds_of([&] { g::validate(raw); });
  EXPECT_LT(s, 0.05) << "validate(norway) took " << s << " s";
}
