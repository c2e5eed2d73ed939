// `quadra bench` and `quadra mesh --method`: rows for every method on a small polygon whose
// figures agree with meshcheck's on the written files; bad arguments refused clearly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "apps/run_quadra.hpp"
#include "mesh/meshcheck_support.hpp"

namespace {

using quadra::test::run_quadra;
using quadra::test::slurp;
namespace fs = std::filesystem;

const std::string kStar = QUADRA_TEST_DATA_DIR "/star5.poly.txt";

std::string temp(const std::string& name) { return ::testing::TempDir() + "quadra_bench_" + name; }

/// Whether a `--with-gmsh` run was refused because this quadra has no Gmsh (the CI build).
bool built_without_gmsh(const quadra::test::RunResult& r) {
  return r.status == 1 && r.err.find("built without Gmsh") != std::string::npos;
}

/// CSV text -> rows of column name -> cell.
std::vector<std::map<std::string, std::string>> parse_csv(const std::string& text) {
  std::stringstream in(text);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (line.back() == ',') cells.push_back("");
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(BenchCommand, RowsForEveryMethodAgreeWithMeshcheck) {
  const std::string out = temp("star.csv"), dir = temp("meshes");
  fs::remove_all(dir);
  auto r =
      run_quadra("bench --polygons '" + kStar + "' --sizes 0.08 --format csv --with-gmsh -o '" +
                 out + "' --write-meshes '" + dir + "'");
  bool gmsh = true;
  if (built_without_gmsh(r)) {
    gmsh = false;
    r = run_quadra("bench --polygons '" + kStar + "' --sizes 0.08 --format csv -o '" + out +
                   "' --write-meshes '" + dir + "'");
  }
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parse_csv(slurp(out));
  std::vector<std::string> methods = {"direct", "tri-merge", "cgal-triangles"};
  if (gmsh)
    methods.insert(methods.end(),
                   {"gmsh-blossom", "gmsh-allquad", "gmsh-alg6-blossom", "gmsh-alg6-allquad"});
  ASSERT_EQ(rows.size(), methods.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const std::string method = methods[i];
    SCOPED_TRACE(method);
    EXPECT_EQ(row.at("method"), method);
    EXPECT_EQ(row.at("polygon"), "star5");
    EXPECT_GT(std::stod(row.at("seconds")), 0.0);
    EXPECT_GT(std::stod(row.at("peak_heap_mb")), 0.0);
    const fs::path msh = fs::path(dir) / ("star5-0.080000-" + method + ".msh");
    ASSERT_TRUE(fs::exists(msh)) << msh;
    nlohmann::json mc;
    const int rc = quadra::test::run_meshcheck(msh, kStar, &mc, "--allow-triangles");
    EXPECT_EQ(std::stoul(row.at("quads")), mc["quads"].get<std::size_t>());
    EXPECT_EQ(std::stoul(row.at("triangles")), mc["triangles"].get<std::size_t>());
    EXPECT_EQ(std::stoul(row.at("elements")),
              mc["quads"].get<std::size_t>() + mc["triangles"].get<std::size_t>());
    EXPECT_NEAR(std::stod(row.at("irregular_fraction")), mc["irregular_fraction"].get<double>(),
                1e-6);
    if (method == "cgal-triangles") {
      // meshcheck wants at least one quad; everything else about the triangle mesh is right.
      EXPECT_EQ(rc, 1);
      EXPECT_EQ(mc["problems"], nlohmann::json::array({"no quadrilateral elements"}));
      EXPECT_EQ(row.at("quads"), "0");
      EXPECT_EQ(row.at("sj_min"), "");
      EXPECT_EQ(row.at("direct_throughput"), "");  // no quads, no throughput
      continue;
    }
    if (!method.starts_with("gmsh")) {
      EXPECT_EQ(rc, 0) << mc["problems"];
    }
    EXPECT_EQ(std::stoul(row.at("invalid")), mc["nonconvex"].get<std::size_t>());
    for (const char* key : {"sj_min", "sj_p01", "sj_mean", "eta_mean"})
      EXPECT_NEAR(std::stod(row.at(key)), mc[key].get<double>(), 2e-6) << key;
    EXPECT_NEAR(std::stod(row.at("angle_min")), mc["angle_min"].get<double>(), 1e-3);
    EXPECT_NEAR(std::stod(row.at("angle_max")), mc["angle_max"].get<double>(), 1e-3);
    if (method == "direct") {
      EXPECT_EQ(row.at("triangles"), "0");
      EXPECT_EQ(row.at("direct_speedup"), "1.00");
      EXPECT_EQ(row.at("direct_throughput"), "1.00");
    }
    // Throughput ratio: direct's quads per second over this method's, from the row's own cells.
    if (row.at("quads") != "0") {
      const double qd = std::stod(rows[0].at("quads")), sd = std::stod(rows[0].at("seconds"));
      const double q = std::stod(row.at("quads")), s = std::stod(row.at("seconds"));
      // The cells are rounded: seconds to 1e-6 s, the ratio to 0.01.
      const double r = (qd / sd) / (q / s);
      EXPECT_NEAR(std::stod(row.at("direct_throughput")), r,
                  0.006 + r * (1e-3 + 5e-7 / sd + 5e-7 / s));
    }
    if (method == "tri-merge") {
      EXPECT_GT(std::stoul(row.at("triangles")), 0u);
    }
  }
}

TEST(BenchCommand, GmshSizeIsFittedToTheTargetQuadCount) {
  // With --quads, Gmsh's h is fitted until its quad count is within 5% of the target; its row's
  // size is that h (not 2a), and stderr says what was fitted. Without Gmsh: skipped.
  const std::string base = "bench --polygons '" + kStar +
                           "' --quads 10000 --with-gmsh --methods direct,gmsh-allquad --format csv";
  const auto r = run_quadra(base);
  if (built_without_gmsh(r)) GTEST_SKIP() << "no Gmsh in this build";
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parse_csv(r.out);
  ASSERT_EQ(rows.size(), 2u);
  const double a = std::stod(rows[0].at("size"));
  EXPECT_EQ(rows[1].at("method"), "gmsh-allquad");
  EXPECT_NEAR(std::stod(rows[1].at("quads")), 10000.0, 0.05 * 10000.0);
  EXPECT_NE(r.err.find("quadra bench: gmsh-allquad on star5: h = "), std::string::npos) << r.err;
  // The same run unfitted: h = 2a, the row's size says so.
  const auto fixed = run_quadra(base + " --gmsh-fit-runs 0");
  ASSERT_EQ(fixed.status, 0) << fixed.err;
  const auto frows = parse_csv(fixed.out);
  ASSERT_EQ(frows.size(), 2u);
  EXPECT_NEAR(std::stod(frows[1].at("size")), 2.0 * a, 1e-8);
  EXPECT_EQ(fixed.err.find("h = "), std::string::npos) << fixed.err;
}

TEST(BenchCommand, GmshsAnchorSettingsGiveTheAnchorsCounts) {
  // gmsh-blossom and gmsh-allquad are the anchor CSV's settings (Frontal-Delaunay for quads):
  // at the anchor's h for star5 at 1e4 quads they give its quad counts within 1.5% (10 406 and
  // 128 triangles, triangles within 10%; 8 870), and the gmsh-alg6 methods at the same h give
  // Frontal-Delaunay's (6) 12 077 and 10 132 quads, 16% and 14% more: each method runs its own
  // algorithm. Gmsh's blossom h is the size, the all-quad one twice it. Without Gmsh: skipped.
  struct Case {
    std::string method;
    double size;
    double quads;
    double triangles;
  };
  for (const Case& c :
       {Case{"gmsh-blossom", 0.00557044, 10406, 128}, Case{"gmsh-allquad", 0.0063121, 8870, 0},
        Case{"gmsh-alg6-blossom", 0.00557044, 12077, 0},
        Case{"gmsh-alg6-allquad", 0.0063121, 10132, 0}}) {
    SCOPED_TRACE(c.method);
    std::ostringstream size;
    size << std::setprecision(9) << c.size;
    const auto r = run_quadra("bench --polygons '" + kStar + "' --sizes " + size.str() +
                              " --with-gmsh --methods " + c.method + " --format csv");
    if (built_without_gmsh(r)) GTEST_SKIP() << "no Gmsh in this build";
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = parse_csv(r.out);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].at("status"), "ok");
    EXPECT_NEAR(std::stod(rows[0].at("quads")), c.quads, 0.015 * c.quads);
    EXPECT_NEAR(std::stod(rows[0].at("triangles")), c.triangles, 0.1 * c.triangles);
  }
}

