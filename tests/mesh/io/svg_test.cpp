// Mesh pictures: SVG (a path per quad, well-formed XML), PNG signature, PDF header.
#include "mesh/io/svg_writer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "geometry/input_error.hpp"

namespace quadra::mesh {
namespace {

namespace fs = std::filesystem;

QuadMesh grid(int nx, int ny) {
  QuadMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes.push_back({2.0 * i / nx + 0.05 * (j % 2), 1.0 * j / ny});
  auto id = [&](int i, int j) { return std::uint32_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  for (int i = 0; i < nx; ++i) m.boundary.push_back({id(i, 0), id(i + 1, 0), 0, 0});
  return m;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / "quadra_svg_test";
  fs::create_directories(d);
  return d;
}

TEST(Picture, SvgHasAPathPerQuadAndIsWellFormed) {
  const QuadMesh m = grid(6, 4);
  for (bool colour : {false, true}) {
    SCOPED_TRACE(colour ? "coloured" : "plain");
    const fs::path file = temp_dir() / (colour ? "c.svg" : "p.svg");
    PictureOptions o;
    o.color_by_quality = colour;
    write_mesh_picture(file, m, o);
    const std::string s = slurp(file);
    ASSERT_FALSE(s.empty());
    EXPECT_NE(s.find("<svg"), std::string::npos);
    EXPECT_GE(count(s, "<path"), m.quads.size() + 2);  // quads + edges + boundary
    // 1000 px on the longer side (x: 2.05 units) plus 2 × 20 px margin (+ legend).
    EXPECT_NE(s.find(colour ? "width=\"1160pt\"" : "width=\"1040pt\""), std::string::npos);
    const std::string cmd =
        std::string(QUADRA_PYTHON3) +
        " -c \"import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])\" '" + file.string() +
        "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
  }
}

TEST(Picture, PngAndPdf) {
  const QuadMesh m = grid(3, 3);
  const fs::path png = temp_dir() / "m.png", pdf = temp_dir() / "m.PDF";
  write_mesh_picture(png, m, {});
  write_mesh_picture(pdf, m, {});
  const std::string p = slurp(png);
  ASSERT_GT(p.size(), 8u);
  EXPECT_EQ(p.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(slurp(pdf).substr(0, 5), "%PDF-");
}

TEST(Picture, FormatByExtension) {
  EXPECT_EQ(picture_format("a.svg"), PictureFormat::kSvg);
  EXPECT_EQ(picture_format("a.Png"), PictureFormat::kPng);
  EXPECT_EQ(picture_format("a.pdf"), PictureFormat::kPdf);
  EXPECT_THROW((void)picture_format("a.jpg"), geometry::InputError);
  EXPECT_THROW(write_mesh_picture(temp_dir() / "x.bmp", grid(1, 1)), geometry::InputError);
  EXPECT_FALSE(fs::exists(temp_dir() / "x.bmp"));
}

TEST(Picture, EmptyMeshStillDraws) {
  std::ostringstream out;
  write_mesh_picture(out, PictureFormat::kSvg, QuadMesh{});
  EXPECT_NE(out.str().find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace quadra::mesh
