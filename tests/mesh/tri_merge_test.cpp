// Triangulate-and-merge: quads strictly convex, triangles conserved, greedy vs matching, and
// the trapped triangles reported truthfully (checked by meshcheck on the written file).
#include "mesh/tri_merge.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "apps/run_quadra.hpp"
#include "geometry/polygon_io.hpp"
#include "geometry/predicates.hpp"
#include "mesh/io/mixed_msh_writer.hpp"
#include "mesh/meshcheck_support.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

namespace fs = std::filesystem;
using geometry::Point2;

TEST(MergeCost, IsTheLargestDeviationFromARightAngle) {
  EXPECT_NEAR(merge_cost({Point2{0, 0}, {1, 0}, {1, 1}, {0, 1}}), 0.0, 1e-12);
  // Rhombus with 60° and 120° corners.
  const double h = std::sqrt(3.0) / 2;
  EXPECT_NEAR(merge_cost({Point2{0, 0}, {1, 0}, {1.5, h}, {0.5, h}}), 30.0, 1e-9);
}

TEST(MergeTriangles, ConvexPairBecomesAQuadAndADartDoesNot) {
  MixedMesh square;
  square.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  const MixedMesh merged = merge_triangles(square, MergeMethod::greedy);
  ASSERT_EQ(merged.quads.size(), 1u);
  EXPECT_TRUE(merged.triangles.empty());
  // The quad is the square, counter-clockwise.
  const auto& q = merged.quads[0];
  for (int k = 0; k < 4; ++k)
    EXPECT_GT(geometry::orientation(merged.nodes[q[k]], merged.nodes[q[(k + 1) % 4]],
                                    merged.nodes[q[(k + 2) % 4]]),
              0);

  MixedMesh dart;  // (0,0), (2,1), (0,2) and the reflex node (0.5,1): union not convex
  dart.nodes = {{0, 0}, {2, 1}, {0, 2}, {0.5, 1}};
  dart.triangles = {{0, 1, 3}, {3, 1, 2}};
  const MixedMesh kept = merge_triangles(dart, MergeMethod::matching);
  EXPECT_TRUE(kept.quads.empty());
  EXPECT_EQ(kept.triangles.size(), 2u);
}

TEST(MergeTriangles, APairMakingABadQuadIsNotMerged) {
  // Two triangles on the diagonal (0,0)-(2,0) whose union is the kite (0,0), (1,-h), (2,0),
  // (1,h): strictly convex, corners of 2·atan(h) at (0,0) and (2,0) and their supplements at
  // (1,±h), so scaled Jacobian sin(2·atan(h)).
  for (const double h : {0.02, 0.1, 0.5}) {
    MixedMesh kite;
    kite.nodes = {{0, 0}, {1, -h}, {2, 0}, {1, h}};
    kite.triangles = {{0, 1, 2}, {0, 2, 3}};
    const double sj = std::sin(2 * std::atan(h));
    const std::array<Point2, 4> q{kite.nodes[0], kite.nodes[1], kite.nodes[2], kite.nodes[3]};
    EXPECT_NEAR(quad_quality(q).scaled_jacobian, sj, 1e-12);
    for (MergeMethod method : {MergeMethod::greedy, MergeMethod::matching}) {
      SCOPED_TRACE("h = " + std::to_string(h));
      // Default threshold 0.2: h = 0.02 (SJ 0.04) and h = 0.1 (SJ 0.198) stay triangles.
      const MixedMesh d = merge_triangles(kite, method);
      EXPECT_EQ(d.quads.size(), sj > kDefaultMergeMinScaledJacobian ? 1u : 0u);
      EXPECT_EQ(d.triangles.size(), sj > kDefaultMergeMinScaledJacobian ? 0u : 2u);
      // Threshold 0: strict convexity alone merges all three.
      EXPECT_EQ(merge_triangles(kite, method, 0.0).quads.size(), 1u);
      // The threshold is strict: a quad at exactly the threshold is not merged.
      EXPECT_EQ(merge_triangles(kite, method, quad_quality(q).scaled_jacobian).quads.size(), 0u);
    }
  }
  EXPECT_FALSE(mergeable_quad({Point2{0, 0}, {1, 0}, {2, 0}, {1, 1}}, 0.0)) << "180° corner";
  EXPECT_TRUE(mergeable_quad({Point2{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.99));
  MixedMesh none;
  EXPECT_THROW((void)merge_triangles(none, MergeMethod::greedy, -0.1), std::invalid_argument);
  EXPECT_THROW((void)merge_triangles(none, MergeMethod::greedy, std::nan("")),
               std::invalid_argument);
}

TEST(MergeTriangles, MatchingPairsAChainThatGreedyBreaks) {
  // Chain T0 - T1 - T2 - T3; T1 ∪ T2 is the unit square (cost 0), so greedy takes it and leaves
  // T0 and T3 alone; the maximum matching pairs T0T1 and T2T3 instead.
  MixedMesh m;
  m.nodes = {{-1, 0.2}, {0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 0.8}};
  // b0 = 0, b1 = 1, b2 = 2, u0 = 3, u1 = 4, u2 = 5
  m.triangles = {{0, 1, 3}, {1, 4, 3}, {1, 2, 4}, {2, 5, 4}};
  const MixedMesh g = merge_triangles(m, MergeMethod::greedy);
  EXPECT_EQ(g.quads.size(), 1u);
  EXPECT_EQ(g.triangles.size(), 2u);
  const MixedMesh w = merge_triangles(m, MergeMethod::matching);
  EXPECT_EQ(w.quads.size(), 2u);
  EXPECT_EQ(w.triangles.size(), 0u);
}

TEST(TriMerge, LeavesTrappedTrianglesOnTheStarAndReportsThemTruthfully) {
  const std::string poly = QUADRA_TEST_DATA_DIR "/star5.poly.txt";
  const auto polygon = geometry::load_polygon(poly);
  TriangleMeshOptions o;
  o.size = 0.05;
  const MixedMesh tris = triangulate_polygon(polygon, o);
  const fs::path dir = fs::temp_directory_path() / "quadra_tri_merge_test";
  fs::create_directories(dir);
  std::size_t greedy_left = 0;
  for (MergeMethod method : {MergeMethod::greedy, MergeMethod::matching}) {
    const MixedMesh m = merge_triangles(tris, method);
    EXPECT_EQ(2 * m.quads.size() + m.triangles.size(), tris.triangles.size());
    EXPECT_GT(m.quads.size(), tris.triangles.size() / 3);
    if (method == MergeMethod::greedy) {
      EXPECT_GT(m.triangles.size(), 0u) << "greedy merging traps triangles on star5 at a=0.05";
      greedy_left = m.triangles.size();
    } else {
      EXPECT_LE(m.triangles.size(), greedy_left) << "the matching has maximum cardinality";
    }
    const fs::path msh = dir / (method == MergeMethod::greedy ? "greedy.msh" : "matching.msh");
    write_msh(msh, m);
    nlohmann::json report;
    ASSERT_EQ(test::run_meshcheck(msh, poly, &report, "--allow-triangles"), 0) << report.dump();
    EXPECT_EQ(report["quads"], m.quads.size());
    EXPECT_EQ(report["triangles"], m.triangles.size());
    EXPECT_EQ(report["nonconvex"], 0);
  }
}

}  // namespace
}  // namespace quadra::mesh