TEST(BenchCommand, AGmshTimeoutWhileFittingIsTheRowsStatus) {
  // The first fitting run stopped at the time limit: the row says timeout, without timed runs
  // (or further fitting) after it, and the exit status is 0. Without Gmsh: skipped.
  const auto r = run_quadra("bench --polygons '" + kStar +
                            "' --quads 200000 --with-gmsh --methods gmsh-allquad --time-limit 0.05 "
                            "--format csv");
  if (built_without_gmsh(r)) GTEST_SKIP() << "no Gmsh in this build";
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parse_csv(r.out);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("status"), "timeout: stopped after 0.05 s (--time-limit)");
  EXPECT_EQ(rows[0].at("quads"), "");
  EXPECT_EQ(r.err.find("h = "), std::string::npos) << r.err;
}

TEST(BenchCommand, RunsInAChildProcessOnOneThreadGiveTheSameFigures) {
  const std::string base =
      "bench --polygons '" + kStar + "' --sizes 0.08 --methods direct,tri-merge --format csv";
  const auto here = run_quadra(base);
  const auto forked = run_quadra(base + " --time-limit 600 --threads 1");
  ASSERT_EQ(here.status, 0) << here.err;
  ASSERT_EQ(forked.status, 0) << forked.err;
  const auto a = parse_csv(here.out), b = parse_csv(forked.out);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b[i].at("status"), "ok");
    for (const auto& [key, cell] : a[i]) {
      if (key == "seconds" || key == "peak_heap_mb" || key.starts_with("direct_")) continue;
      EXPECT_EQ(b[i].at(key), cell) << key;
    }
    EXPECT_GT(std::stod(b[i].at("seconds")), 0.0);
    EXPECT_GT(std::stod(b[i].at("peak_heap_mb")), 0.0);
  }
}

