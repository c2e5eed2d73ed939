// Quad quality: golden values (Verdict style) and agreement with meshcheck.
#include "mesh/quality.hpp"
#include "mesh/meshcheck_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "mesh/io/msh_writer.hpp"

namespace quadra::mesh {
namespace {

using geometry::Point2;
namespace fs = std::filesystem;

struct Golden {
  const char* name;
  std::array<Point2, 4> corners;
  double sj, min_angle, max_angle, edge_ratio, eta, area;
};

const double kS = std::sqrt(3.0) / 2.0;

const Golden kGolden[] = {
    {"unit_square", {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, 1.0, 90.0, 90.0, 1.0, 1.0, 1.0},
    {"rectangle_1x7", {{{0, 0}, {7, 0}, {7, 1}, {0, 1}}}, 1.0, 90.0, 90.0, 7.0, 1.0, 7.0},
    {"rhombus_60", {{{0, 0}, {1, 0}, {1.5, kS}, {0.5, kS}}}, kS, 60.0, 120.0, 1.0, 2.0 / 3.0, kS},
    {"trapezoid",
     {{{0, 0}, {4, 0}, {3, 1}, {1, 1}}},
     std::sqrt(0.5),
     45.0,
     135.0,
     4.0 / std::sqrt(2.0),
     0.5,
     3.0},
    // Arrowhead: the corner at (0.5, 1) is reflex (233.13°), so the scaled Jacobian is < 0.
    {"non_convex",
     {{{0, 0}, {2, 1}, {0, 2}, {0.5, 1}}},
     -0.8,
     36.86989764584403,
     233.13010235415598,
     2.0,
     -0.590334470601733,
     1.5},
};

TEST(QuadQuality, GoldenValues) {
  for (const Golden& g : kGolden) {
    SCOPED_TRACE(g.name);
    const QuadQuality q = quad_quality(g.corners);
    EXPECT_NEAR(q.scaled_jacobian, g.sj, 1e-12);
    EXPECT_NEAR(q.min_angle, g.min_angle, 1e-11);
    EXPECT_NEAR(q.max_angle, g.max_angle, 1e-11);
    EXPECT_NEAR(q.edge_ratio, g.edge_ratio, 1e-12);
    EXPECT_NEAR(q.eta, g.eta, 1e-12);
    EXPECT_NEAR(q.area, g.area, 1e-12);
  }
}

TEST(QuadQuality, NonConvexIsBelowZeroAndDegenerateIsMinusOne) {
  EXPECT_LT(quad_quality(kGolden[4].corners).scaled_jacobian, 0.0);
  // A repeated corner: zero-length edge -> scaled Jacobian -1, edge ratio inf (as meshcheck).
  const QuadQuality d = quad_quality({{{0, 0}, {1, 0}, {1, 0}, {0, 1}}});
  EXPECT_EQ(d.scaled_jacobian, -1.0);
  EXPECT_TRUE(std::isinf(d.edge_ratio));
  // Clockwise square: every corner turns the wrong way.
  EXPECT_EQ(quad_quality({{{0, 0}, {0, 1}, {1, 1}, {1, 0}}}).scaled_jacobian, -1.0);
}

TEST(Percentile, MatchesNumpyLinear) {
  // numpy.percentile(..., 1) values computed with numpy 1.24.
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 1), 1.03);
  EXPECT_DOUBLE_EQ(percentile({5.0}, 1), 5.0);
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2, 10, 7, 0.5, 0.25}, 1), 0.265);
  std::vector<double> sq;
  for (int i = 0; i <= 200; ++i) sq.push_back(double(i) * i);
  EXPECT_DOUBLE_EQ(percentile(sq, 1), 4.0);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 0), 1.0);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 100), 4.0);
  EXPECT_TRUE(std::isnan(percentile({}, 1)));
}

TEST(Histogram, FixedBinsWithOutliers) {
  const Histogram h = make_histogram({-1.0, 0.0, 0.5, 0.99, 1.0, 2.0}, {0.0, 0.5, 1.0});
  EXPECT_EQ(h.below, 1u);
  EXPECT_EQ(h.above, 1u);
  ASSERT_EQ(h.counts.size(), 2u);
  EXPECT_EQ(h.counts[0], 1u);  // 0.0
  EXPECT_EQ(h.counts[1], 3u);  // 0.5, 0.99, 1.0 (last edge included)
  EXPECT_THROW((void)make_histogram({}, {1.0}), std::invalid_argument);
}

