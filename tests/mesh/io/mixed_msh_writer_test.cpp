// MSH 4.1 output of mixed meshes: meshcheck reads the quads and triangles back, tags and counts.
#include "mesh/io/mixed_msh_writer.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "geometry/input_error.hpp"
#include "mesh/io/msh_writer.hpp"
#include "mesh/meshcheck_support.hpp"

namespace quadra::mesh {
namespace {

namespace fs = std::filesystem;

// The unit square as one quad on [0, 0.5] × [0, 1] and two triangles on the right half.
MixedMesh square_mixed() {
  MixedMesh m;
  m.nodes = {{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0, 1}};
  m.quads = {{0, 1, 4, 5}};
  m.triangles = {{1, 2, 3}, {1, 3, 4}};
  m.boundary = {{0, 1, 0, 0}, {1, 2, 0, 0}, {2, 3, 0, 1}, {3, 4, 0, 2}, {4, 5, 0, 2}, {5, 0, 0, 3}};
  return m;
}

TEST(MixedMshWriter, MeshcheckReadsQuadsAndTriangles) {
  const fs::path dir = fs::temp_directory_path() / "quadra_mixed_msh_test";
  fs::create_directories(dir);
  const fs::path poly = dir / "square.poly.txt";
  test::write_poly_txt(poly, {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}});
  const fs::path msh = dir / "mixed.msh";
  write_msh(msh, square_mixed());
  nlohmann::json report;
  ASSERT_EQ(test::run_meshcheck(msh, poly, &report, "--allow-triangles"), 0) << report.dump();
  EXPECT_EQ(report["quads"], 1);
  EXPECT_EQ(report["triangles"], 2);
  EXPECT_EQ(report["boundary_edges"], 6);
  // Without --allow-triangles the same file is rejected for its triangles.
  EXPECT_EQ(test::run_meshcheck(msh, poly, &report), 1);
}

TEST(MixedMshWriter, LayoutHasOneBlockPerCurveThenQuadsThenTriangles) {
  std::ostringstream out;
  write_msh(out, square_mixed());
  const std::string s = out.str();
  EXPECT_NE(s.find("1 2 \"edge_0\"\n"), std::string::npos);
  EXPECT_NE(s.find("$Elements\n6 9 1 9\n"), std::string::npos) << s;  // 4 curves + 2 blocks
  const auto quads = s.find("\n2 1 3 1\n"), tris = s.find("\n2 1 2 2\n");
  ASSERT_NE(quads, std::string::npos);
  ASSERT_NE(tris, std::string::npos);
  EXPECT_LT(quads, tris);
  EXPECT_NE(s.find("\n9 2 4 5\n"), std::string::npos) << "last triangle, 1-based nodes";
}

TEST(MixedMshWriter, QuadOnlyMeshGivesTheBytesOfTheQuadWriter) {
  // A 3 × 2 grid with a hole-tagged and an untagged segment among its boundary segments.
  QuadMesh q;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) q.nodes.push_back({0.1 * i, 1.0 / 3.0 * j});
  for (std::uint32_t j = 0; j < 2; ++j)
    for (std::uint32_t i = 0; i < 3; ++i)
      q.quads.push_back({4 * j + i, 4 * j + i + 1, 4 * j + i + 5, 4 * j + i + 4});
  q.boundary = {
      {0, 1, 0, 0},   {1, 2, 0, 0},  {2, 3, 0, 1}, {3, 7, 1, 2}, {7, 11, 0, kUntaggedEdge},
      {11, 10, 0, 3}, {10, 9, 0, 3}, {9, 8, 0, 3}, {8, 4, 0, 4}, {4, 0, 0, 4}};
  for (const QuadMesh& mesh : {q, QuadMesh{}}) {
    std::ostringstream quad_writer, mixed_writer;
    write_msh(quad_writer, mesh);
    write_msh(mixed_writer, MixedMesh{mesh.nodes, mesh.quads, {}, mesh.boundary});
    EXPECT_EQ(quad_writer.str(), mixed_writer.str());
  }
}

TEST(MixedMshWriter, UnwritablePathIsAnInputErrorAndWritesNothing) {
  const fs::path bad = fs::temp_directory_path() / "quadra_no_such_dir" / "x.msh";
  EXPECT_THROW(write_msh(bad, square_mixed()), geometry::InputError);
  EXPECT_FALSE(fs::exists(bad));
}

}  // namespace
}  // namespace quadra::mesh
