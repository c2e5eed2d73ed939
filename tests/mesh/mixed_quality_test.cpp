// Mixed-mesh quality: quad figures as mesh_quality, triangles counted with their min angle,
// valence over all elements (meshcheck's definition).
#include "mesh/mixed_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>

namespace quadra::mesh {
namespace {

// 2 × 2 grid of unit squares around the centre node 4; nodes row by row.
MixedMesh grid2() {
  MixedMesh m;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) m.nodes.push_back({double(i), double(j)});
  m.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}};
  return m;
}

TEST(MixedQuality, AllQuadMeshAgreesWithMeshQuality) {
  const MixedQualityReport r = mixed_mesh_quality(grid2());
  EXPECT_EQ(r.quads.quads, 4u);
  EXPECT_DOUBLE_EQ(r.quads.scaled_jacobian.min, 1.0);
  EXPECT_EQ(r.triangles, 0u);
  EXPECT_TRUE(std::isnan(r.triangle_min_angle));
  EXPECT_EQ(r.invalid, 0u);
  EXPECT_EQ(r.interior_nodes, 1u);
  EXPECT_EQ(r.irregular_nodes, 0u);
}

TEST(MixedQuality, TrianglesCountInTheValenceAndHaveTheirOwnAngle) {
  MixedMesh m = grid2();
  m.quads.pop_back();                    // remove {4, 5, 8, 7}
  m.triangles = {{4, 5, 8}, {4, 8, 7}};  // its diagonal 4-8 raises the centre's valence
  const MixedQualityReport r = mixed_mesh_quality(m);
  EXPECT_EQ(r.quads.quads, 3u);
  EXPECT_EQ(r.triangles, 2u);
  EXPECT_NEAR(r.triangle_min_angle, 45.0, 1e-12);
  EXPECT_EQ(r.interior_nodes, 1u);
  EXPECT_EQ(r.irregular_nodes, 1u);  // valence 5
  EXPECT_DOUBLE_EQ(r.irregular_fraction, 1.0);
  EXPECT_EQ(r.invalid, 0u);
}

TEST(MixedQuality, TopologyIsNodeTopologyOverQuadsAndTriangles) {
  MixedMesh m = grid2();
  m.quads.pop_back();
  m.triangles = {{4, 5, 8}, {4, 8, 7}};
  const MixedQualityReport r = mixed_mesh_quality(m);
  const NodeTopology t = node_topology(m.nodes.size(), m.quads, m.triangles);
  EXPECT_EQ(r.interior_nodes, t.interior_nodes);
  EXPECT_EQ(r.irregular_nodes, t.irregular_nodes);
  EXPECT_EQ(r.irregular_fraction, t.irregular_fraction);
  EXPECT_EQ(t.valence_histogram, (std::map<std::uint32_t, std::size_t>{{5, 1}}));
  // Quads alone: the topology of mesh_quality.
  const QualityReport q = mesh_quality(QuadMesh{grid2().nodes, grid2().quads, {}});
  const NodeTopology tq = node_topology(9, grid2().quads, {});
  EXPECT_EQ(q.interior_nodes, tq.interior_nodes);
  EXPECT_EQ(q.valence_histogram, tq.valence_histogram);
  EXPECT_EQ(tq.valence_histogram, (std::map<std::uint32_t, std::size_t>{{4, 1}}));
}

TEST(MixedQuality, InvertedTrianglesAndNonConvexQuadsAreInvalid) {
  MixedMesh m;
  m.nodes = {{0, 0}, {1, 0}, {0, 1}, {0.2, 0.2}, {1, 1}};
  m.triangles = {{0, 2, 1}};  // clockwise
  m.quads = {{0, 1, 4, 3}};   // (1,1), (0.2,0.2), (0,0) collinear: a 180° corner
  const MixedQualityReport r = mixed_mesh_quality(m);
  EXPECT_EQ(r.inverted_triangles, 1u);
  EXPECT_EQ(r.quads.invalid, 1u);
  EXPECT_EQ(r.invalid, 2u);
}

TEST(MixedQuality, MissingNodeIsReported) {
  MixedMesh m;
  m.nodes = {{0, 0}, {1, 0}, {0, 1}};
  m.triangles = {{0, 1, 7}};
  EXPECT_THROW((void)mixed_mesh_quality(m), std::out_of_range);
}

}  // namespace
}  // namespace quadra::mesh
