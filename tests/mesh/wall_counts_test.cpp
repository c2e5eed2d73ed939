// match_wall_counts: facing boundary walls of a four-corner face get matching sub-edge counts.
#include "mesh/wall_counts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "geometry/polygon_io.hpp"
#include "geometry/validate.hpp"
#include "mesh/boundary_subdivision.hpp"
#include "mesh/face_shape.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

geometry::Polygon polygon(std::vector<Point2> points) {
  geometry::RawPolygon raw{"<inline>", {geometry::RawRing{std::move(points), {}}}};
  return geometry::validate(raw).polygon;
}

/// The boundary DCEL of the polygon with these points, subdivided for size a (plan_boundary).
Dcel boundary_dcel(const std::vector<Point2>& points, double a) {
  const geometry::Polygon p = polygon(points);
  return make_boundary_dcel(p, plan_boundary(p, a));
}

/// The one bounded face of a boundary DCEL.
FaceId only_face(const Dcel& dcel) {
  for (std::uint32_t k = 0; k < dcel.face_capacity(); ++k)
    if (!dcel.is_removed(FaceId(k))) return FaceId(k);
  return FaceId{};
}

/// The nodes of the face's cycle with y == level, in cycle order.
std::vector<Point2> nodes_at(const Dcel& dcel, FaceId f, double level) {
  std::vector<Point2> out;
  dcel.traverse_face(f, [&](HalfedgeId h) {
    const Point2 p = dcel.point(dcel.origin(h));
    if (p.y == level) out.push_back(p);
  });
  return out;
}

/// Points rotated by 30° about the origin (so no edge is axis-parallel).
std::vector<Point2> rotated(std::vector<Point2> points) {
  const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);
  for (Point2& p : points) p = {c * p.x - s * p.y, s * p.x + c * p.y};
  return points;
}

/// A corridor piece: bottom 1, height 0.25, corners 90° ± 10°, so the top is 0.912. At a = 0.05
/// the bottom gets 20 sub-edges, the top 18 (one transition inside); the grid over the face
/// loses about 384 · 0.25 · mean(δ²) / 4 = 0.73 < 1, so the top gets 2 more (0.0456 each).
const std::vector<Point2> kCorridor{{0, 0}, {1, 0}, {0.956, 0.25}, {0.044, 0.25}};

TEST(MatchWallCounts, ShorterWallGetsTheMissingSubEdges) {
  Dcel dcel = boundary_dcel(kCorridor, 0.05);
  const FaceId f = only_face(dcel);
  ASSERT_EQ(side_counts(face_shape(dcel, f)), (std::vector<std::uint32_t>{20, 5, 18, 5}));
  match_wall_counts(dcel, 0.05);
  EXPECT_EQ(dcel.check_invariants(), "");
  EXPECT_EQ(side_counts(face_shape(dcel, f)), (std::vector<std::uint32_t>{20, 5, 20, 5}));
  const std::vector<Point2> top = nodes_at(dcel, f, 0.25);
  ASSERT_EQ(top.size(), 21u);
  EXPECT_EQ(top.front().x, 0.956);  // the input vertices stay
  EXPECT_EQ(top.back().x, 0.044);
  for (std::size_t k = 0; k + 1 < top.size(); ++k)
    EXPECT_NEAR(top[k].x - top[k + 1].x, 0.912 / 20, 1e-12) << k;
  EXPECT_EQ(nodes_at(dcel, f, 0.0).size(), 21u);  // the bottom is untouched
}

// The whole mesh of that piece: one grid, no irregular node (before: one transition).
TEST(MatchWallCounts, CorridorPieceBecomesOneGrid) {
  MeshOptions options;
  options.size = 0.05;
  const QualityReport q = mesh_quality(mesh_polygon(polygon(kCorridor), options).mesh);
  EXPECT_EQ(q.quads, 100u);
  EXPECT_EQ(q.irregular_nodes, 0u);
}

// Steep sides (corners 56° and 124°, bottom 25 against top 15 at a = 0.04): one grid would
// shear the whole face, the transitions cost less; nothing changes.
TEST(MatchWallCounts, SteepFaceKeepsItsTransitions) {
  Dcel dcel = boundary_dcel({{0, 0}, {1, 0}, {0.8, 0.3}, {0.2, 0.3}}, 0.04);
  const FaceId f = only_face(dcel);
  ASSERT_EQ(side_counts(face_shape(dcel, f)), (std::vector<std::uint32_t>{25, 9, 15, 9}));
  match_wall_counts(dcel, 0.04);
  EXPECT_EQ(side_counts(face_shape(dcel, f)), (std::vector<std::uint32_t>{25, 9, 15, 9}));
}

