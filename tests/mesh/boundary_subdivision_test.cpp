// Boundary subdivision: counts by hand (DESIGN §4) and the initial DCEL's attributes.
#include "mesh/boundary_subdivision.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "geometry/polygon_io.hpp"
#include "mesh/chord.hpp"
#include "mesh/convex_decomposition.hpp"
#include "mesh/face_fill.hpp"
#include "mesh/mesh_options.hpp"

namespace quadra::mesh {
namespace {

using geometry::Polygon;
using geometry::Ring;

Ring ring(std::vector<Point2> pts) {
  Ring r;
  r.points = std::move(pts);
  for (std::uint32_t i = 0; i < r.points.size(); ++i) {
    r.source_vertex.push_back(i);
    r.source_edge.push_back(i);
  }
  return r;
}

Polygon square(double s) { return Polygon{ring({{0, 0}, {s, 0}, {s, s}, {0, s}}), {}}; }

/// Outer 3×3 square with a clockwise triangular hole.
Polygon square_with_triangle_hole() {
  Polygon p = square(3.0);
  p.holes.push_back(ring({{1, 1}, {1, 2}, {2, 1}}));
  return p;
}

using Counts = std::vector<std::vector<std::uint32_t>>;

TEST(SubdivideBoundary, UnitSquareA03) {
  // Each side: 1/0.3 = 3.33 -> 3. Ordinary sides 3+3+3 = 9 (odd), so the longest (tie: edge 0)
  // takes the odd count nearest 3.33: 3. Total 12.
  const auto c = subdivide_boundary(square(1.0), 0.3);
  EXPECT_EQ(c.counts, (Counts{{3, 3, 3, 3}}));
  EXPECT_EQ(c.total, 12u);
}

TEST(SubdivideBoundary, RightTriangleGetsParityFixOnHypotenuse) {
  // Legs 1/0.3 -> 3 each (sum 6, even); hypotenuse 1.414/0.3 = 4.71 would round to 5, so it
  // gets the even count nearest 4.71: 4. Total 10.
  const Polygon t{ring({{0, 0}, {1, 0}, {0, 1}}), {}};
  const auto c = subdivide_boundary(t, 0.3);
  EXPECT_EQ(c.counts, (Counts{{3, 4, 3}}));
  EXPECT_EQ(c.total, 10u);
}

TEST(SubdivideBoundary, LShapeA03) {
  // Edges 1, .5, .5, .5, .5, 1 -> 3, 2, 2, 2, 2, 3; longest = edge 0 (tie with edge 5, lower
  // index wins); ordinary sum 11 (odd) -> edge 0 odd nearest 3.33 = 3. Total 14.
  const auto poly = geometry::load_polygon(QUADRA_TEST_DATA_DIR "/lshape.poly.txt");
  const auto c = subdivide_boundary(poly, 0.3);
  EXPECT_EQ(c.counts, (Counts{{3, 2, 2, 2, 2, 3}}));
  EXPECT_EQ(c.total, 14u);
}

TEST(SubdivideBoundary, HoleCountsTowardTheTotal) {
  // Outer sides 3/0.3 = 10 -> 10 (three ordinary: 30); hole legs 3, hypotenuse 4.71 -> 5
  // (ordinary: 11). Ordinary total 41 is odd, so the longest edge (outer edge 0) takes the odd
  // count nearest 10 (9 and 11 tie up to rounding of 3/0.3 = 10.000000000000002): 11.
  const auto c = subdivide_boundary(square_with_triangle_hole(), 0.3);
  EXPECT_EQ(c.counts, (Counts{{11, 10, 10, 10}, {3, 5, 3}}));
  EXPECT_EQ(c.total, 52u);
}

TEST(SubdivideBoundary, EdgeShorterThanAGetsOne) {
  const auto c = subdivide_boundary(square(0.2), 1.0);  // L/a = 0.2 -> 1 each; total 4
  EXPECT_EQ(c.counts, (Counts{{1, 1, 1, 1}}));
  const Polygon t{ring({{0, 0}, {0.2, 0}, {0, 0.2}}), {}};
  const auto ct = subdivide_boundary(t, 1.0);  // 1 + 1 ordinary -> hypotenuse even: 2
  EXPECT_EQ(ct.counts, (Counts{{1, 2, 1}}));
}

TEST(SubdivideBoundary, TotalAlwaysEvenOnData) {
  for (const char* name :
       {"britain", "comb10", "degenerate", "floorplan", "iceland", "lshape", "ngon11", "norway",
        "randsimple1000", "randstar200", "spiral", "square", "star5"}) {
    const auto poly =
        geometry::load_polygon(std::string(QUADRA_TEST_DATA_DIR "/") + name + ".poly.txt");
    for (double a : {0.003, 0.01, 0.05, 0.2, 1.0, 30.0, 1000.0}) {
      const auto c = subdivide_boundary(poly, a);
      std::uint64_t sum = 0;
      for (const auto& r : c.counts)
        for (auto n : r) {
          EXPECT_GE(n, 1u);
          sum += n;
        }
      EXPECT_EQ(sum, c.total);
      EXPECT_EQ(c.total % 2, 0u) << name << " a=" << a;
    }
  }
}

TEST(SubdivideBoundary, RejectsNonPositiveSize) {
  EXPECT_THROW(subdivide_boundary(square(1.0), 0.0), std::invalid_argument);
}

TEST(PlanBoundary, OrthogonalLShapeGetsStationCounts) {
  // Vertex x and y values {0, 0.5, 1}: gaps of 0.5 at a = 0.3 get round(1.67) = 2 intervals, so
  // the long sides get 4 (not round(1/0.3) = 3) and every side crosses the same stations.
  const auto poly = geometry::load_polygon(QUADRA_TEST_DATA_DIR "/lshape.poly.txt");
  const BoundaryCounts c = plan_boundary(poly, 0.3);
  EXPECT_EQ(c.counts, (Counts{{4, 2, 2, 2, 2, 4}}));
  EXPECT_EQ(c.total, 16u);
  EXPECT_EQ(c.grid_x, (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(c.grid_y, c.grid_x);
  const Dcel d = make_boundary_dcel(poly, c);
  EXPECT_EQ(d.check_invariants(), "");
  for (std::uint32_t v = 0; v < d.node_capacity(); ++v) {  // every node on a station, exactly
    const Point2 p = d.point(NodeId{v});
    EXPECT_TRUE(std::count(c.grid_x.begin(), c.grid_x.end(), p.x) == 1 &&
                std::count(c.grid_y.begin(), c.grid_y.end(), p.y) == 1);
  }
}

TEST(PlanBoundary, NonOrthogonalFallsBackToSubdivideBoundary) {
  const Polygon tri{ring({{0, 0}, {1, 0}, {0, 1}}), {}};
  const BoundaryCounts c = plan_boundary(tri, 0.3);
  EXPECT_EQ(c.counts, subdivide_boundary(tri, 0.3).counts);
  EXPECT_TRUE(c.grid_x.empty() && c.grid_y.empty());
}

TEST(PlanBoundary, OrthogonalDataDecomposesIntoStructuredPatches) {
  // Interval assignment: the decomposition's rectangles get equal opposite counts everywhere.
  for (const char* name : {"lshape", "floorplan", "comb10", "square"}) {
    const auto poly =
        geometry::load_polygon(std::string(QUADRA_TEST_DATA_DIR "/") + name + ".poly.txt");
    for (double a : {0.013, 0.05, 0.11}) {
      const BoundaryCounts c = plan_boundary(poly, a);
      ASSERT_FALSE(c.grid_x.empty()) << name;
      EXPECT_EQ(c.total % 2, 0u);
      Dcel d = make_boundary_dcel(poly, c);
      MeshOptions o;
      o.size = a;
      decompose_convex(d, o);
      EXPECT_EQ(d.check_invariants(), "");
      for (std::uint32_t f = 0; f < d.face_capacity(); ++f) {
        if (d.is_removed(FaceId{f})) continue;
        EXPECT_TRUE(d.face_size(FaceId{f}) == 4 || is_structured_patch(d, FaceId{f}))
            << name << " a=" << a << " face " << f;
      }
    }
  }
}

TEST(MakeBoundaryDcel, NodesTagsRingsAndInputVertices) {
  const Polygon p = square_with_triangle_hole();
  const auto c = subdivide_boundary(p, 0.3);
  Dcel d = make_boundary_dcel(p, c);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_EQ(d.num_nodes(), c.total);
  EXPECT_EQ(d.num_edges(), c.total);
  ASSERT_EQ(d.num_faces(), 1u);
  EXPECT_EQ(d.inner_cycles(FaceId{0}).size(), 1u);
  auto ring_attr = d.halfedge_attribute<std::uint32_t>(kRingAttribute, kNoTag);
  auto input = d.node_attribute<std::uint32_t>(kInputVertexAttribute, kNoTag);
  std::uint32_t inputs = 0;
  for (std::uint32_t v = 0; v < d.node_capacity(); ++v)
    if (input[NodeId{v}] != kNoTag) ++inputs;
  EXPECT_EQ(inputs, 7u);
  std::uint32_t outer_sub = 0, hole_sub = 0;
  for (std::uint32_t h = 0; h < d.halfedge_capacity(); ++h) {
    const HalfedgeId he{h};
    ASSERT_NE(ring_attr[he], kNoTag);
    EXPECT_EQ(ring_attr[he], ring_attr[d.twin(he)]);
    EXPECT_EQ(d.boundary_tag(he), d.boundary_tag(d.twin(he)));
    if (d.face_of(he) == kOuter) continue;
    (ring_attr[he] == 0 ? outer_sub : hole_sub) += 1;
    // The sub-edge's tag is its input edge; its length is that edge's length / count.
    const std::uint32_t r = ring_attr[he], e = d.boundary_tag(he);
    const Ring& ring = r == 0 ? p.outer : p.holes[r - 1];
    const Point2 a = ring.points[e], b = ring.points[(e + 1) % ring.points.size()];
    const Point2 s = d.point(d.origin(he)), t = d.point(d.target(he));
    EXPECT_NEAR(std::hypot(t.x - s.x, t.y - s.y), std::hypot(b.x - a.x, b.y - a.y) / c.counts[r][e],
                1e-12);
  }
  EXPECT_EQ(outer_sub, 41u);
  EXPECT_EQ(hole_sub, 11u);
}

TEST(MakeBoundaryDcel, InputVertexIndicesFollowTheRing) {
  const auto poly = geometry::load_polygon(QUADRA_TEST_DATA_DIR "/lshape.poly.txt");
  Dcel d = make_boundary_dcel(poly, subdivide_boundary(poly, 0.3));
  auto input = d.node_attribute<std::uint32_t>(kInputVertexAttribute, kNoTag);
  for (std::uint32_t v = 0; v < d.node_capacity(); ++v) {
    const std::uint32_t i = input[NodeId{v}];
    if (i == kNoTag) continue;
    EXPECT_EQ(d.point(NodeId{v}), poly.outer.points[i]);
  }
}

}  // namespace
}  // namespace quadra::mesh
