// `quadra mesh` and `quadra quality` as a user runs them: outputs, stats, refusals, determinism.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/run_quadra.hpp"

namespace {

using quadra::test::run_quadra;
using quadra::test::slurp;
namespace fs = std::filesystem;

const std::string kLshape = QUADRA_TEST_DATA_DIR "/lshape.poly.txt";

std::string temp(const std::string& name) { return ::testing::TempDir() + "quadra_mesh_" + name; }

TEST(MeshCommand, WritesMshWithStats) {
  const std::string out = temp("lshape.msh"), stats = temp("lshape.json");
  fs::remove(out);
  const auto r =
      run_quadra("mesh '" + kLshape + "' -a 0.05 -o '" + out + "' --stats '" + stats + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(stats));
  // The L-shape is two rectangles of 10x20 and 10x10 cells at a = 0.05: a perfect grid.
  EXPECT_EQ(j["quads"], 300);
  EXPECT_EQ(j["triangles"], 0);
  EXPECT_EQ(j["invalid"], 0);
  EXPECT_DOUBLE_EQ(j["sj_min"].get<double>(), 1.0);
  EXPECT_EQ(j["irregular_fraction"].get<double>(), 0.0);
  for (const char* key :
       {"nodes", "sj_mean", "sj_p01", "eta_min", "eta_mean", "angle_min", "angle_max", "seconds"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* stage :
       {"total", "subdivide_boundary", "add_boundary_layers", "decompose_convex", "split_faces",
        "fill_faces", "rotate_edges", "smooth", "export"})
    EXPECT_TRUE(j["seconds"].contains(stage)) << stage;
  // The independent checker agrees.
  const std::string cmd = std::string(QUADRA_PYTHON3) + " " + QUADRA_MESHCHECK + " '" + out +
                          "' '" + kLshape + "' > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

TEST(MeshCommand, NoRotateSkipsTheRotationsStage) {
  // randstar200 at 1e3 quads: the rotations change the mesh there (higher mean SJ with them).
  const std::string poly = QUADRA_TEST_DATA_DIR "/randstar200.poly.txt";
  const std::string with = temp("rot.msh"), without = temp("norot.msh");
  const std::string with_stats = temp("rot.json"), without_stats = temp("norot.json");
  ASSERT_EQ(run_quadra("mesh '" + poly + "' -a 0.02 -o '" + with + "' --stats '" + with_stats + "'")
                .status,
            0);
  const auto r = run_quadra("mesh '" + poly + "' -a 0.02 -o '" + without +
                            "' --no-rotate --stats '" + without_stats + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto a = nlohmann::json::parse(slurp(with_stats)),
             b = nlohmann::json::parse(slurp(without_stats));
  EXPECT_TRUE(a["seconds"].contains("rotate_edges"));
  EXPECT_FALSE(b["seconds"].contains("rotate_edges"));
  EXPECT_EQ(a["quads"], b["quads"]);
  EXPECT_NE(slurp(with), slurp(without));
  EXPECT_GT(a["sj_mean"].get<double>(), b["sj_mean"].get<double>());
  EXPECT_LT(a["irregular_fraction"].get<double>(), b["irregular_fraction"].get<double>());
  // Not an option of the other methods.
  const auto t = run_quadra("mesh '" + poly + "' -a 0.02 -o '" + temp("tm.msh") +
                            "' --method tri-merge --no-rotate");
  EXPECT_NE(t.status, 0);
  EXPECT_NE(t.err.find("--no-rotate"), std::string::npos) << t.err;
}

TEST(MeshCommand, EveryPictureAndVtkFormat) {
  for (const char* ext : {".svg", ".png", ".pdf", ".vtu"}) {
    const std::string out = temp(std::string("pic") + ext);
    fs::remove(out);
    const auto r = run_quadra("mesh '" + kLshape + "' -a 0.1 -o '" + out + "'");
    ASSERT_EQ(r.status, 0) << ext << ": " << r.err;
    EXPECT_GT(fs::file_size(out), 100u) << ext;
  }
  EXPECT_EQ(slurp(temp("pic.png")).substr(1, 3), "PNG");
  EXPECT_NE(slurp(temp("pic.vtu")).find("<UnstructuredGrid>"), std::string::npos);
}

TEST(MeshCommand, SameInputGivesByteIdenticalFile) {
  const std::string a = temp("det_a.msh"), b = temp("det_b.msh");
  const std::string poly = QUADRA_TEST_DATA_DIR "/star5.poly.txt";
  ASSERT_EQ(run_quadra("mesh '" + poly + "' -a 0.02 -o '" + a + "'").status, 0);
  ASSERT_EQ(run_quadra("mesh '" + poly + "' -a 0.02 -o '" + b + "'").status, 0);
  EXPECT_EQ(slurp(a), slurp(b));
}

TEST(MeshCommand, BadSizesAreRefusedWithoutOutput) {
  const std::string out = temp("refused.msh");
  fs::remove(out);
  struct Case {
    std::string size, message;
  };
  for (const Case& c :
       {Case{"0", "must be a positive finite number"},
        Case{"-0.1", "must be a positive finite number"},
        Case{"nan", "must be a positive finite number"}, Case{"7", "larger than the polygon"}}) {
    const auto r = run_quadra("mesh '" + kLshape + "' -a " + c.size + " -o '" + out + "'");
    EXPECT_EQ(r.status, 1) << c.size;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.size << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.size;
  }
  const auto r = run_quadra("mesh '" + kLshape + "' -a 0.001 --max-elements 1000 -o '" + out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("would give about 750000 quads, above the limit of 1000"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(MeshCommand, BadArgumentsAreRefused) {
  const std::string out = temp("bad.xyz");
  auto r = run_quadra("mesh '" + kLshape + "' -a 0.1 -o '" + out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("unknown extension"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run_quadra("mesh '" + kLshape + "' -a 0.1 --weights 1,2,x,4 -o '" + temp("w.msh") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--weights: 'x' is not a finite number >= 0"), std::string::npos) << r.err;
  r = run_quadra("mesh '" + kLshape + "' -a 0.1 --weights 1,2 -o '" + temp("w.msh") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("expected 4 comma-separated numbers"), std::string::npos) << r.err;
  r = run_quadra("mesh '" + kLshape + "' -a 0.1 --smooth-iterations -1 -o '" + temp("w.msh") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--smooth-iterations: must be >= 0, got -1"), std::string::npos) << r.err;
  r = run_quadra("mesh /nonexistent.poly.txt -a 0.1 -o '" + temp("w.msh") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/nonexistent.poly.txt"), std::string::npos) << r.err;
}

TEST(MeshCommand, InvalidPolygonIsRefusedWithItsMessage) {
  const auto r =
      run_quadra("mesh '" QUADRA_TEST_SOURCE_DIR "/data/bad/bowtie.poly.txt' -a 0.1 -o '" +
                 temp("bowtie.msh") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("self-intersection"), std::string::npos) << r.err;
}

TEST(QualityCommand, ReportsTheMeshItRead) {
  const std::string out = temp("q.msh");
  ASSERT_EQ(run_quadra("mesh '" + kLshape + "' -a 0.05 -o '" + out + "'").status, 0);
  const auto r = run_quadra("quality '" + out + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["quads"], 300);
  EXPECT_DOUBLE_EQ(j["sj_min"].get<double>(), 1.0);
  const auto bad = run_quadra("quality /nonexistent.msh");
  EXPECT_EQ(bad.status, 1);
}

TEST(Quadra, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run_quadra("").status, 2);
  EXPECT_EQ(run_quadra("mesh").status, 2);
  EXPECT_EQ(run_quadra("no-such-command").status, 2);
  EXPECT_EQ(run_quadra("--help").status, 0);
}

}  // namespace