/// Lengths of the face's sub-edges whose both ends are at unrotated height `height` (the top of
/// a rectangle turned by rotated()).
std::vector<double> top_sub_edges(const Dcel& dcel, FaceId f, double height) {
  const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);
  auto up = [&](Point2 p) { return -s * p.x + c * p.y; };  // the unrotated y
  std::vector<double> out;
  dcel.traverse_face(f, [&](HalfedgeId h) {
    const Point2 p = dcel.point(dcel.origin(h)), q = dcel.point(dcel.target(h));
    if (std::abs(up(p) - height) < 1e-9 && std::abs(up(q) - height) < 1e-9)
      out.push_back(std::hypot(q.x - p.x, q.y - p.y));
  });
  return out;
}

// A rectangle (rotated: not axis-parallel) whose bottom is 30 edges of 1/30, each rounded up to
// one sub-edge at a = 0.1, against a top of 10: the top may take only 6 more (16 sub-edges of
// 0.0625 ≥ 0.6 a), not the 20 that would match.
TEST(MatchWallCounts, NoSubEdgeShorterThanSixTenthsOfA) {
  std::vector<Point2> ring;
  for (int k = 0; k <= 30; ++k) ring.push_back({k / 30.0, 0.0});
  ring.push_back({1.0, 0.25});
  ring.push_back({0.0, 0.25});
  Dcel dcel = boundary_dcel(rotated(ring), 0.1);
  const FaceId f = only_face(dcel);
  ASSERT_EQ(side_counts(face_shape(dcel, f)), (std::vector<std::uint32_t>{30, 3, 10, 3}));
  match_wall_counts(dcel, 0.1);
  EXPECT_EQ(dcel.check_invariants(), "");
  EXPECT_EQ(side_counts(face_shape(dcel, f)), (std::vector<std::uint32_t>{30, 3, 16, 3}));
  const auto top = top_sub_edges(dcel, f, 0.25);
  ASSERT_EQ(top.size(), 16u);
  for (double l : top) EXPECT_NEAR(l, 0.0625, 1e-12);
}

// A top of two input edges, 0.09 and 1.91 (1 + 19 sub-edges at a = 0.1), against a bottom of
// 24 edges of 1/12, one sub-edge each (rotated): the 4 new sub-edges all go to the long edge;
// the short one stays whole (a split would make two of 0.045 = 0.45 a).
TEST(MatchWallCounts, ShortRunIsNotSplitBelowSixTenthsOfA) {
  std::vector<Point2> ring;
  for (int k = 0; k <= 24; ++k) ring.push_back({k / 12.0, 0.0});
  ring.push_back({2.0, 0.25});
  ring.push_back({0.09, 0.25});
  ring.push_back({0.0, 0.25});
  Dcel dcel = boundary_dcel(rotated(ring), 0.1);
  const FaceId f = only_face(dcel);
  ASSERT_EQ(top_sub_edges(dcel, f, 0.25).size(), 20u);
  match_wall_counts(dcel, 0.1);
  EXPECT_EQ(dcel.check_invariants(), "");
  const auto after = top_sub_edges(dcel, f, 0.25);
  EXPECT_EQ(after.size(), 24u);
  int whole = 0;  // the 0.09 edge, unsplit
  for (double l : after) {
    if (std::abs(l - 0.09) < 1e-12) {
      ++whole;
    } else {
      EXPECT_GE(l, 0.06 - 1e-12);
    }
  }
  EXPECT_EQ(whole, 1);
}

