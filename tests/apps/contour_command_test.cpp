// `quadra contour` as a user runs it on a `quadra solve` output folder: GeoJSON lines that agree
// with the solution, pictures, smoothing, refusals that write nothing.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <utility>

#include "apps/run_quadra.hpp"
#include "fem/io/nodes_csv_reader.hpp"
#include "fem/point_value.hpp"
#include "mesh/io/msh_reader.hpp"

namespace {

using quadra::test::run_quadra;
using quadra::test::slurp;
namespace fs = std::filesystem;

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "quadra_contour_" + name;
}

/// The floor plan solved once per test process, into a folder of its own: ctest runs these
/// tests as separate processes at once, and one removing a shared folder while another wrote
/// into it failed a clean-checkout run ("cannot write …/temperature.svg").
const std::string& solved() {
  /// The folder, removed when the process ends (built in place: never copied, so never
  /// removed early by a copy's destructor).
  struct Folder {
    explicit Folder(std::string p) : path(std::move(p)) {
      fs::remove_all(path);
      const auto r =
          run_quadra("solve '" QUADRA_TEST_DATA_DIR "/floorplan.problem.json' -o '" + path + "'");
      EXPECT_EQ(r.status, 0) << r.err;
    }
    Folder(const Folder&) = delete;
    Folder& operator=(const Folder&) = delete;
    ~Folder() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
    std::string path;
  };
  static const Folder dir(temp("floorplan_" + std::to_string(::getpid())));
  return dir.path;
}

std::string inputs() { return "'" + solved() + "/mesh.msh' '" + solved() + "/nodes.csv'"; }

TEST(ContourCommand, GeojsonLinesLieAtTheirLevels) {
  const std::string out = temp("lines.geojson");
  fs::remove(out);
  const auto r = run_quadra("contour " + inputs() + " --levels 40,60,80 -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("3 levels"), std::string::npos) << r.out;
  const auto doc = nlohmann::json::parse(slurp(out));
  ASSERT_EQ(doc["type"], "FeatureCollection");
  ASSERT_GE(doc["features"].size(), 3u);
  const auto mesh = quadra::mesh::read_msh(fs::path(solved()) / "mesh.msh").mesh;
  const auto t = quadra::fem::read_nodes_csv(fs::path(solved()) / "nodes.csv", mesh);
  std::size_t checked = 0;
  for (const auto& f : doc["features"]) {
    const double level = f["properties"]["level"].get<double>();
    EXPECT_TRUE(level == 40 || level == 60 || level == 80) << level;
    EXPECT_EQ(f["geometry"]["type"], "LineString");
    const auto& c = f["geometry"]["coordinates"];
    EXPECT_EQ(f["properties"]["closed"].get<bool>(), c.front() == c.back());
    for (std::size_t i = 0; i < c.size(); i += 7) {  // the Q1 solution there is the level
      const auto v =
          quadra::fem::point_value(mesh, t, {c[i][0].get<double>(), c[i][1].get<double>()});
      ASSERT_TRUE(v.has_value());
      EXPECT_NEAR(*v, level, 1e-9 * 100);
      ++checked;
    }
  }
  EXPECT_GT(checked, 10u);
}

TEST(ContourCommand, PicturesAndSmoothing) {
  const std::string png = temp("t.png"), svg = temp("t.svg"), pdf = temp("t.pdf"),
                    geo = temp("smooth.geojson");
  const auto r = run_quadra("contour " + inputs() + " --count 9 --smooth --show-mesh -o '" + png +
                            "' -o '" + svg + "' -o '" + pdf + "' -o '" + geo + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("9 levels"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kept unsmoothed"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
  EXPECT_EQ(slurp(pdf).substr(0, 5), "%PDF-");
  const auto doc = nlohmann::json::parse(slurp(geo));
  std::size_t smoothed = 0;
  for (const auto& f : doc["features"]) smoothed += f["properties"]["smoothed"].get<bool>();
  EXPECT_GT(smoothed, 0u);
}

TEST(ContourCommand, BadInputWritesNothing) {
  const std::string out = temp("bad.geojson");
  fs::remove(out);
  // nodes.csv of another mesh: the square's solution against the floor plan's mesh.
  const std::string other = temp("step3");
  ASSERT_EQ(
      run_quadra("solve '" QUADRA_TEST_DATA_DIR "/square-step3.problem.json' -o '" + other + "'")
          .status,
      0);
  auto r = run_quadra("contour '" + solved() + "/mesh.msh' '" + other +
                      "/nodes.csv' --count 3 -o '" + out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(other + "/nodes.csv:2: row for node 1"), std::string::npos) << r.err;
  r = run_quadra("contour " + inputs() + " --count 3 -o '" + temp("bad.txt") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("unknown extension (use .geojson, .svg, .png or .pdf)"), std::string::npos);
  r = run_quadra("contour " + inputs() + " --count 3 --saddle nearest -o '" + out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--saddle: unknown saddle rule \"nearest\""), std::string::npos) << r.err;
  r = run_quadra("contour " + inputs() + " -o '" + out + "'");  // neither --levels nor --count
  EXPECT_EQ(r.status, 2);
  r = run_quadra("contour " + inputs() + " --levels 1,2 --count 3 -o '" + out + "'");
  EXPECT_EQ(r.status, 2);
  r = run_quadra("contour '" + solved() + "/nope.msh' '" + solved() + "/nodes.csv' --count 3 -o '" +
                 out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(fs::exists(out)) << "nothing written for bad input";
}

}  // namespace
