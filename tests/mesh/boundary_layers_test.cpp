// Graded boundary layers: a dense hole gets layers of strictly convex quads whose outer ring is
// near a, its own sub-edges keep their tags, and the finished mesh is far better for it (golden
// figures); coarse rings, rings too close to others and tiny rings get none.
#include "mesh/boundary_layers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "geometry/polygon_io.hpp"
#include "geometry/predicates.hpp"
#include "geometry/validate.hpp"
#include "mesh/boundary_subdivision.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

/// A ring of n points on a circle (counter-clockwise, or clockwise for a hole).
geometry::RawRing circle(Point2 c, double r, int n, bool clockwise) {
  geometry::RawRing ring;
  for (int i = 0; i < n; ++i) {
    const double t = (clockwise ? -2.0 : 2.0) * std::numbers::pi * i / n;
    ring.points.push_back({c.x + r * std::cos(t), c.y + r * std::sin(t)});
  }
  return ring;
}

geometry::RawRing square(double half) {
  geometry::RawRing ring;
  ring.points = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  return ring;
}

geometry::Polygon polygon_of(std::vector<geometry::RawRing> rings) {
  return geometry::validate(geometry::RawPolygon{"<layers>", std::move(rings)}).polygon;
}

/// The boundary dcel of make_boundary_dcel at size a.
Dcel boundary_dcel(const geometry::Polygon& p, double a) {
  return make_boundary_dcel(p, plan_boundary(p, a));
}

/// The number of bounded faces that are strictly convex quads (exact orientations).
std::uint32_t strictly_convex_quads(const Dcel& d) {
  std::uint32_t count = 0;
  for (std::uint32_t k = 0; k < d.face_capacity(); ++k) {
    const FaceId f{k};
    if (d.is_removed(f)) continue;
    const std::vector<NodeId> n = d.face_nodes(f);
    bool convex = n.size() == 4;
    for (std::size_t c = 0; convex && c < 4; ++c)
      convex = geometry::orientation(d.point(n[(c + 3) % 4]), d.point(n[c]),
                                     d.point(n[(c + 1) % 4])) > 0;
    count += convex;
  }
  return count;
}

/// Boundary half-edges (kOuter on their left) and the input vertices of a dcel.
struct BoundaryFacts {
  std::uint32_t boundary_edges = 0, tagged = 0, input_vertices = 0;
};

BoundaryFacts facts(Dcel& d) {
  BoundaryFacts f;
  const auto input = d.node_attribute<std::uint32_t>(kInputVertexAttribute, kNoTag);
  const auto ring = d.halfedge_attribute<std::uint32_t>(kRingAttribute, kNoTag);
  for (std::uint32_t k = 0; k < d.halfedge_capacity(); ++k) {
    const HalfedgeId h{k};
    if (d.is_removed(h) || d.face_of(h) != kOuter) continue;
    ++f.boundary_edges;
    f.tagged += d.boundary_tag(h) != kNoTag && ring[h] != kNoTag && ring[d.twin(h)] == ring[h];
  }
  for (std::uint32_t k = 0; k < d.node_capacity(); ++k)
    f.input_vertices += input[NodeId{k}] != kNoTag;
  return f;
}

/// The node count of the first inner cycle of the face that has one (the ring left to mesh).
std::uint32_t remaining_hole_nodes(const Dcel& d) {
  for (std::uint32_t k = 0; k < d.face_capacity(); ++k) {
    const FaceId f{k};
    if (d.is_removed(f) || d.inner_cycles(f).empty()) continue;
    std::uint32_t n = 0;
    const HalfedgeId h0 = d.inner_cycles(f).front();
    HalfedgeId h = h0;
    do ++n, h = d.next(h);
    while (h != h0);
    return n;
  }
  return 0;
}

// A 10 × 10 square around a circle of radius 1 sampled by 600 vertices (spacing 0.0105) at a =
// 0.5: 48 times finer than a.
geometry::Polygon dense_hole() {
  return polygon_of({square(5.0), circle({0.3, -0.2}, 1.0, 600, true)});
}

