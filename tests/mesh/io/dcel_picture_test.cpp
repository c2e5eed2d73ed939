// DCEL pictures: a decodable PNG of the requested size with the faces drawn in their size-class
// colours, well-formed SVG, the counts of what is drawn at every stage of a real run, errors.
#include "mesh/io/dcel_picture.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "geometry/input_error.hpp"
#include "geometry/polygon_io.hpp"
#include "geometry/validate.hpp"
#include "mesh/quad_mesher.hpp"

namespace quadra::mesh {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / "quadra_dcel_picture_test";
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A 2 x 1 rectangle with `per_side` sub-edges on its long sides and one on its short sides;
/// every input edge tagged by its index (as make_boundary_dcel does).
Dcel rectangle(int per_side) {
  std::vector<Point2> ring;
  std::vector<std::uint32_t> tags;
  for (int i = 0; i < per_side; ++i) ring.push_back({2.0 * i / per_side, 0.0}), tags.push_back(0);
  ring.push_back({2.0, 0.0}), tags.push_back(1);
  for (int i = per_side; i > 0; --i) ring.push_back({2.0 * i / per_side, 1.0}), tags.push_back(2);
  ring.push_back({0.0, 1.0}), tags.push_back(3);
  return Dcel::from_rings({ring}, {tags});
}

/// A decoded PNG (ARGB32, premultiplied).
struct Image {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface{
      nullptr, &cairo_surface_destroy};
  int width = 0, height = 0;
  /// The pixel at (x, y) as 0xRRGGBB (opaque pictures only).
  [[nodiscard]] std::uint32_t rgb(int x, int y) const {
    const auto* row = cairo_image_surface_get_data(surface.get()) +
                      std::ptrdiff_t(y) * cairo_image_surface_get_stride(surface.get());
    return reinterpret_cast<const std::uint32_t*>(row)[x] & 0xffffffu;
  }
};

Image decode_png(const fs::path& path) {
  Image im;
  im.surface.reset(cairo_image_surface_create_from_png(path.c_str()));
  EXPECT_EQ(cairo_surface_status(im.surface.get()), CAIRO_STATUS_SUCCESS) << path;
  if (cairo_surface_status(im.surface.get()) != CAIRO_STATUS_SUCCESS) return im;
  cairo_surface_flush(im.surface.get());
  im.width = cairo_image_surface_get_width(im.surface.get());
  im.height = cairo_image_surface_get_height(im.surface.get());
  return im;
}

TEST(DcelPicture, FaceSizeClasses) {
  EXPECT_EQ(face_size_class(4, 0), FaceSizeClass::kQuad);
  for (std::uint32_t n : {6u, 8u, 10u}) EXPECT_EQ(face_size_class(n, 0), FaceSizeClass::kTemplate);
  EXPECT_EQ(face_size_class(12, 0), FaceSizeClass::kLarger);
  EXPECT_EQ(face_size_class(4, 1), FaceSizeClass::kLarger);  // a face with a hole
}

TEST(DcelPicture, PngHasTheRequestedSizeAndDrawsTheFace) {
  const fs::path png = temp_dir() / "rect.png";
  fs::remove(png);
  PictureOptions o;
  o.size_px = 400.0;
  o.margin_px = 20.0;
  write_dcel_picture(png, rectangle(1), "a quad", o);
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const Image im = decode_png(png);
  // 400 px on the longer side (x: 2 units) plus 2 x 20 px margin; y: 200 px, the margins and
  // the title band above.
  EXPECT_EQ(im.width, 440);
  EXPECT_GT(im.height, 240);
  std::size_t ink = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) ink += im.rgb(x, y) != 0xffffffu;
  EXPECT_GT(ink, std::size_t(1000));            // the face, the boundary, the text
  EXPECT_LT(ink, std::size_t(im.width) * 300);  // but not everything
  // The middle of the drawing lies in the face: the quads' light blue (0.86, 0.91, 0.97), to
  // cairo's rounding, not white.
  const int cx = 220, cy = im.height - 20 - 100;
  const std::uint32_t c = im.rgb(cx, cy);
  const double want[3] = {0.86, 0.91, 0.97};
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(double((c >> (16 - 8 * k)) & 0xffu), 255.0 * want[k], 1.5) << std::hex << c;
  EXPECT_EQ(im.rgb(2, 2), 0xffffffu);  // the margin stays background
}

