// `quadra check`: exit codes 0/1 and stderr messages, run as a process.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include "apps/run_quadra.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

using quadra::test::run_quadra;
using quadra::test::RunResult;

const std::string kData = QUADRA_TEST_SOURCE_DIR "/data/";

}  // namespace

TEST(CheckCommand, GoodBenchmarkPolygon) {
  const RunResult r = run_quadra("check '" QUADRA_TEST_DATA_DIR "/lshape.poly.txt'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("rings: 1 (outer + 0 holes)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("vertices: 6 (6 as read)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ring 0 (outer): 6 vertices (6 as read), counter-clockwise as read\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("area: 0.75\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("reflex vertices: 1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("repairs: 0\n"), std::string::npos) << r.out;
}

TEST(CheckCommand, RepairsAreListed) {
  const RunResult r = run_quadra("check '" + kData + "good/clockwise.poly.txt'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("clockwise as read\n"), std::string::npos) << r.out;
  EXPECT_NE(
      r.out.find("repairs: 1\n  ring 0 (outer): reversed clockwise ring to counter-clockwise\n"),
      std::string::npos)
      << r.out;
}

TEST(CheckCommand, JsonOutput) {
  const RunResult r = run_quadra("check --json '" + kData + "good/square_hole.poly'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rings"], 2);
  EXPECT_EQ(j["holes"], 1);
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_DOUBLE_EQ(j["area"].get<double>(), 12.0);
  EXPECT_EQ(j["reflex_vertices"], 4);
  EXPECT_EQ(j["ring_details"][1]["orientation_as_read"], "clockwise");
  EXPECT_TRUE(j["repairs"].empty());
}

TEST(CheckCommand, GoodFilesExitZero) {
  for (const char* name :
       {"good/duplicates.poly.txt", "good/closing.poly.txt", "good/hole_ccw.poly.txt",
        "good/collinear_kept.poly.txt", "good/square_hole.geojson", "good/multipolygon1.geojson"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_quadra("check '" + kData + name + "'");
    EXPECT_EQ(r.status, 0) << r.err;
  }
}

TEST(CheckCommand, BadFilesExitOneWithMessage) {
  const std::pair<const char*, const char*> cases[] = {
      {"bad/empty.poly.txt", ": empty polygon: no ring and no vertex found"},
      {"bad/two_vertices.poly.txt", ":1: ring 0 (outer) has fewer than 3 distinct vertices (2)"},
      {"bad/nan.poly.txt", ":3: non-finite coordinate: ring 0 (outer) vertex 2 is (nan, 1)"},
      {"bad/inf.poly.txt", ":3: non-finite coordinate: ring 0 (outer) vertex 2 is (1, inf)"},
      {"bad/not_a_number.poly.txt", ":3: 'abc' is not a number"},
      {"bad/one_number.poly.txt", ":2: expected 2 coordinates 'x y', found 1"},
      {"bad/bowtie.poly.txt",
       ": self-intersection: ring 0 (outer) edge 0 (lines 2-3) crosses edge 2 (lines 4-5) at "
       "(0.5, 0.5)"},
      {"bad/touch.poly.txt",
       ":5: self-touching: ring 0 (outer) vertex 3 at (2, 0) touches edge 0 (lines 2-3)"},
      {"bad/spike.poly.txt", ":3: spike: ring 0 (outer) vertex 1 at (2, 0)"},
      {"bad/collinear.poly.txt", ": zero area: all 4 vertices of ring 0 (outer) are collinear"},
      {"bad/repeated_vertex.poly.txt",
       ":7: self-touching: ring 0 (outer) vertex 5 repeats vertex 2"},
      {"bad/hole_outside.poly.txt", ":6: hole outside the outer ring: ring 1 (hole 0)"},
      {"bad/hole_crossing.poly.txt", ": hole crosses the outer ring: ring 0 (outer) edge 1"},
      {"bad/hole_in_hole.poly.txt", ":11: hole inside another hole: ring 2 (hole 1)"},
      {"bad/holes_crossing.poly.txt", ": holes cross: ring 1 (hole 0) edge 1"},
      {"bad/hole_touching.poly.txt", ":6: hole touches the outer ring"},
      {"bad/multipolygon3.geojson",
       ": $.features[0].geometry.coordinates: MultiPolygon with 3 polygons "
       "($.features[0].geometry.coordinates[0], $.features[0].geometry.coordinates[1], "
       "$.features[0].geometry.coordinates[2]); Quadra meshes one polygon"},
      {"bad/truncated.geojson", ": invalid JSON: "},
      {"bad/open_loop.poly", ":3: vertex 1 is an endpoint of 1 segment"},
      {"bad/unknown_extension.xyz", ": unknown polygon format"},
      {"bad/does_not_exist.poly.txt", ": cannot open: No such file or directory"},
  };
  for (const auto& [name, message] : cases) {
    SCOPED_TRACE(name);
    const RunResult r = run_quadra("check '" + kData + name + "'");
    EXPECT_EQ(r.status, 1);  // exactly 1: an input error, not a crash
    EXPECT_EQ(r.out, "");
    const std::string expected = "quadra: error: " + kData + name + message;
    EXPECT_EQ(r.err.rfind(expected, 0), 0u) << r.err;
    EXPECT_EQ(r.err.back(), '\n');
  }
}

TEST(CheckCommand, MissingArgumentIsAUsageError) {
  const RunResult r = run_quadra("check");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.status, -1);
}