TEST(AddBoundaryLayers, ADenseHoleGetsLayersOfConvexQuads) {
  Dcel d = boundary_dcel(dense_hole(), 0.5);
  const BoundaryFacts before = facts(d);
  const BoundaryLayerStats s = add_boundary_layers(d, 0.5);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(s.rings, 1u);
  // Golden: five layers of pairs (2:1) and plain cells, 600 nodes to the ring left to mesh.
  EXPECT_EQ(s.layers, 5u);
  EXPECT_EQ(s.quads, 1454u);
  EXPECT_EQ(remaining_hole_nodes(d), 20u);  // 20 nodes on a ring of radius about 1.6: about a apart
  // Every layer face is a strictly convex quad; the rest is the one face left to mesh.
  EXPECT_EQ(d.num_faces(), s.quads + 1);
  EXPECT_EQ(strictly_convex_quads(d), s.quads);
  // The boundary is the input's, with its tags, rings and input vertices.
  const BoundaryFacts after = facts(d);
  EXPECT_EQ(after.boundary_edges, before.boundary_edges);
  EXPECT_EQ(after.tagged, before.boundary_edges);
  EXPECT_EQ(after.input_vertices, before.input_vertices);
}

/// The quality of the whole mesh at size a, with the layers or without (one thread).
QualityReport quality_of(const geometry::Polygon& p, double a, bool layers) {
  MeshOptions options;
  options.size = a;
  options.threads = 1;
  options.layers = layers;
  return mesh_quality(mesh_polygon(p, options).mesh);
}

TEST(AddBoundaryLayers, TheMeshIsFarBetterForThem) {
  const QualityReport with = quality_of(dense_hole(), 0.5, true);
  const QualityReport without = quality_of(dense_hole(), 0.5, false);
  EXPECT_EQ(with.invalid, 0u);
  EXPECT_EQ(without.invalid, 0u);
  // Golden figures, with layers and without.
  EXPECT_EQ(with.quads, 1921u);
  EXPECT_EQ(without.quads, 5058u);
  EXPECT_NEAR(with.scaled_jacobian.min, 0.56010, 1e-5);
  EXPECT_NEAR(without.scaled_jacobian.min, 0.20167, 1e-5);
  EXPECT_NEAR(with.scaled_jacobian.p01, 0.74349, 1e-5);
  EXPECT_NEAR(without.scaled_jacobian.p01, 0.52672, 1e-5);
  EXPECT_NEAR(with.scaled_jacobian.mean, 0.86917, 1e-5);
  EXPECT_NEAR(without.scaled_jacobian.mean, 0.83418, 1e-5);
}

/// The unit square whose top side is an arc sampled by 200 sub-edges (0.005 apart).
geometry::Polygon square_with_dense_arc() {
  geometry::RawRing ring;
  ring.points = {{0, 0}, {1, 0}, {1, 1}};
  for (int i = 1; i < 200; ++i) {
    const double t = i / 200.0;
    ring.points.push_back({1.0 - t, 1.0 + 0.15 * std::sin(std::numbers::pi * t)});
  }
  ring.points.push_back({0, 1});
  return polygon_of({ring});
}

TEST(AddBoundaryLayers, AnOuterRingWithCornersOnlyWhenMuchFinerThanA) {
  // The outer ring, with four corners: at a = 0.05 its mean sub-edge is 0.31 a, not below
  // 0.125 a, so it is left alone; at a = 0.2 (0.08 a) the arc is layered and the square's
  // sides, stretches of plain cells, are not; where a cell near a corner would fold, it is
  // dropped and the layer steps down to the ring there.
  const geometry::Polygon p = square_with_dense_arc();
  Dcel coarse = boundary_dcel(p, 0.05);
  EXPECT_EQ(add_boundary_layers(coarse, 0.05).rings, 0u);
  Dcel d = boundary_dcel(p, 0.2);
  const BoundaryLayerStats s = add_boundary_layers(d, 0.2);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(s.rings, 1u);
  EXPECT_GE(s.layers, 1u);
  EXPECT_EQ(strictly_convex_quads(d), s.quads);
  const QualityReport with = quality_of(p, 0.2, true);
  const QualityReport without = quality_of(p, 0.2, false);
  EXPECT_EQ(with.invalid, 0u);
  // Golden: min, p01 and mean with the layers and without.
  EXPECT_NEAR(with.scaled_jacobian.min, 0.5583, 1e-4);
  EXPECT_NEAR(without.scaled_jacobian.min, 0.0011, 1e-4);
  EXPECT_NEAR(with.scaled_jacobian.p01, 0.6188, 1e-4);
  EXPECT_NEAR(without.scaled_jacobian.p01, 0.0017, 1e-4);
  EXPECT_NEAR(with.scaled_jacobian.mean, 0.8292, 1e-4);
  EXPECT_NEAR(without.scaled_jacobian.mean, 0.4404, 1e-4);
}