// A structured nx × ny grid on [0, w] × [0, h], optionally with jittered interior nodes.
QuadMesh grid(int nx, int ny, double w, double h, double jitter = 0.0, unsigned seed = 1) {
  QuadMesh m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      Point2 p{w * i / nx, h * j / ny};
      if (jitter > 0 && i > 0 && i < nx && j > 0 && j < ny) {
        p.x += jitter * w / nx * u(rng);
        p.y += jitter * h / ny * u(rng);
      }
      m.nodes.push_back(p);
    }
  auto id = [&](int i, int j) { return std::uint32_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  for (int i = 0; i < nx; ++i) m.boundary.push_back({id(i, 0), id(i + 1, 0), 0, 0});
  for (int j = 0; j < ny; ++j) m.boundary.push_back({id(nx, j), id(nx, j + 1), 0, 1});
  for (int i = nx; i > 0; --i) m.boundary.push_back({id(i, ny), id(i - 1, ny), 0, 2});
  for (int j = ny; j > 0; --j) m.boundary.push_back({id(0, j), id(0, j - 1), 0, 3});
  return m;
}

// A triangle cut into 3 quads around its centroid: one interior node of valence 3.
QuadMesh triangle_like() {
  QuadMesh m;
  m.nodes = {{0, 0}, {2, 0}, {1, 2}, {1, 0}, {1.5, 1}, {0.5, 1}, {1, 2.0 / 3.0}};
  // 0 A, 1 B, 2 C, 3 mAB, 4 mBC, 5 mCA, 6 G
  m.quads = {{0, 3, 6, 5}, {3, 1, 4, 6}, {6, 4, 2, 5}};
  m.boundary = {{0, 3, 0, 0}, {3, 1, 0, 0}, {1, 4, 0, 1}, {4, 2, 0, 1}, {2, 5, 0, 2}, {5, 0, 0, 2}};
  return m;
}

TEST(MeshQuality, GridIsPerfect) {
  const QualityReport r = mesh_quality(grid(4, 3, 4.0, 3.0));
  EXPECT_EQ(r.quads, 12u);
  EXPECT_EQ(r.invalid, 0u);
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_DOUBLE_EQ(r.scaled_jacobian.min, 1.0);
  EXPECT_DOUBLE_EQ(r.scaled_jacobian.p01, 1.0);
  EXPECT_DOUBLE_EQ(r.eta.mean, 1.0);
  EXPECT_DOUBLE_EQ(r.edge_ratio.max, 1.0);
  EXPECT_NEAR(r.area.mean, 1.0, 1e-15);
  EXPECT_EQ(r.interior_nodes, 6u);  // (4 - 1) × (3 - 1)
  EXPECT_EQ(r.irregular_nodes, 0u);
  EXPECT_EQ(r.irregular_fraction, 0.0);
  EXPECT_EQ(r.valence_histogram.at(4), 6u);
  EXPECT_EQ(r.scaled_jacobian.histogram.counts.back(), 12u);  // all in [0.9, 1]
  EXPECT_DOUBLE_EQ(r.angles_in_45_135, 1.0);
  EXPECT_EQ(r.area.histogram.counts.at(4), 12u);  // [1, 1.5) × mean area
  EXPECT_EQ(r.area.histogram.edges.at(4), 1.0);
}

TEST(MeshQuality, IrregularFractionKnown) {
  const QualityReport r = mesh_quality(triangle_like());
  EXPECT_EQ(r.interior_nodes, 1u);
  EXPECT_EQ(r.irregular_nodes, 1u);
  EXPECT_EQ(r.irregular_fraction, 1.0);
  EXPECT_EQ(r.valence_histogram.at(3), 1u);

  // A 3×2 grid has 2 interior nodes, both regular; a single quad has none.
  EXPECT_EQ(mesh_quality(grid(3, 2, 3, 2)).irregular_fraction, 0.0);
  EXPECT_EQ(mesh_quality(grid(1, 1, 1, 1)).interior_nodes, 0u);
}

TEST(MeshQuality, ClockwiseMeshIsReadReversed) {
  QuadMesh m = grid(2, 2, 2, 2);
  for (auto& q : m.quads) std::reverse(q.begin(), q.end());
  const QualityReport r = mesh_quality(m);
  EXPECT_DOUBLE_EQ(r.scaled_jacobian.min, 1.0);
  EXPECT_EQ(r.inverted, 0u);
  // One flipped quad in a CCW mesh is inverted.
  QuadMesh f = grid(2, 2, 2, 2);
  std::reverse(f.quads[0].begin(), f.quads[0].end());
  const QualityReport rf = mesh_quality(f);
  EXPECT_EQ(rf.inverted, 1u);
  EXPECT_EQ(rf.invalid, 1u);
  EXPECT_LT(rf.scaled_jacobian.min, 0.0);
}

