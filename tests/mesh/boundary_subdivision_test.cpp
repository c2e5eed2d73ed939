// Boundary subdivision: counts by hand (DESIGN §4) and the initial DCEL's attributes.
#include "mesh/boundary_subdivision.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "geometry/polygon_io.hpp"
#include "geometry/polygon_measures.hpp"
#include "geometry/validate.hpp"
#include "mesh/chord.hpp"
#include "mesh/convex_decomposition.hpp"
#include "mesh/face_fill.hpp"
#include "mesh/mesh_options.hpp"
#include "mesh/polygon_generators.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"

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

TEST(PlanBoundary, StationsAFewUlpsApartFallBackToPlainSubdivision) {
  // The unit square with 1 000 vertices per side, as a generator writes it: the bottom's x are
  // i * 0.001, the top's 1 - i * 0.001, which rounds differently (0.001 and
  // 0.0010000000000000009). Stations from both would leave sub-edges of 1e-18 (a campaign
  // finding: fill_face could not fill the sliver, exit 3); plain subdivision meshes it.
  geometry::RawRing ring;
  for (int i = 0; i < 1000; ++i) ring.points.push_back({i * 0.001, 0.0});
  for (int i = 0; i < 1000; ++i) ring.points.push_back({1.0, i * 0.001});
  for (int i = 0; i < 1000; ++i) ring.points.push_back({1.0 - i * 0.001, 1.0});
  for (int i = 0; i < 1000; ++i) ring.points.push_back({0.0, 1.0 - i * 0.001});
  const auto p = geometry::validate(geometry::RawPolygon{"<square1000>", {ring}}).polygon;
  const BoundaryCounts counts = plan_boundary(p, 0.01);
  EXPECT_TRUE(counts.grid_x.empty());
  EXPECT_EQ(counts.total, 4000u);  // every input edge (0.001 long) one sub-edge
  MeshOptions options;
  options.size = 0.01;
  const QualityReport q = mesh_quality(mesh_polygon(p, options).mesh);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_GT(q.scaled_jacobian.min, 0.5);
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

/// The sub-nodes of edge e of the outer ring (in ring order), from make_boundary_dcel.
std::vector<Point2> edge_sub_nodes(const Dcel& d, std::uint32_t e) {
  std::vector<Point2> out;
  HalfedgeId start;
  for (std::uint32_t h = 0; h < d.halfedge_capacity(); ++h) {
    const HalfedgeId he{h};
    if (d.face_of(he) == kOuter || d.boundary_tag(he) != e) continue;
    if (d.boundary_tag(d.prev(he)) != e) start = he;  // the sub-edge leaving the edge's start
  }
  for (HalfedgeId he = start; d.boundary_tag(d.next(he)) == e; he = d.next(he))
    out.push_back(d.point(d.target(he)));
  return out;
}

double distance(const Point2& p, const Point2& q) { return std::hypot(q.x - p.x, q.y - p.y); }

TEST(MakeBoundaryDcel, NeedleSidesGetMatchedDistancesFromTheTip) {
  // Tip (0, 0) of 8.1°; sides T->P (10, the longer) and Q->T (7.07, the shorter), which turns by
  // 45° at Q (225°): the match ends there. At a = 1 the sides get 11 (the parity fix) and 7
  // sub-edges; the shorter one is even (s = 7.07 / 7), the longer one has its 7 first nodes at
  // the same distances from the tip, then 4 even ones to P.
  const Polygon p{ring({{0, 0}, {10, 0}, {10, 5}, {7, 1}}), {}};
  const auto c = subdivide_boundary(p, 1.0);
  ASSERT_EQ(c.counts[0], (std::vector<std::uint32_t>{11, 5, 5, 7}));
  const Dcel d = make_boundary_dcel(p, c);
  const std::vector<Point2> longer = edge_sub_nodes(d, 0), shorter = edge_sub_nodes(d, 3);
  ASSERT_EQ(longer.size(), 10u);
  ASSERT_EQ(shorter.size(), 6u);
  const Point2 tip{0, 0};
  const double s = std::hypot(7.0, 1.0) / 7.0;
  for (std::size_t j = 1; j <= 6; ++j) {
    EXPECT_NEAR(distance(tip, shorter[6 - j]), j * s, 1e-12) << j;
    EXPECT_NEAR(distance(tip, longer[j - 1]), j * s, 1e-12) << j;
  }
  EXPECT_NEAR(distance(tip, longer[6]), 7 * s, 1e-12);
  const double rest = (10.0 - 7 * s) / 4.0;
  EXPECT_NEAR(distance(longer[6], longer[7]), rest, 1e-12);
  EXPECT_NEAR(distance(longer[9], {10, 0}), rest, 1e-12);
}

TEST(MakeBoundaryDcel, NeedleMatchRunsOnAlongANearlyStraightSide) {
  // As above, but the shorter side turns by 26° only at Q (206°): the longer side's two last
  // nodes take the distances from the tip of the first two nodes of the edge after Q (P2 -> Q,
  // 4 sub-edges, read from Q).
  const Polygon p{ring({{0, 0}, {10, 0}, {10, 3}, {7, 1}}), {}};
  const auto c = subdivide_boundary(p, 1.0);
  ASSERT_EQ(c.counts[0], (std::vector<std::uint32_t>{10, 3, 4, 7}));
  const Dcel d = make_boundary_dcel(p, c);
  const std::vector<Point2> longer = edge_sub_nodes(d, 0);
  ASSERT_EQ(longer.size(), 9u);
  const Point2 tip{0, 0}, q{7, 1}, p2{10, 3};
  const double s = std::hypot(7.0, 1.0) / 7.0;
  for (std::size_t j = 1; j <= 7; ++j) EXPECT_NEAR(distance(tip, longer[j - 1]), j * s, 1e-12);
  for (std::size_t j = 1; j <= 2; ++j) {
    const Point2 on{q.x + 0.25 * j * (p2.x - q.x), q.y + 0.25 * j * (p2.y - q.y)};
    EXPECT_NEAR(distance(tip, longer[6 + j]), distance(tip, on), 1e-12) << j;
  }
}

TEST(MakeBoundaryDcel, EdgeBetweenTwoNeedleTipsStaysEven) {
  // A thin triangle: tips at both ends of its base (5.7° each), the apex at 169°.
  const Polygon p{ring({{0, 0}, {10, 0}, {5, 0.5}}), {}};
  const auto c = subdivide_boundary(p, 1.0);
  const Dcel d = make_boundary_dcel(p, c);
  for (std::uint32_t e = 0; e < 3; ++e) {
    const std::vector<Point2> nodes = edge_sub_nodes(d, e);
    const Point2 a = p.outer.points[e], b = p.outer.points[(e + 1) % 3];
    ASSERT_EQ(nodes.size() + 1, c.counts[0][e]);
    for (std::size_t j = 0; j < nodes.size(); ++j)
      EXPECT_NEAR(distance(a, nodes[j]), (j + 1) * distance(a, b) / c.counts[0][e], 1e-12);
  }
}

/// Spiky star k: 300 vertices at sorted random angles; radius in [0.3, 1) with probability 0.7,
/// else in [0.05, 0.3) (std::mt19937_64 seeded 40 + k, doubles from its top 53 bits): needles of
/// a few degrees with sides of unequal length.
Polygon spiky_star(int k) {
  std::mt19937_64 rng(40 + k);
  auto u = [&] { return test::unit_double(rng); };
  std::vector<double> theta(300);
  for (double& t : theta) t = 2.0 * std::numbers::pi * u();
  std::sort(theta.begin(), theta.end());
  geometry::RawRing raw;
  for (double t : theta) {
    const double r = u() < 0.7 ? 0.3 + 0.7 * u() : 0.05 + 0.25 * u();
    raw.points.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return geometry::validate(geometry::RawPolygon{"<spiky " + std::to_string(k) + ">", {raw}})
      .polygon;
}

TEST(SubdivideBoundary, SpikyStarsMeshWellWithMatchedNeedleSides) {
  // Golden 1st percentile and mean scaled Jacobian at about 1e4 quads (1.5–1.7e4 made). With
  // evenly spaced needle sides they were (0.042, 0.911), (0.093, 0.921), (0.051, 0.886) and
  // (0.194, 0.924): long thin quads slanted across the needles; matching the first edges alone
  // gave (0.441, 0.963), (0.595, 0.960), (0.543, 0.958), (0.548, 0.959).
  const double golden[][2] = {
      {0.5767, 0.9664}, {0.6690, 0.9640}, {0.5607, 0.9618}, {0.5333, 0.9616}};
  for (int k = 0; k < 4; ++k) {
    const Polygon p = spiky_star(k);
    MeshOptions options;
    options.size = std::sqrt(std::abs(geometry::signed_area(p)) / 1e4);
    options.threads = 1;
    options.rotate = false;  // the subdivision's effect alone, as recorded
    const QuadMesh mesh = mesh_polygon(p, options).mesh;
    std::vector<double> sj;
    for (const QuadQuality& q : quad_qualities(mesh)) sj.push_back(q.scaled_jacobian);
    const double mean = std::accumulate(sj.begin(), sj.end(), 0.0) / double(sj.size());
    EXPECT_NEAR(percentile(sj, 1.0), golden[k][0], 1e-4) << k;
    EXPECT_NEAR(mean, golden[k][1], 1e-4) << k;
  }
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
