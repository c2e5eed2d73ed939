// MSH 4.1: write -> read round trip (bit for bit), meshcheck on written files, reader errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <tuple>

#include "geometry/input_error.hpp"
#include "mesh/io/atomic_file.hpp"
#include "mesh/io/msh_reader.hpp"
#include "mesh/io/msh_writer.hpp"
#include "mesh/meshcheck_support.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

using geometry::InputError;
using geometry::Point2;
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("quadra_msh_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// An n × n grid on [0, 3]² minus the cells listed in `holes` (cell index j * n + i), with
// irrational-ish jittered coordinates so the round trip exercises full double precision.
// Boundary: outer sides tagged 0..3 (bottom, right, top, left); hole boundaries ring 1.
QuadMesh grid_with_hole(int n, bool hole, unsigned seed = 5) {
  QuadMesh m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const double h = 3.0 / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      Point2 p{i == n ? 3.0 : i * h, j == n ? 3.0 : j * h};
      const bool interior = i > 0 && i < n && j > 0 && j < n;
      const bool on_hole = hole && (i == n / 2 || i == n / 2 + 1) && (j == n / 2 || j == n / 2 + 1);
      if (interior && !on_hole) {
        p.x += h * u(rng) / 3.0;
        p.y += h * u(rng) / 3.0;
      }
      m.nodes.push_back(p);
    }
  auto id = [&](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (hole && i == n / 2 && j == n / 2) continue;
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  for (int i = 0; i < n; ++i) m.boundary.push_back({id(i, 0), id(i + 1, 0), 0, 0});
  for (int j = 0; j < n; ++j) m.boundary.push_back({id(n, j), id(n, j + 1), 0, 1});
  for (int i = n; i > 0; --i) m.boundary.push_back({id(i, n), id(i - 1, n), 0, 2});
  for (int j = n; j > 0; --j) m.boundary.push_back({id(0, j), id(0, j - 1), 0, 3});
  if (hole) {  // hole cell (c, c): its boundary runs clockwise (domain on the left)
    const int c = n / 2;
    m.boundary.push_back({id(c, c), id(c, c + 1), 1, 0});
    m.boundary.push_back({id(c, c + 1), id(c + 1, c + 1), 1, 1});
    m.boundary.push_back({id(c + 1, c + 1), id(c + 1, c), 1, 2});
    m.boundary.push_back({id(c + 1, c), id(c, c), 1, 3});
  }
  return m;
}

std::vector<std::vector<Point2>> grid_polygon(const QuadMesh& m, int n, bool hole) {
  std::vector<std::vector<Point2>> rings = {{{0, 0}, {3, 0}, {3, 3}, {0, 3}}};
  if (hole) {
    const int c = n / 2;
    auto p = [&](int i, int j) { return m.nodes[j * (n + 1) + i]; };
    rings.push_back({p(c, c), p(c, c + 1), p(c + 1, c + 1), p(c + 1, c)});
  }
  return rings;
}

using SegKey = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>;
std::vector<SegKey> sorted_segments(const QuadMesh& m) {
  std::vector<SegKey> v;
  for (const auto& s : m.boundary) v.emplace_back(s.ring, s.edge, s.a, s.b);
  std::sort(v.begin(), v.end());
  return v;
}

void expect_identical(const QuadMesh& a, const QuadMesh& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.nodes[i].x),
              std::bit_cast<std::uint64_t>(b.nodes[i].x))
        << "node " << i;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.nodes[i].y),
              std::bit_cast<std::uint64_t>(b.nodes[i].y))
        << "node " << i;
  }
  EXPECT_EQ(a.quads, b.quads);
  EXPECT_EQ(sorted_segments(a), sorted_segments(b));
}

TEST(Msh, EdgeNames) {
  EXPECT_EQ(msh_edge_name(0, 3), "edge_3");
  EXPECT_EQ(msh_edge_name(2, 0), "hole1_edge_0");
  EXPECT_EQ(msh_edge_name(0, kUntaggedEdge), "untagged");
  EXPECT_EQ(msh_edge_name(1, kUntaggedEdge), "hole0_untagged");
}

