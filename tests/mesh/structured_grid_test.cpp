// Structured grid through the DCEL ops, end to end: invariants, export, MSH, meshcheck.
#include "mesh/structured_grid.hpp"
#include "mesh/meshcheck_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "mesh/io/msh_reader.hpp"
#include "mesh/io/msh_writer.hpp"
#include "mesh/quality.hpp"
#include "mesh/to_quad_mesh.hpp"

namespace quadra::mesh {
namespace {

namespace fs = std::filesystem;
using geometry::Point2;

struct Case {
  Point2 lo, hi;
  std::uint32_t nx, ny;
};

const Case kCases[] = {
    {{0, 0}, {1, 1}, 1, 1},    {{0, 0}, {1, 1}, 2, 2},          {{0, 0}, {7, 1}, 7, 1},
    {{-1, 2}, {3, 2.5}, 5, 3}, {{0.1, 0.2}, {1.3, 0.9}, 12, 9}, {{0, 0}, {1, 10}, 1, 6},
};

TEST(StructuredGrid, CountsInvariantsAndTags) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(std::to_string(c.nx) + "x" + std::to_string(c.ny));
    const Dcel d = structured_grid(c.lo, c.hi, c.nx, c.ny);
    EXPECT_EQ(d.check_invariants(), "");
    EXPECT_EQ(d.num_nodes(), (c.nx + 1) * (c.ny + 1));
    EXPECT_EQ(d.num_faces(), c.nx * c.ny);
    EXPECT_EQ(d.num_edges(), c.nx * (c.ny + 1) + c.ny * (c.nx + 1));
    const QuadMesh m = to_quad_mesh(d, nullptr);
    ASSERT_EQ(m.quads.size(), std::size_t(c.nx) * c.ny);
    ASSERT_EQ(m.boundary.size(), 2u * (c.nx + c.ny));
    // Tags: the side each segment lies on.
    std::array<int, 4> per_side{};
    for (const BoundarySegment& s : m.boundary) {
      const Point2 a = m.nodes[s.a], b = m.nodes[s.b];
      ASSERT_LT(s.edge, 4u);
      ++per_side[s.edge];
      EXPECT_EQ(s.ring, 0u);
      switch (s.edge) {
        case 0:
          EXPECT_TRUE(a.y == c.lo.y && b.y == c.lo.y && b.x > a.x);
          break;
        case 1:
          EXPECT_TRUE(a.x == c.hi.x && b.x == c.hi.x && b.y > a.y);
          break;
        case 2:
          EXPECT_TRUE(a.y == c.hi.y && b.y == c.hi.y && b.x < a.x);
          break;
        case 3:
          EXPECT_TRUE(a.x == c.lo.x && b.x == c.lo.x && b.y < a.y);
          break;
      }
    }
    EXPECT_EQ(per_side[0], int(c.nx));
    EXPECT_EQ(per_side[1], int(c.ny));
    EXPECT_EQ(per_side[2], int(c.nx));
    EXPECT_EQ(per_side[3], int(c.ny));
    // Every node at its grid position: the set of x and y values is the grid's.
    std::set<double> xs, ys;
    for (const Point2& p : m.nodes) {
      xs.insert(p.x);
      ys.insert(p.y);
    }
    EXPECT_EQ(xs.size(), c.nx + 1);
    EXPECT_EQ(ys.size(), c.ny + 1);
    EXPECT_EQ(*xs.begin(), c.lo.x);
    EXPECT_EQ(*xs.rbegin(), c.hi.x);
    EXPECT_EQ(*ys.begin(), c.lo.y);
    EXPECT_EQ(*ys.rbegin(), c.hi.y);
    const QualityReport r = mesh_quality(m);
    EXPECT_NEAR(r.scaled_jacobian.min, 1.0, 1e-12);
    EXPECT_EQ(r.invalid, 0u);
    EXPECT_EQ(r.irregular_nodes, 0u);
    EXPECT_EQ(r.interior_nodes, std::size_t(c.nx - 1) * (c.ny - 1));
  }
}

TEST(StructuredGrid, RejectsBadInput) {
  EXPECT_THROW((void)structured_grid({0, 0}, {1, 1}, 0, 3), std::invalid_argument);
  EXPECT_THROW((void)structured_grid({0, 0}, {1, 1}, 3, 0), std::invalid_argument);
  EXPECT_THROW((void)structured_grid({0, 0}, {0, 1}, 3, 3), std::invalid_argument);
  EXPECT_THROW((void)structured_grid({0, 0}, {1, -1}, 3, 3), std::invalid_argument);
}

TEST(StructuredGrid, EndToEndMshPassesMeshcheck) {
  const Case c{{-0.5, 0.25}, {2.75, 1.5}, 13, 5};
  Dcel d = structured_grid(c.lo, c.hi, c.nx, c.ny);
  ASSERT_EQ(d.check_invariants(), "");
  const QuadMesh m = to_quad_mesh(d);
  const fs::path dir = fs::temp_directory_path() / "quadra_structured_grid_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_msh(dir / "grid.msh", m);
  {
    std::ofstream poly(dir / "rect.poly.txt");
    poly.precision(17);
    poly << "# the rectangle\n"
         << c.lo.x << " " << c.lo.y << "\n"
         << c.hi.x << " " << c.lo.y << "\n"
         << c.hi.x << " " << c.hi.y << "\n"
         << c.lo.x << " " << c.hi.y << "\n";
  }
  nlohmann::json j;
  ASSERT_EQ(quadra::test::run_meshcheck(dir / "grid.msh", dir / "rect.poly.txt", &j), 0)
      << j.dump(1);
  const QualityReport r = mesh_quality(m);
  EXPECT_EQ(j["quads"].get<std::size_t>(), 65u);
  EXPECT_NEAR(j["sj_min"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["sj_min"].get<double>(), r.scaled_jacobian.min, 1e-9);
  EXPECT_NEAR(j["sj_mean"].get<double>(), r.scaled_jacobian.mean, 1e-9);
  EXPECT_NEAR(j["sj_p01"].get<double>(), r.scaled_jacobian.p01, 1e-9);
  EXPECT_NEAR(j["eta_min"].get<double>(), r.eta.min, 1e-9);
  EXPECT_NEAR(j["edge_ratio_max"].get<double>(), r.edge_ratio.max, 1e-9);
  EXPECT_NEAR(j["irregular_fraction"].get<double>(), r.irregular_fraction, 1e-12);
  EXPECT_EQ(j["interior_nodes"].get<std::size_t>(), r.interior_nodes);
  // And back: the file reads as the same mesh with the side tags.
  const MshContents back = read_msh(dir / "grid.msh");
  EXPECT_EQ(back.mesh.quads, m.quads);
  EXPECT_EQ(back.mesh.nodes, m.nodes);
  EXPECT_EQ(back.mesh.boundary.size(), m.boundary.size());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadra::mesh