TEST(MeshQuality, EmptyMeshAndBadIndex) {
  const QualityReport r = mesh_quality(QuadMesh{});
  EXPECT_EQ(r.quads, 0u);
  EXPECT_TRUE(std::isnan(r.scaled_jacobian.min));
  QuadMesh bad = grid(1, 1, 1, 1);
  bad.quads[0][2] = 99;
  EXPECT_THROW((void)mesh_quality(bad), std::out_of_range);
}

// ---- agreement with meshcheck ------------------------------------------------------------

struct Meshcheck {
  int status = -1;
  nlohmann::json report;
};

Meshcheck run_meshcheck(const fs::path& msh, const fs::path& poly) {
  Meshcheck r;
  r.status = quadra::test::run_meshcheck(msh, poly, &r.report);
  return r;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("quadra_quality_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void expect_matches_meshcheck(const QuadMesh& m, const std::vector<std::vector<Point2>>& poly,
                              const std::string& name, int expected_status = 0) {
  SCOPED_TRACE(name);
  const fs::path dir = temp_dir(name);
  write_msh(dir / "mesh.msh", m);
  quadra::test::write_poly_txt(dir / "poly.poly.txt", poly);
  const Meshcheck mc = run_meshcheck(dir / "mesh.msh", dir / "poly.poly.txt");
  ASSERT_EQ(mc.status, expected_status) << mc.report.dump(1);
  const nlohmann::json& j = mc.report;
  const QualityReport r = mesh_quality(m);
  EXPECT_EQ(j["quads"].get<std::size_t>(), r.quads);
  EXPECT_NEAR(j["sj_min"].get<double>(), r.scaled_jacobian.min, 1e-9);
  EXPECT_NEAR(j["sj_mean"].get<double>(), r.scaled_jacobian.mean, 1e-9);
  EXPECT_NEAR(j["sj_p01"].get<double>(), r.scaled_jacobian.p01, 1e-9);
  EXPECT_EQ(j["sj_below_0_3"].get<std::size_t>(), r.sj_below_0_3);
  EXPECT_NEAR(j["angle_min"].get<double>(), r.min_angle.min, 1e-9);
  EXPECT_NEAR(j["angle_max"].get<double>(), r.max_angle.max, 1e-9);
  EXPECT_NEAR(j["angles_in_45_135"].get<double>(), r.angles_in_45_135, 1e-9);
  EXPECT_NEAR(j["eta_min"].get<double>(), r.eta.min, 1e-9);
  EXPECT_NEAR(j["eta_mean"].get<double>(), r.eta.mean, 1e-9);
  EXPECT_NEAR(j["edge_ratio_mean"].get<double>(), r.edge_ratio.mean, 1e-9);
  EXPECT_NEAR(j["edge_ratio_max"].get<double>(), r.edge_ratio.max, 1e-9);
  EXPECT_EQ(j["interior_nodes"].get<std::size_t>(), r.interior_nodes);
  EXPECT_NEAR(j["irregular_fraction"].get<double>(), r.irregular_fraction, 1e-12);
  EXPECT_EQ(j["nonconvex"].get<std::size_t>(), r.invalid);
  EXPECT_EQ(j["inverted"].get<std::size_t>(), r.inverted);
  for (const auto& [k, c] : r.valence_histogram)
    if (k >= 2 && k <= 8)
      EXPECT_EQ(j["valence_histogram"][std::to_string(k)].get<std::size_t>(), c);
  fs::remove_all(dir);
}

std::vector<std::vector<Point2>> rect(double w, double h) {
  return {{{0, 0}, {w, 0}, {w, h}, {0, h}}};
}

TEST(MeshQuality, AgreesWithMeshcheck) {
  expect_matches_meshcheck(grid(5, 4, 5, 4), rect(5, 4), "grid");
  expect_matches_meshcheck(grid(9, 7, 3, 2, 0.3, 7), rect(3, 2), "jittered");
  expect_matches_meshcheck(grid(20, 3, 7, 1, 0.25, 3), rect(7, 1), "stretched");
  expect_matches_meshcheck(triangle_like(), {{{0, 0}, {2, 0}, {1, 2}}}, "triangle_like");
  // A mesh with a non-convex quad: meshcheck says invalid (1), the numbers still agree.
  QuadMesh nc = grid(2, 1, 2, 1);
  nc.nodes.push_back({0.6, 0.4});  // node 6 inside the left cell
  nc.quads[0] = {0, 1, 4, 6};      // reflex at node 6; {0, 6, 4, 3} is convex
  nc.quads.push_back({0, 6, 4, 3});
  expect_matches_meshcheck(nc, rect(2, 1), "non_convex", 1);
}

}  // namespace
}  // namespace quadra::mesh