TEST(BenchCommand, ARunOverTheTimeLimitCostsItsRowOnly) {
  // About 3e6 quads take seconds: stopped at 0.2 s, the row says so and has no figures; the
  // next method's row is complete and the exit status is 0 (a timeout is a measurement).
  const std::string out = temp("timeout.csv"), dir = temp("timeout-meshes");
  fs::remove_all(dir);
  const auto r = run_quadra("bench --polygons '" + std::string(QUADRA_TEST_DATA_DIR) +
                            "/lshape.poly.txt' --quads 3000000 --methods direct --time-limit 0.2 "
                            "--format csv -o '" +
                            out + "' --write-meshes '" + dir + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parse_csv(slurp(out));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("status"), "timeout: stopped after 0.2 s (--time-limit)");
  for (const char* key : {"elements", "quads", "sj_min", "seconds", "direct_speedup"})
    EXPECT_EQ(rows[0].at(key), "") << key;
  EXPECT_NE(r.err.find("direct on lshape"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir)) << "no mesh file of a stopped run";
  const auto bad = run_quadra("bench --polygons '" + kStar + "' --sizes 0.1 --time-limit -1");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("--time-limit: must be a number of seconds >= 0"), std::string::npos)
      << bad.err;
  const auto threads = run_quadra("bench --polygons '" + kStar + "' --sizes 0.1 --threads -1");
  EXPECT_EQ(threads.status, 1);
  EXPECT_NE(threads.err.find("--threads: must be >= 0 (0: all cores), got -1"), std::string::npos)
      << threads.err;
}

TEST(BenchCommand, MarkdownTableByTargetQuads) {
  const auto r = run_quadra("bench --polygons '" + std::string(QUADRA_TEST_DATA_DIR) +
                            "/square.poly.txt' --quads 400 --methods direct,cgal-triangles");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| method | polygon | target_quads |"), std::string::npos) << r.out;
  // a = sqrt(1 / 400) = 0.05 on the unit square: the direct mesher gives the 20 x 20 grid.
  EXPECT_NE(r.out.find("| direct | square | 400 | 0.05000 | 400 | 400 | 0 | 0 | 1.000 |"),
            std::string::npos)
      << r.out;
}

