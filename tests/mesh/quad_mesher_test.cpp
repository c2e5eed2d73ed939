// The direct mesher's guarantees on every bundled polygon: only strictly convex quads,
// conforming, covering exactly, input vertices kept, deterministic — checked here and by
// the independent checker meshcheck.py.
#include "mesh/quad_mesher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "geometry/input_error.hpp"
#include "geometry/polygon_io.hpp"
#include "geometry/predicates.hpp"
#include "geometry/validate.hpp"
#include "mesh/io/msh_writer.hpp"
#include "mesh/meshcheck_support.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

const char* kPolygons[] = {"square", "lshape",  "floorplan",   "ngon11",         "star5",
                           "comb10", "spiral",  "randstar200", "randsimple1000", "degenerate",
                           "norway", "britain", "iceland"};

std::string data_path(const std::string& name) {
  return std::string(QUADRA_TEST_DATA_DIR) + "/" + name + ".poly.txt";
}

geometry::Polygon load(const std::string& name) {
  return geometry::validate(geometry::read_polygon(data_path(name))).polygon;
}

double polygon_area(const geometry::Polygon& p) {
  auto ring = [](const geometry::Ring& r) {
    double s = 0.0;
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      const auto& a = r.points[i];
      const auto& b = r.points[(i + 1) % r.points.size()];
      s += a.x * b.y - b.x * a.y;
    }
    return 0.5 * s;
  };
  double s = ring(p.outer);
  for (const auto& h : p.holes) s += ring(h);
  return s;
}

/// Every quad strictly convex by exact orientation; areas add up to the polygon's.
void expect_valid(const QuadMesh& m, const geometry::Polygon& p, const std::string& what) {
  double area = 0.0;
  std::size_t bad = 0;
  for (const auto& q : m.quads) {
    for (int c = 0; c < 4; ++c)
      if (geometry::orientation(m.nodes[q[c]], m.nodes[q[(c + 1) % 4]], m.nodes[q[(c + 2) % 4]]) <=
          0)
        ++bad;
    for (int c = 0; c < 4; ++c) {
      const auto& a = m.nodes[q[c]];
      const auto& b = m.nodes[q[(c + 1) % 4]];
      area += 0.5 * (a.x * b.y - b.x * a.y);
    }
  }
  EXPECT_EQ(bad, 0u) << what;
  EXPECT_NEAR(area, polygon_area(p), 1e-9 * std::abs(polygon_area(p))) << what;
}

using test::run_meshcheck;

class MesherOnPolygon : public ::testing::TestWithParam<std::tuple<const char*, int>> {};

TEST_P(MesherOnPolygon, AllQuadValidAndPassesMeshcheck) {
  const auto [name, target] = GetParam();
  const geometry::Polygon p = load(name);
  MeshOptions opt;
  opt.size = std::sqrt(polygon_area(p) / target);
  const MeshResult r = mesh_polygon(p, opt);
  ASSERT_FALSE(r.mesh.quads.empty());
  expect_valid(r.mesh, p, name);
  // Every input vertex is a node.
  const auto tmp = std::filesystem::temp_directory_path() /
                   ("quadra_mesher_" + std::string(name) + "_" + std::to_string(target) + ".msh");
  write_msh(tmp, r.mesh);
  nlohmann::json report;
  char size[32];
  std::snprintf(size, sizeof size, "--size %.17g", opt.size);
  EXPECT_EQ(run_meshcheck(tmp, data_path(name), &report, size), 0) << "see " << tmp << ".log";
  // The element size is honoured: median edge length within [0.8 a, 1.25 a] at 1e4 quads (the
  // issue's sizes). At coarse sizes the coastlines' own edges, much shorter than a, dominate,
  // and the chords from their dense runs are graded down to that spacing (norway at 3000 quads:
  // 0.71 a, 0.83 a without the grading), so there only from 0.6 a; below 3000 not at all.
  if (target >= 3000) {
    const double median = report.value("edge_over_size_median", 0.0);
    EXPECT_GE(median, target >= 10000 ? 0.8 : 0.6) << name;
    EXPECT_LE(median, 1.25) << name;
  }
  const QualityReport q = mesh_quality(r.mesh);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_GT(q.scaled_jacobian.min, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Bundled, MesherOnPolygon,
                         ::testing::Combine(::testing::ValuesIn(kPolygons),
                                            ::testing::Values(300, 3000, 10000)));

TEST(Mesher, PolygonWithHolesAtSeveralSizes) {
  const std::string poly = std::string(QUADRA_TEST_SOURCE_DIR) + "/data/good/two_holes.poly.txt";
  const geometry::Polygon p = geometry::validate(geometry::read_polygon(poly)).polygon;
  ASSERT_EQ(p.holes.size(), 2u);
  for (double a : {0.5, 0.3, 0.1, 0.05}) {
    MeshOptions opt;
    opt.size = a;
    const MeshResult r = mesh_polygon(p, opt);
    expect_valid(r.mesh, p, "two_holes a=" + std::to_string(a));
    const auto tmp = std::filesystem::temp_directory_path() /
                     ("quadra_mesher_two_holes_" + std::to_string(a) + ".msh");
    write_msh(tmp, r.mesh);
    EXPECT_EQ(run_meshcheck(tmp, poly), 0) << "see " << tmp << ".log";
    // Boundary segments of both holes are tagged with their ring.
    std::size_t on_holes = 0;
    for (const auto& s : r.mesh.boundary) on_holes += s.ring > 0;
    EXPECT_GT(on_holes, 0u);
  }
}

TEST(Mesher, Deterministic) {
  const geometry::Polygon p = load("star5");
  MeshOptions opt;
  opt.size = 0.03;
  const QuadMesh a = mesh_polygon(p, opt).mesh, b = mesh_polygon(p, opt).mesh;
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  ASSERT_EQ(a.quads, b.quads);
  for (std::size_t i = 0; i < a.nodes.size(); ++i) EXPECT_EQ(a.nodes[i], b.nodes[i]);
}

TEST(Mesher, RefusesBadSizes) {
  const geometry::Polygon p = load("square");
  MeshOptions opt;
  for (double a : {0.0, -1.0, std::nan(""), HUGE_VAL, 5.0}) {
    opt.size = a;
    EXPECT_THROW(mesh_polygon(p, opt), geometry::InputError) << a;
  }
  opt.size = 1e-4;
  opt.max_elements = 1000;
  try {
    mesh_polygon(p, opt);
    FAIL() << "expected a refusal";
  } catch (const geometry::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("100000000 quads"), std::string::npos) << e.what();
  }
}

TEST(Mesher, SquareGivesAPerfectGrid) {
  const geometry::Polygon p = load("square");
  MeshOptions opt;
  opt.size = 0.1;
  const QuadMesh m = mesh_polygon(p, opt).mesh;
  EXPECT_EQ(m.quads.size(), 100u);
  const QualityReport q = mesh_quality(m);
  EXPECT_NEAR(q.scaled_jacobian.min, 1.0, 1e-12);
  EXPECT_EQ(q.irregular_nodes, 0u);
}

}  // namespace
}  // namespace quadra::mesh
