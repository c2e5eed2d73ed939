// Every benchmark polygon validates unchanged and has the reflex count of the data README.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "geometry/polygon_io.hpp"
#include "geometry/polygon_measures.hpp"
#include "geometry/validate.hpp"

namespace g = quadra::geometry;

namespace {

/// Reflex counts from /work/shared/data/polygons/README.md, except norway (see below).
const std::map<std::string, std::size_t> kReflex = {
    {"square", 0},     {"lshape", 1},       {"floorplan", 4},
    {"ngon11", 0},     {"star5", 5},        {"comb10", 18},
    {"spiral", 143},   {"randstar200", 98}, {"randsimple1000", 498},
    {"degenerate", 1}, {"norway", 476},     {"britain", 90},
    {"iceland", 59}};

/// Turn angle at vertex i in degrees (doubles; only used to explain the norway count).
double turn_degrees(const std::vector<g::Point2>& p, std::size_t i) {
  const std::size_t n = p.size();
  const auto& a = p[(i + n - 1) % n];
  const auto& b = p[i];
  const auto& c = p[(i + 1) % n];
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
  return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy) * 180.0 / M_PI;
}

}  // namespace

TEST(BenchmarkPolygons, AllValidateWithReadmeReflexCounts) {
  for (const auto& [name, reflex] : kReflex) {
    SCOPED_TRACE(name);
    const auto report = g::validate(g::read_polygon(QUADRA_TEST_DATA_DIR "/" + name + ".poly.txt"));
    EXPECT_TRUE(report.repairs.empty());
    EXPECT_TRUE(report.polygon.holes.empty());
    EXPECT_EQ(report.orientation_as_read, (std::vector<int>{1}));
    EXPECT_GT(g::signed_area(report.polygon), 0.0);
    EXPECT_EQ(g::reflex_count(report.polygon), reflex);
  }
}

// The README gives norway 458 reflex and 96 collinear vertices: that count treats nearly
// collinear vertices as flat. Exactly (DESIGN §3: no epsilon) only 66 vertices are collinear;
// 18 of the other 30 turn right by less than 1e-6 degree, so the exact reflex count is 476.
TEST(BenchmarkPolygons, NorwayReflexCountDiffersFromReadmeOnlyByNearlyFlatVertices) {
  const auto report = g::validate(g::read_polygon(QUADRA_TEST_DATA_DIR "/norway.poly.txt"));
  const auto& p = report.polygon.outer.points;
  ASSERT_EQ(p.size(), 1063u);
  std::size_t clearly_reflex = 0, nearly_flat = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double t = turn_degrees(p, i);
    if (t < -1e-6) ++clearly_reflex;
    if (std::abs(t) <= 1e-6) ++nearly_flat;
  }
  EXPECT_EQ(clearly_reflex, 458u);  // the README's figure
  EXPECT_EQ(nearly_flat, 96u);      // the README's "96 collinear vertices"
  EXPECT_EQ(g::reflex_count(report.polygon), 476u);
}