TEST(AddBoundaryLayers, ASquareLakeWithGradedSidesKeepsItsGrid) {
  // A campaign input: a square lake of 296 vertices, 5 to 8 times finer than a = 0.01, whose
  // corners keep it out of the layers; the mesh is the perfect grid it was.
  const auto p =
      geometry::validate(geometry::read_polygon(std::string(QUADRA_TEST_SOURCE_DIR) +
                                                "/data/good/square_lake_graded.poly.txt"))
          .polygon;
  MeshOptions options;
  options.size = 0.01;
  const QualityReport q = mesh_quality(mesh_polygon(p, options).mesh);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_EQ(q.scaled_jacobian.min, 1.0);
}

TEST(AddBoundaryLayers, CoarseRingsAreLeftAlone) {
  Dcel d = boundary_dcel(polygon_of({square(5.0), circle({0, 0}, 1.0, 12, true)}), 0.5);
  const std::uint32_t nodes = d.num_nodes(), edges = d.num_edges();
  const BoundaryLayerStats s = add_boundary_layers(d, 0.5);
  EXPECT_EQ(s.rings, 0u);
  EXPECT_EQ(s.quads, 0u);
  EXPECT_EQ(d.num_faces(), 1u);
  EXPECT_EQ(d.num_nodes(), nodes);
  EXPECT_EQ(d.num_edges(), edges);
}

TEST(AddBoundaryLayers, ATinyDenseHoleKeepsSixNodesOrMore) {
  // 40 vertices on a circle of radius 0.2 (spacing 0.03, a ring of 2.5 a in all): 40 → 20 →
  // 10 → 6 nodes; the next would leave fewer than six.
  Dcel d = boundary_dcel(polygon_of({square(5.0), circle({0, 0}, 0.2, 40, true)}), 0.5);
  const BoundaryLayerStats s = add_boundary_layers(d, 0.5);
  EXPECT_EQ(s.rings, 1u);
  EXPECT_EQ(s.layers, 3u);
  EXPECT_EQ(remaining_hole_nodes(d), 6u);
  EXPECT_EQ(strictly_convex_quads(d), s.quads);
}

TEST(AddBoundaryLayers, ADenseOuterRingIsLayeredInwards) {
  Dcel d = boundary_dcel(polygon_of({circle({0, 0}, 1.0, 1200, false)}), 0.1);
  const BoundaryLayerStats s = add_boundary_layers(d, 0.1);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(s.rings, 1u);
  EXPECT_GE(s.layers, 2u);
  EXPECT_EQ(strictly_convex_quads(d), s.quads);
  EXPECT_EQ(facts(d).tagged, 1200u);
}

TEST(AddBoundaryLayers, LayersStopShortOfANeighbour) {
  // Two dense holes 0.1 apart (a fifth of a): their layers may not meet, nor come closer than
  // their clearance; the mesh is valid and keeps every input vertex.
  const auto p = polygon_of(
      {square(5.0), circle({-1.05, 0}, 1.0, 600, true), circle({1.05, 0}, 1.0, 600, true)});
  Dcel d = boundary_dcel(p, 0.5);
  const BoundaryLayerStats s = add_boundary_layers(d, 0.5);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(s.rings, 2u);
  EXPECT_EQ(s.layers, 8u);  // four each: the cells facing the other hole are dropped, not the layer
  EXPECT_EQ(strictly_convex_quads(d), s.quads);
  MeshOptions options;
  options.size = 0.5;
  const QualityReport q = mesh_quality(mesh_polygon(p, options).mesh);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_GT(q.scaled_jacobian.min, 0.0);
}

}  // namespace
}  // namespace quadra::mesh