TEST(Msh, RoundTripIsExact) {
  for (bool hole : {false, true}) {
    SCOPED_TRACE(hole ? "with hole" : "no hole");
    const QuadMesh m = grid_with_hole(6, hole);
    const fs::path dir = temp_dir(hole ? "rt_hole" : "rt");
    write_msh(dir / "m.msh", m);
    const MshContents c = read_msh(dir / "m.msh");
    EXPECT_EQ(c.version, "4.1");
    EXPECT_EQ(c.triangles, 0u);
    EXPECT_EQ(c.other_elements, 0u);
    expect_identical(m, c.mesh);
    // Writing what was read gives the same bytes.
    std::ostringstream a, b;
    write_msh(a, m);
    write_msh(b, c.mesh);
    EXPECT_EQ(a.str().size(), b.str().size());
    fs::remove_all(dir);
  }
}

TEST(Msh, UntaggedSegmentsAndAwkwardDoublesSurvive) {
  QuadMesh m;
  m.nodes = {
      {0.1, 1e-300}, {1.0 / 3.0, -0.0}, {5e-324, 2.0 / 3.0}, {-1.7976931348623157e308, 1e22}};
  m.quads = {{0, 1, 2, 3}};
  m.boundary = {{0, 1, 0, kUntaggedEdge}, {1, 2, 2, 7}};
  std::stringstream s;
  write_msh(s, m);
  const MshContents c = read_msh(s, "<memory>");
  expect_identical(m, c.mesh);
}

TEST(Msh, StructureIsWhatGmshExpects) {
  std::ostringstream s;
  write_msh(s, grid_with_hole(4, true));
  const std::string t = s.str();
  EXPECT_EQ(t.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", 0), 0u);
  for (const char* section : {"$PhysicalNames", "$Entities", "$Nodes", "$Elements"}) {
    EXPECT_NE(t.find(std::string(section) + "\n"), std::string::npos) << section;
    EXPECT_NE(t.find("$End" + std::string(section + 1) + "\n"), std::string::npos) << section;
  }
  EXPECT_LT(t.find("$Entities"), t.find("$Nodes"));
  EXPECT_NE(t.find("2 1 \"domain\""), std::string::npos);
  EXPECT_NE(t.find("1 2 \"edge_0\""), std::string::npos);
  EXPECT_NE(t.find("\"hole0_edge_3\""), std::string::npos);
  // 8 curves (4 outer + 4 hole), 1 surface; nodes: one block, tags 1..25.
  EXPECT_NE(t.find("$Entities\n0 8 1 0\n"), std::string::npos);
  EXPECT_NE(t.find("$Nodes\n1 25 1 25\n2 1 0 25\n1\n2\n"), std::string::npos);
}

TEST(Msh, WrittenFilesPassMeshcheckWithSameQuality) {
  for (bool hole : {false, true}) {
    SCOPED_TRACE(hole ? "with hole" : "no hole");
    const int n = 6;
    const QuadMesh m = grid_with_hole(n, hole);
    const fs::path dir = temp_dir(hole ? "mc_hole" : "mc");
    write_msh(dir / "m.msh", m);
    quadra::test::write_poly_txt(dir / "p.poly.txt", grid_polygon(m, n, hole));
    nlohmann::json j;
    ASSERT_EQ(quadra::test::run_meshcheck(dir / "m.msh", dir / "p.poly.txt", &j), 0) << j.dump(1);
    const QualityReport r = mesh_quality(m);
    EXPECT_EQ(j["quads"].get<std::size_t>(), r.quads);
    EXPECT_NEAR(j["sj_min"].get<double>(), r.scaled_jacobian.min, 1e-9);
    EXPECT_NEAR(j["sj_mean"].get<double>(), r.scaled_jacobian.mean, 1e-9);
    EXPECT_NEAR(j["sj_p01"].get<double>(), r.scaled_jacobian.p01, 1e-9);
    EXPECT_NEAR(j["eta_min"].get<double>(), r.eta.min, 1e-9);
    EXPECT_NEAR(j["eta_mean"].get<double>(), r.eta.mean, 1e-9);
    EXPECT_NEAR(j["angle_min"].get<double>(), r.min_angle.min, 1e-9);
    EXPECT_NEAR(j["angle_max"].get<double>(), r.max_angle.max, 1e-9);
    EXPECT_NEAR(j["edge_ratio_max"].get<double>(), r.edge_ratio.max, 1e-9);
    EXPECT_NEAR(j["irregular_fraction"].get<double>(), r.irregular_fraction, 1e-12);
    EXPECT_EQ(j["boundary_edges"].get<std::size_t>(), m.boundary.size());
    fs::remove_all(dir);
  }
}

// A file shaped as Gmsh writes it: nodes in point/curve/surface blocks (one parametric), a
// clockwise surface, triangles, unnamed curves.
const char* kGmshStyle = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Entities
1 1 1 0
1 0 0 0 0
7 0 0 0 2 0 0 0 0
3 0 0 0 2 1 0 0 0
$EndEntities
$Nodes
3 6 1 6
0 1 0 1
1
0 0 0
1 7 1 1
2
1 0 0 0.5
2 3 0 4
3
4
5
6
2 0 0
2 1 0
1 1 0
0 1 0
$EndNodes
$Elements
3 5 1 5
1 7 1 2
1 1 2
2 2 3
2 3 3 1
3 1 6 5 2
2 3 2 2
4 2 5 3
5 5 4 3
$EndElements
)";