namespace quadra::mesh {
namespace {

TEST(TriMerge, EveryMergedQuadIsAboveTheThresholdOnTheStarAndIceland) {
  // meshcheck judges the written files: its min scaled Jacobian of the quads exceeds the
  // threshold, for the default (0.2) and a stricter 0.4, greedy and matching.
  const fs::path dir = fs::temp_directory_path() / "quadra_tri_merge_threshold_test";
  fs::create_directories(dir);
  for (const char* name : {"star5", "iceland"}) {
    const std::string poly = std::string(QUADRA_TEST_DATA_DIR "/") + name + ".poly.txt";
    TriangleMeshOptions o;
    o.size = std::string(name) == "star5" ? 0.05 : 0.08;
    const MixedMesh tris = triangulate_polygon(geometry::load_polygon(poly), o);
    for (const double threshold : {kDefaultMergeMinScaledJacobian, 0.4}) {
      std::size_t left = 0;
      for (MergeMethod method : {MergeMethod::greedy, MergeMethod::matching}) {
        SCOPED_TRACE(std::string(name) + " threshold " + std::to_string(threshold));
        const MixedMesh m = merge_triangles(tris, method, threshold);
        ASSERT_GT(m.quads.size(), 0u);
        EXPECT_EQ(2 * m.quads.size() + m.triangles.size(), tris.triangles.size());
        const fs::path msh = dir / (std::string(name) + ".msh");
        write_msh(msh, m);
        nlohmann::json report;
        ASSERT_EQ(test::run_meshcheck(msh, poly, &report, "--allow-triangles"), 0) << report.dump();
        EXPECT_GT(report["sj_min"].get<double>(), threshold);
        if (method == MergeMethod::greedy)
          left = m.triangles.size();
        else
          EXPECT_LE(m.triangles.size(), left) << "the matching has maximum cardinality";
      }
    }
  }
}

TEST(TriMerge, MergeMinSjOnTheCommandLine) {
  const std::string star = QUADRA_TEST_DATA_DIR "/star5.poly.txt";
  const std::string out = ::testing::TempDir() + "quadra_merge_min_sj.msh";
  const std::string stats = ::testing::TempDir() + "quadra_merge_min_sj.json";
  auto r =
      test::run_quadra("mesh '" + star + "' -a 0.05 --method tri-merge --merge-min-sj 0.5 -o '" +
                       out + "' --stats '" + stats + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(test::slurp(stats));
  EXPECT_EQ(j["merge_min_sj"].get<double>(), 0.5);
  EXPECT_GT(j["sj_min"].get<double>(), 0.5);
  r = test::run_quadra("mesh '" + star + "' -a 0.05 --method tri-merge --merge-min-sj 1.5 -o '" +
                       out + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--merge-min-sj"), std::string::npos) << r.err;
  r = test::run_quadra("mesh '" + star + "' -a 0.05 --merge-min-sj 0.3 -o '" + out + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--merge-min-sj: applies to --method tri-merge only"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace quadra::mesh
