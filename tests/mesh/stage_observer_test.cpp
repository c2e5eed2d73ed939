// The stage observer of mesh_polygon / mesh_polygon_dcel: called once per stage that ran, in
// pipeline order, with a valid DCEL; absent, nothing changes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "geometry/polygon_io.hpp"
#include "geometry/validate.hpp"
#include "mesh/quad_mesher.hpp"

namespace quadra::mesh {
namespace {

geometry::Polygon star5() {
  return geometry::validate(
             geometry::read_polygon(std::string(QUADRA_TEST_DATA_DIR) + "/star5.poly.txt"))
      .polygon;
}

const std::vector<std::string> kStages = {"subdivide_boundary",
                                          "add_boundary_layers",
                                          "decompose_convex",
                                          "split_faces",
                                          "fill_faces",
                                          "rotate_edges",
                                          "smooth"};

TEST(StageObserver, CalledOncePerStageInOrder) {
  MeshOptions options;
  options.size = 0.05;
  std::vector<std::string> seen, started;
  std::vector<std::uint32_t> faces;
  const MeshResult result = mesh_polygon(
      star5(), options, [&](const std::string& stage) { started.push_back(stage); },
      [&](const char* stage, const Dcel& dcel) {
        seen.emplace_back(stage);
        faces.push_back(dcel.num_faces());
        EXPECT_EQ(dcel.check_invariants(), "") << stage;
        // Observed after the stage: its start was announced, the next one's not yet.
        EXPECT_EQ(started.back(), stage);
      });
  EXPECT_EQ(seen, kStages);
  ASSERT_EQ(faces.size(), kStages.size());
  EXPECT_EQ(faces.front(), 1u);                       // the subdivided boundary: one face
  EXPECT_EQ(faces[1], 1u);                            // star5's boundary is not dense: no layer
  EXPECT_EQ(faces.back(), result.mesh.quads.size());  // what smoothing left is what is exported
  // Only the stages are observed, not the export.
  EXPECT_EQ(started.back(), "export");
}

/// The stages observed when meshing star5 at a = 0.05 with rotation and smoothing as given.
std::vector<std::string> stages_seen(bool rotate, bool smooth, bool layers = true) {
  MeshOptions options;
  options.size = 0.05;
  options.layers = layers;
  options.rotate = rotate;
  options.smooth = smooth;
  std::vector<std::string> seen;
  (void)mesh_polygon_dcel(star5(), options, nullptr, {},
                          [&](const char* stage, const Dcel&) { seen.emplace_back(stage); });
  return seen;
}

TEST(StageObserver, NoSmoothStageWhenSmoothingIsOff) {
  EXPECT_EQ(stages_seen(true, false), std::vector<std::string>(kStages.begin(), kStages.end() - 1));
}

TEST(StageObserver, NoRotationStageWhenRotationIsOff) {
  EXPECT_EQ(stages_seen(false, true),
            (std::vector<std::string>{"subdivide_boundary", "add_boundary_layers",
                                      "decompose_convex", "split_faces", "fill_faces", "smooth"}));
}

TEST(StageObserver, NoLayersStageWhenLayersAreOff) {
  EXPECT_EQ(stages_seen(true, true, false),
            (std::vector<std::string>{"subdivide_boundary", "decompose_convex", "split_faces",
                                      "fill_faces", "rotate_edges", "smooth"}));
}

TEST(StageObserver, SameMeshWithAndWithoutObserver) {
  MeshOptions options;
  options.size = 0.04;
  const MeshResult plain = mesh_polygon(star5(), options);
  int calls = 0;
  const MeshResult observed =
      mesh_polygon(star5(), options, {}, [&](const char*, const Dcel&) { ++calls; });
  EXPECT_EQ(calls, int(kStages.size()));
  ASSERT_EQ(plain.mesh.nodes.size(), observed.mesh.nodes.size());
  EXPECT_EQ(plain.mesh.quads, observed.mesh.quads);
  for (std::size_t i = 0; i < plain.mesh.nodes.size(); ++i) {
    EXPECT_EQ(plain.mesh.nodes[i].x, observed.mesh.nodes[i].x);
    EXPECT_EQ(plain.mesh.nodes[i].y, observed.mesh.nodes[i].y);
  }
}

}  // namespace
}  // namespace quadra::mesh
