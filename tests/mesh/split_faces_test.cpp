// Stage 3, split_faces: the choice between peel splitters on a four-corner face whose walls
// have different counts (docs/algorithms.md §3, "Long peels").
#include "mesh/split_faces.hpp"

#include <gtest/gtest.h>

#include <string>

#include "geometry/validate.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

/// The part of `degenerate` left of its reflex vertex: a right trapezoid (bottom 0.5, walls 0.5
/// and 0.55, the top rising 0.1 over the width) whose bottom has two flat input vertices, so at
/// a = 0.002346 the bottom gets 215 sub-edges for 212.9 a while both walls are cut at about a.
geometry::Polygon slanted_trapezoid() {
  geometry::RawPolygon raw{"<trapezoid>",
                           {geometry::RawRing{{{0.0, 0.0},
                                               {0.1, 0.0},
                                               {0.13, 0.0},
                                               {0.5, 0.0},
                                               {0.5, 0.55},
                                               {0.0, 0.5}},
                                              {}}}};
  return geometry::validate(raw).polygon;
}

// The peels from the bottom run square to the walls; those from the slanted top run parallel
// to it and shear every quad of their patches by 5.7° (scaled Jacobian 0.995 each). With σ
// taken from the count misfit to a, the bottom peels cost 2.1 more and the top ones won:
// mean 0.9952. A long peel's σ is its length difference to the side it copies: 0.9997.
TEST(SplitFaces, LongPeelsRunSquareToTheWalls) {
  MeshOptions options;
  options.size = 0.0023462732052528315;
  options.threads = 1;
  const MeshResult result = mesh_polygon(slanted_trapezoid(), options);
  const QualityReport q = mesh_quality(result.mesh);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_GT(q.quads, 45000u);
  EXPECT_GE(q.scaled_jacobian.mean, 0.999);
}

// The same choice without smoothing (what the split and the fill place): the sheared patches
// were 0.995 before smoothing too, so the gain is the split's, not the smoother's.
TEST(SplitFaces, LongPeelsRunSquareToTheWallsBeforeSmoothing) {
  MeshOptions options;
  options.size = 0.0023462732052528315;
  options.threads = 1;
  options.smooth = false;
  const QualityReport q = mesh_quality(mesh_polygon(slanted_trapezoid(), options).mesh);
  EXPECT_GE(q.scaled_jacobian.mean, 0.998);
}

}  // namespace
}  // namespace quadra::mesh