TEST(BenchCommand, BadArgumentsAreRefusedClearly) {
  const std::string poly = "--polygons '" + kStar + "' ";
  auto r = run_quadra("bench " + poly + "--sizes 0.1 --methods direct,voronoi");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("unknown method 'voronoi'"), std::string::npos) << r.err;
  r = run_quadra("bench " + poly + "--sizes 0.1 --methods gmsh-blossom");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("gmsh-blossom needs --with-gmsh"), std::string::npos) << r.err;
  r = run_quadra("bench " + poly + "--sizes 0.1 --quads 100");
  EXPECT_EQ(r.status, 2) << r.err;
  r = run_quadra("bench " + poly);
  EXPECT_EQ(r.status, 2) << r.err;
  r = run_quadra("bench " + poly + "--sizes 0.1,-2");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--sizes: '-2' is not a finite number > 0"), std::string::npos) << r.err;
  r = run_quadra("bench --polygons /nonexistent/dir --sizes 0.1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/nonexistent/dir"), std::string::npos) << r.err;
  // Gmsh asked for but not built in (QUADRA_NO_GMSH hides a built-in Gmsh): clear, no output.
  const std::string out = temp("nogmsh.csv");
  fs::remove(out);
  r = run_quadra("bench " + poly + "--sizes 0.1 --with-gmsh -o '" + out + "'");
  if (r.status == 0) {
    setenv("QUADRA_NO_GMSH", "1", 1);
    fs::remove(out);
    r = run_quadra("bench " + poly + "--sizes 0.1 --with-gmsh -o '" + out + "'");
    unsetenv("QUADRA_NO_GMSH");
  }
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--with-gmsh: this quadra was built without Gmsh"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(MeshMethod, TriMergeReportsTrappedTrianglesTruthfully) {
  const std::string out = temp("star-trimerge.msh"), stats = temp("star-trimerge.json");
  for (const std::string matching : {"", " --matching"}) {
    const auto r = run_quadra("mesh '" + kStar + "' -a 0.05 --method tri-merge" + matching +
                              " -o '" + out + "' --stats '" + stats + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(slurp(stats));
    EXPECT_GT(j["triangles"].get<int>(), 0) << "trapped triangles on the star at a = 0.05";
    EXPECT_EQ(2 * j["quads"].get<int>() + j["triangles"].get<int>(), j["cgal_triangles"]);
    EXPECT_NE(r.out.find(std::to_string(j["triangles"].get<int>()) + " triangles left"),
              std::string::npos)
        << r.out;
    nlohmann::json mc;
    ASSERT_EQ(quadra::test::run_meshcheck(out, kStar, &mc, "--allow-triangles"), 0);
    EXPECT_EQ(mc["triangles"], j["triangles"]);
    EXPECT_EQ(mc["quads"], j["quads"]);
    EXPECT_NEAR(mc["sj_min"].get<double>(), j["sj_min"].get<double>(), 1e-12);
  }
}

TEST(MeshMethod, CgalTrianglesAndBadCombinations) {
  const std::string out = temp("star-tri.msh");
  auto r = run_quadra("mesh '" + kStar + "' -a 0.05 --method cgal-triangles -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json mc;
  quadra::test::run_meshcheck(out, kStar, &mc, "--allow-triangles");
  EXPECT_EQ(mc["quads"], 0);
  EXPECT_GT(mc["triangles"].get<int>(), 100);
  EXPECT_NEAR(mc["mesh_area"].get<double>(), mc["polygon_area"].get<double>(), 1e-12);

  r = run_quadra("mesh '" + kStar + "' -a 0.05 --method voronoi -o '" + out + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("voronoi"), std::string::npos) << r.err;
  r = run_quadra("mesh '" + kStar + "' -a 0.05 --matching -o '" + out + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--method tri-merge only"), std::string::npos) << r.err;
  r = run_quadra("mesh '" + kStar + "' -a 0.05 --method tri-merge --weights 1,1,1,1 -o '" + out +
                 "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--method direct only"), std::string::npos) << r.err;
  const std::string png = temp("star-tri.png");
  fs::remove(png);
  r = run_quadra("mesh '" + kStar + "' -a 0.05 --method tri-merge -o '" + png + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("writes .msh only"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