TEST(DcelPicture, FaceColourFollowsItsSizeClass) {
  PictureOptions o;
  o.size_px = 200.0;
  std::vector<std::uint32_t> centre;
  for (int per_side : {1, 3, 6}) {  // 4, 8 and 14 nodes
    const fs::path png = temp_dir() / ("rect" + std::to_string(per_side) + ".png");
    write_dcel_picture(png, rectangle(per_side), "", o);
    const Image im = decode_png(png);
    ASSERT_EQ(im.width, 240);
    centre.push_back(im.rgb(120 + 7, im.height - 20 - 50 + 7));  // off the centre's dot-free
  }
  EXPECT_NE(centre[0], centre[1]);
  EXPECT_NE(centre[1], centre[2]);
  EXPECT_NE(centre[0], centre[2]);
  for (const std::uint32_t c : centre) EXPECT_NE(c, 0xffffffu);
}

TEST(DcelPicture, CountsOfARectangle) {
  const DcelPictureCounts c = dcel_picture_counts(rectangle(3));
  EXPECT_EQ(c.faces, 1u);
  EXPECT_EQ(c.nodes, 8u);
  EXPECT_EQ(c.template_faces, 1u);
  EXPECT_EQ(c.input_vertices, 4u);  // the tag changes at the four corners
  EXPECT_EQ(c.boundary_nodes, 4u);  // two sub-nodes on each long side
  EXPECT_EQ(c.interior_nodes, 0u);
}

TEST(DcelPicture, SvgIsWellFormedWithAPathPerFace) {
  const fs::path svg = temp_dir() / "rect.svg";
  write_dcel_picture(svg, rectangle(2), "stage", {});
  const std::string s = slurp(svg);
  EXPECT_NE(s.find("<svg"), std::string::npos);
  EXPECT_NE(s.find("width=\"1040pt\""), std::string::npos);  // 1000 px + 2 x 20 px margin
  const std::string cmd = std::string(QUADRA_PYTHON3) +
                          " -c \"import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])\" '" +
                          svg.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

TEST(DcelPicture, EveryStageOfARealRunWithAHole) {
  const auto polygon =
      geometry::validate(geometry::read_polygon(std::string(QUADRA_TEST_SOURCE_DIR) +
                                                "/data/good/two_holes.poly.txt"))
          .polygon;
  ASSERT_FALSE(polygon.holes.empty());
  MeshOptions options;
  options.size = 0.1;
  std::vector<DcelPictureCounts> counts;
  std::vector<std::string> names;
  const Dcel done =
      mesh_polygon_dcel(polygon, options, nullptr, {}, [&](const char* stage, const Dcel& dcel) {
        names.emplace_back(stage);
        counts.push_back(dcel_picture_counts(dcel));
        const fs::path png = temp_dir() / (std::string(stage) + ".png");
        write_dcel_picture(png, dcel, stage);
        EXPECT_EQ(decode_png(png).width, 1040) << stage;
      });
  ASSERT_EQ(counts.size(), 7u);
  std::size_t vertices = polygon.outer.points.size();
  for (const auto& h : polygon.holes) vertices += h.points.size();
  // Stage 1: one face (holes as inner cycles), every input vertex found, no interior node.
  EXPECT_EQ(counts[0].faces, 1u);
  EXPECT_EQ(counts[0].larger_faces, 1u);
  EXPECT_EQ(counts[0].input_vertices, vertices);
  EXPECT_EQ(counts[0].interior_nodes, 0u);
  // Input vertices stay; after the fill every face is a quad.
  for (const auto& c : counts) EXPECT_EQ(c.input_vertices, vertices);
  // Stage 2: no hole of two_holes is dense at a = 0.1, so no layer: the same single face.
  EXPECT_EQ(names[1], "add_boundary_layers");
  EXPECT_EQ(counts[1].faces, 1u);
  for (std::size_t s = 4; s < 7; ++s) {
    EXPECT_EQ(counts[s].quad_faces, counts[s].faces) << names[s];
    EXPECT_GT(counts[s].interior_nodes, 0u) << names[s];
  }
  EXPECT_GE(counts[2].faces, 2u);  // the holes are bridged, reflex corners resolved
  EXPECT_GE(counts[3].faces, counts[2].faces);
  EXPECT_EQ(counts[5].faces, counts[4].faces);  // rotations keep the quad count
  EXPECT_EQ(counts[6].faces, done.num_faces());
}

TEST(DcelPicture, UnknownExtensionAndUnwritablePathAreInputErrors) {
  EXPECT_THROW(write_dcel_picture(temp_dir() / "x.bmp", rectangle(1), ""), geometry::InputError);
  EXPECT_THROW(write_dcel_picture(temp_dir() / "no_such_dir" / "x.png", rectangle(1), ""),
               geometry::InputError);
}

}  // namespace
}  // namespace quadra::mesh
