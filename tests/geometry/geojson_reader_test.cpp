// GeoJSON reader: Polygon / MultiPolygon / Feature / FeatureCollection, errors by JSON path.
#include "geometry/geojson_reader.hpp"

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
  return g::read_geojson(in, "t.geojson");
}
std::string error_of(const std::string& text) { return quadra::test::error_of(read, text); }
}  // namespace

TEST(GeoJsonReader, FeatureCollectionWithHole) {
  const auto raw = g::read_polygon(kData + "good/square_hole.geojson");
  ASSERT_EQ(raw.rings.size(), 2u);
  EXPECT_EQ(raw.rings[0].points.size(), 5u);  // closing position kept until validation
  const auto report = g::validate(raw);
  EXPECT_EQ(report.polygon.outer.points.size(), 4u);
  ASSERT_EQ(report.polygon.holes.size(), 1u);
  EXPECT_EQ(report.repairs, (std::vector<std::string>{
                                "ring 0 (outer): dropped closing vertex 4 (equal to vertex 0)",
                                "ring 1 (hole 0): dropped closing vertex 4 (equal to vertex 0)"}));
}

TEST(GeoJsonReader, MultiPolygonWithOnePolygonAndAltitude) {
  const auto raw = g::read_polygon(kData + "good/multipolygon1.geojson");
  ASSERT_EQ(raw.rings.size(), 1u);
  EXPECT_EQ(raw.rings[0].points[1], (g::Point2{2, 0}));
  EXPECT_EQ(raw.rings[0].lines[1], 0u);
}

// Empty parts (GeoJSON's empty geometries) are not polygons: the one real part is meshed.
TEST(GeoJsonReader, MultiPolygonsEmptyPartsAreSkipped) {
  const auto raw = read(R"({"type":"MultiPolygon","coordinates":[[],[[[0,0],[1,0],[0,1]]],[]]})");
  ASSERT_EQ(raw.rings.size(), 1u);
  EXPECT_EQ(raw.rings[0].points.size(), 3u);
}

// A GeometryCollection gives its first polygonal member (points and lines are skipped).
TEST(GeoJsonReader, GeometryCollectionsFirstPolygon) {
  const auto raw =
      read(R"({"type":"GeometryCollection","geometries":[{"type":"Point","coordinates":[5,5]},)"
           R"({"type":"Polygon","coordinates":[[[0,0],[1,0],[0,1]]]},)"
           R"({"type":"Polygon","coordinates":[[[2,0],[3,0],[2,1],[2,2]]]}]})");
  ASSERT_EQ(raw.rings.size(), 1u);
  EXPECT_EQ(raw.rings[0].points.size(), 3u);
  EXPECT_EQ(error_of(R"({"type":"GeometryCollection","geometries":[{"type":"Point",)"
                     R"("coordinates":[5,5]}]})"),
            "t.geojson: $.geometries: no Polygon or MultiPolygon geometry");
}

TEST(GeoJsonReader, BareGeometry) {
  const auto raw = read(R"({"type":"Polygon","coordinates":[[[0,0],[1,0],[0,1],[0,0]]]})");
  ASSERT_EQ(raw.rings.size(), 1u);
  EXPECT_EQ(raw.rings[0].points.size(), 4u);
}

TEST(GeoJsonReader, ErrorsNameTheJsonPath) {
  EXPECT_EQ(
      error_of(
          R"({"type":"MultiPolygon","coordinates":[[[[0,0],[1,0],[0,1]]],[[[2,0],[3,0],[2,1]]]]})"),
      "t.geojson: $.coordinates: MultiPolygon with 2 polygons ($.coordinates[0], "
      "$.coordinates[1]); Quadra meshes one polygon");
  EXPECT_EQ(error_of(R"({"type":"MultiPolygon","coordinates":[[],[]]})"),
            "t.geojson: $.coordinates: MultiPolygon with no polygon");
  EXPECT_EQ(error_of(R"({"type":"Polygon","coordinates":[[[0,0],[1,0],[1,"one"],[0,0]]]})"),
            "t.geojson: $.coordinates[0][2][1]: expected a number, found string");
  EXPECT_EQ(error_of(R"({"type":"Polygon","coordinates":[[[0,0],[1],[0,1]]]})"),
            "t.geojson: $.coordinates[0][1]: a position needs 2 numbers, found 1");
  EXPECT_EQ(error_of(R"({"type":"Polygon"})"), "t.geojson: $: missing member \"coordinates\"");
  EXPECT_EQ(error_of(R"({"type":"Feature","geometry":null})"),
            "t.geojson: $.geometry: the feature has no geometry");
  EXPECT_EQ(
      error_of(R"({"type":"FeatureCollection","features":[{"type":"Feature","geometry":null}]})"),
      "t.geojson: $.features: no feature with a Polygon or MultiPolygon geometry");
  EXPECT_EQ(error_of(R"([1, 2])"), "t.geojson: $: expected an object, found array");
  // The parser's own message (with line and column) follows the file name.
  const std::string truncated =
      error_of(R"({"type":"Polygon","coordinates":[[[0,0],[1,0],[0,1]]],)");
  EXPECT_EQ(truncated.rfind("t.geojson: invalid JSON: ", 0), 0u) << truncated;
  EXPECT_NE(truncated.find("line 1, column 55"), std::string::npos) << truncated;
}

TEST(GeoJsonReader, ErrorFiles) {
  auto error_of_file = [](const std::string& name) -> std::string {
    try {
      g::validate(g::read_polygon(kData + name));
    } catch (const g::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of_file("bad/multipolygon3.geojson"),
            kData +
                "bad/multipolygon3.geojson: $.features[0].geometry.coordinates: MultiPolygon "
                "with 3 polygons ($.features[0].geometry.coordinates[0], "
                "$.features[0].geometry.coordinates[1], $.features[0].geometry.coordinates[2]); "
                "Quadra meshes one polygon");
  EXPECT_EQ(error_of_file("bad/point.geojson"),
            kData +
                "bad/point.geojson: $.geometry.type: geometry type \"Point\" is not Polygon or "
                "MultiPolygon");
  // Validation messages use ring r = coordinates[r], vertex i = coordinates[r][i].
  EXPECT_EQ(error_of_file("bad/bowtie.geojson"),
            kData +
                "bad/bowtie.geojson: self-intersection: ring 0 (outer) edge 0 crosses edge 2 "
                "at (0.5, 0.5)");
}
