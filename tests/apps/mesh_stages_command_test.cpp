// `quadra mesh … --stages DIR`: a picture of the DCEL after each stage, PNG or SVG, and its
// refusals (a directory that cannot be made, a baseline method, a format without --stages).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "apps/run_quadra.hpp"

namespace {

using quadra::test::run_quadra;
using quadra::test::slurp;
namespace fs = std::filesystem;

const std::string kStar = QUADRA_TEST_DATA_DIR "/star5.poly.txt";
const std::vector<std::string> kFiles = {"1-subdivide_boundary",
                                         "2-add_boundary_layers",
                                         "3-decompose_convex",
                                         "4-split_faces",
                                         "5-fill_faces",
                                         "6-rotate_edges",
                                         "7-smooth"};

fs::path temp(const std::string& name) {
  return fs::path(::testing::TempDir()) / ("quadra_stages_" + name);
}

TEST(MeshStagesCommand, WritesAPngPicturePerStage) {
  const fs::path dir = temp("png") / "nested";  // made with its parents
  fs::remove_all(temp("png"));
  const std::string out = (temp("png_mesh.msh")).string();
  const auto r =
      run_quadra("mesh '" + kStar + "' -a 0.1 -o '" + out + "' --stages '" + dir.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, kFiles.size());  // nothing else (no temporary file left)
  for (const auto& name : kFiles) {
    const fs::path png = dir / (name + ".png");
    ASSERT_TRUE(fs::exists(png)) << png;
    const std::string bytes = slurp(png.string());
    ASSERT_GT(bytes.size(), 24u) << png;
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
    // IHDR width, big-endian: 760 px on the longer side plus 2 x 20 px margin.
    const auto byte = [&](int i) { return std::uint32_t(static_cast<unsigned char>(bytes[i])); };
    EXPECT_EQ(byte(16) << 24 | byte(17) << 16 | byte(18) << 8 | byte(19), 800u) << png;
    // Counted on stdout, one line per picture.
    EXPECT_NE(r.out.find(png.string() + ": "), std::string::npos) << r.out;
  }
}

TEST(MeshStagesCommand, SvgFormatAndNoSmoothWritesAllButTheLast) {
  const fs::path dir = temp("svg");
  fs::remove_all(dir);
  const std::string out = temp("svg_mesh.msh").string();
  const auto r = run_quadra("mesh '" + kStar + "' -a 0.1 -o '" + out + "' --stages '" +
                            dir.string() + "' --stages-format svg --no-smooth");
  ASSERT_EQ(r.status, 0) << r.err;
  for (std::size_t i = 0; i < kFiles.size(); ++i) {
    const fs::path svg = dir / (kFiles[i] + ".svg");
    EXPECT_EQ(fs::exists(svg), i + 1 < kFiles.size()) << svg;  // no smoothing, no picture of it
    if (fs::exists(svg)) {
      EXPECT_NE(slurp(svg.string()).find("<svg"), std::string::npos);
    }
  }
}

TEST(MeshStagesCommand, DirectoryThatCannotBeMadeIsAClearError) {
  const fs::path file = temp("a_file");
  std::ofstream(file) << "not a directory\n";
  const std::string out = temp("err_mesh.msh").string();
  fs::remove(out);
  for (const fs::path& dir : {file, file / "sub"}) {
    const auto r =
        run_quadra("mesh '" + kStar + "' -a 0.1 -o '" + out + "' --stages '" + dir.string() + "'");
    EXPECT_EQ(r.status, 1) << dir;
    EXPECT_NE(r.err.find("--stages " + dir.string() + ": cannot create the directory"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));  // refused before meshing
  }
}

TEST(MeshStagesCommand, UsageErrors) {
  const std::string out = temp("usage.msh").string();
  const auto baseline = run_quadra("mesh '" + kStar + "' -a 0.1 -o '" + out +
                                   "' --method tri-merge --stages '" + temp("u").string() + "'");
  EXPECT_EQ(baseline.status, 2) << baseline.err;
  EXPECT_NE(baseline.err.find("--stages"), std::string::npos) << baseline.err;
  const auto alone = run_quadra("mesh '" + kStar + "' -a 0.1 -o '" + out + "' --stages-format svg");
  EXPECT_EQ(alone.status, 2) << alone.err;
  const auto bad = run_quadra("mesh '" + kStar + "' -a 0.1 -o '" + out + "' --stages '" +
                              temp("u").string() + "' --stages-format bmp");
  EXPECT_EQ(bad.status, 2) << bad.err;
}

}  // namespace