// A wall of two input edges (the top bends by 2.5° at (0.5, 0.26)): the vertex stays a node,
// and the two new sub-edges go one to each half.
TEST(MatchWallCounts, InputVerticesOnTheWallStay) {
  Dcel dcel = boundary_dcel({{0, 0}, {1, 0}, {0.956, 0.25}, {0.5, 0.26}, {0.044, 0.25}}, 0.05);
  const FaceId f = only_face(dcel);
  ASSERT_EQ(face_shape(dcel, f).corners.size(), 4u);
  ASSERT_EQ(side_counts(face_shape(dcel, f)), (std::vector<std::uint32_t>{20, 5, 18, 5}));
  match_wall_counts(dcel, 0.05);
  EXPECT_EQ(dcel.check_invariants(), "");
  EXPECT_EQ(side_counts(face_shape(dcel, f)), (std::vector<std::uint32_t>{20, 5, 20, 5}));
  int left = 0, right = 0;
  bool vertex_kept = false;
  dcel.traverse_face(f, [&](HalfedgeId h) {
    const Point2 q = dcel.point(dcel.origin(h));
    if (q.y < 0.25 || q.x == 0.956 || q.x == 0.044) return;  // the top's inner nodes only
    vertex_kept = vertex_kept || (q.x == 0.5 && q.y == 0.26);
    if (q.x > 0.5) ++right;
    if (q.x < 0.5) ++left;
  });
  EXPECT_TRUE(vertex_kept);
  EXPECT_EQ(left, 9);  // 10 sub-edges each side of the vertex
  EXPECT_EQ(right, 9);
}

// Axis-parallel boundaries are left alone (the orthogonal stations match already): even with
// counts that differ (10 against 14 here, set by hand), nothing changes; the same rectangle
// rotated gets its top matched.
TEST(MatchWallCounts, OrthogonalBoundaryUntouched) {
  const std::vector<Point2> box{{0, 0}, {1, 0}, {1, 0.25}, {0, 0.25}};
  BoundaryCounts counts;
  counts.counts = {{14, 3, 10, 3}};
  counts.total = 30;
  Dcel axis = make_boundary_dcel(polygon(box), counts);
  match_wall_counts(axis, 0.08);
  EXPECT_EQ(side_counts(face_shape(axis, only_face(axis))),
            (std::vector<std::uint32_t>{14, 3, 10, 3}));
  Dcel turned = make_boundary_dcel(polygon(rotated(box)), counts);
  match_wall_counts(turned, 0.08);
  EXPECT_EQ(side_counts(face_shape(turned, only_face(turned))),
            (std::vector<std::uint32_t>{14, 3, 14, 3}));
}

// The corridor it is for: the spiral at about 1e4 quads (a = sqrt(area / 1e4)). Without the
// matching its inner turns had a transition cluster in almost every piece: mean 0.9795
// (Gmsh's better setting 0.982), irregular share 0.055; with it 0.9839 and 0.038.
TEST(MatchWallCounts, SpiralCorridorAtTenThousandQuads) {
  const auto spiral = geometry::validate(geometry::read_polygon(std::string(QUADRA_TEST_DATA_DIR) +
                                                                "/spiral.poly.txt"))
                          .polygon;
  MeshOptions options;
  options.size = 0.0052952751175535445;
  options.threads = 1;
  const QualityReport q = mesh_quality(mesh_polygon(spiral, options).mesh);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_GE(q.scaled_jacobian.mean, 0.983);
  EXPECT_LE(q.irregular_fraction, 0.045);
}

// A ring round a lake (outer 96-gon of radius 0.5, hole a 64-gon of radius 0.35) at a = 0.003:
// the walls of the hole and the ray feet on the outer ring end the matched runs. Without the
// matching: mean 0.9941, irregular share 0.0136; with it 0.9985 and 0.0013.
TEST(MatchWallCounts, RingRoundALake) {
  geometry::RawPolygon raw{"<ring>", {}};
  for (auto [n, r, sign] : {std::tuple{96, 0.5, 1.0}, std::tuple{64, 0.35, -1.0}}) {
    geometry::RawRing ring;
    for (int k = 0; k < n; ++k) {
      const double t = sign * 2.0 * 3.141592653589793 * k / n;
      ring.points.push_back({0.5 + r * std::cos(t), 0.5 + r * std::sin(t)});
    }
    raw.rings.push_back(ring);
  }
  MeshOptions options;
  options.size = 0.003;
  const QualityReport q = mesh_quality(mesh_polygon(geometry::validate(raw).polygon, options).mesh);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_GE(q.scaled_jacobian.mean, 0.998);
  EXPECT_LE(q.irregular_fraction, 0.004);
}

}  // namespace
}  // namespace quadra::mesh