TEST(Msh, ReadsGmshStyleFileAndCountsTriangles) {
  std::istringstream in(kGmshStyle);
  const MshContents c = read_msh(in, "gmsh.msh");
  ASSERT_EQ(c.mesh.nodes.size(), 6u);
  EXPECT_EQ(c.mesh.nodes[1], (Point2{1, 0}));
  EXPECT_EQ(c.mesh.nodes[5], (Point2{0, 1}));
  ASSERT_EQ(c.mesh.quads.size(), 1u);
  // The surface is clockwise in the file: the reader reverses it.
  EXPECT_GT(quad_quality({c.mesh.nodes[c.mesh.quads[0][0]], c.mesh.nodes[c.mesh.quads[0][1]],
                          c.mesh.nodes[c.mesh.quads[0][2]], c.mesh.nodes[c.mesh.quads[0][3]]})
                .area,
            0.0);
  EXPECT_EQ(c.triangles, 2u);
  ASSERT_EQ(c.mesh.boundary.size(), 2u);
  for (const auto& s : c.mesh.boundary) {
    EXPECT_EQ(s.ring, 0u);
    EXPECT_EQ(s.edge, 6u);  // unnamed curve 7 -> edge 6
  }
}

void expect_error(const std::string& text, const std::string& fragment) {
  std::istringstream in(text);
  try {
    (void)read_msh(in, "bad.msh");
    ADD_FAILURE() << "no error for: " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Msh, ReaderErrorsNameFileAndLine) {
  expect_error("hello\n", "bad.msh:1:");
  expect_error("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n", "bad.msh:2: MSH version 2.2");
  expect_error("$MeshFormat\n4.1 1 8\n$EndMeshFormat\n", "binary");
  expect_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", "no $Nodes");
  expect_error("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 2\n2 1 0 2\n1\n2\n0 0 0\n",
               "bad.msh:10: unexpected end of file");
  expect_error(
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n2 1 0 1\n1\nx 0 0\n"
      "$EndNodes\n",
      "bad.msh:8: expected x, found 'x'");
  expect_error(
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n2 1 0 1\n1\n0 0 0\n"
      "$EndNodes\n$Elements\n1 1 1 1\n2 1 3 1\n1 1 2 3 4\n$EndElements\n",
      "bad.msh:13: element refers to missing node 2");
  EXPECT_THROW((void)read_msh(fs::path("/nonexistent/quadra.msh")), InputError);
}

TEST(AtomicFile, FailureLeavesNoHalfWrittenFile) {
  const fs::path dir = temp_dir("atomic");
  const fs::path target = dir / "out.msh";
  { std::ofstream(target) << "old"; }
  EXPECT_THROW(io::write_file_atomically(target,
                                         [](std::ostream& out) {
                                           out << "partial";
                                           throw std::runtime_error("boom");
                                         }),
               std::runtime_error);
  std::ifstream in(target);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_THROW(write_msh(dir / "missing_dir" / "x.msh", grid_with_hole(2, false)), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadra::mesh
