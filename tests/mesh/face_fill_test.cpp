// fill_face: structured grids, templates, the ring fallback, random convex faces, errors.
#include "mesh/face_fill.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "geometry/polygon_io.hpp"
#include "geometry/validate.hpp"
#include "mesh/chord.hpp"
#include "mesh/fill_test_util.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

using testing::expect_valid_quad_mesh;
using testing::live_faces;
using testing::quality;

/// Builds the single face, fills it, checks it; returns the mesh.
Dcel fill(const std::vector<Point2>& ring) {
  Dcel d = Dcel::from_rings({ring});
  fill_face(d, FaceId{0}, 1.0);
  expect_valid_quad_mesh(d, ring);
  return d;
}

/// Polygon through the corners with the given number of sub-edges per side (exact when the
/// side is axis-parallel or its lattice steps are integers).
std::vector<Point2> subdivided(const std::vector<Point2>& corners, const std::vector<int>& counts) {
  std::vector<Point2> ring;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Point2 a = corners[i], b = corners[(i + 1) % corners.size()];
    for (int k = 0; k < counts[i]; ++k) {
      const double n = counts[i];  // (a (n - k) + b k) / n: exact for lattice points
      auto at = [&](double u, double v) { return u == v ? u : (u * (n - k) + v * k) / n; };
      ring.push_back({at(a.x, b.x), at(a.y, b.y)});
    }
  }
  return ring;
}

std::vector<Point2> rectangle(double w, double h, int n, int m) {
  return subdivided({{0, 0}, {w, 0}, {w, h}, {0, h}}, {n, m, n, m});
}

std::vector<Point2> regular(int n, double r = 1.0) {
  std::vector<Point2> ring;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    ring.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return ring;
}

TEST(FaceFill, StrictlyConvexQuadIsLeftAlone) {
  const Dcel d = fill({{0, 0}, {1, 0}, {1.2, 1}, {0, 0.8}});
  EXPECT_EQ(d.num_faces(), 1u);
  EXPECT_EQ(d.num_nodes(), 4u);
}

TEST(FaceFill, NumericallyFlatQuadCornerIsSplit) {
  // strictly convex exactly, but a corner of 180° − 1e-10°: filled by the ring (5 quads)
  const Dcel d = fill({{0, 0}, {1, 0}, {2, 1e-12}, {0, 1}});
  EXPECT_EQ(d.num_faces(), 5u);
  EXPECT_GT(quality(d).first, 1e-3);
}

TEST(FaceFill, SquareWith8And12NodesIsAGrid) {
  EXPECT_EQ(fill(rectangle(2, 2, 2, 2)).num_faces(), 4u);
  const Dcel d = fill(rectangle(3, 3, 3, 3));
  EXPECT_EQ(d.num_faces(), 9u);
  EXPECT_NEAR(quality(d).first, 1.0, 1e-12);
}

TEST(FaceFill, RectanglesAreStructuredWithUnitJacobian) {
  for (auto [n, m] : {std::pair{1, 5}, {2, 3}, {7, 3}, {4, 9}, {20, 30}, {1, 1}}) {
    const auto ring = rectangle(3.0, 1.7, n, m);
    Dcel d = Dcel::from_rings({ring});
    EXPECT_TRUE(is_structured_patch(d, FaceId{0}));
    fill_face(d, FaceId{0}, 0.1);
    expect_valid_quad_mesh(d, ring);
    EXPECT_EQ(d.num_faces(), std::uint32_t(n * m)) << n << "x" << m;
    EXPECT_NEAR(quality(d).first, 1.0, 1e-9) << n << "x" << m;
  }
}

TEST(FaceFill, DistortedQuadLikePatchIsStructured) {
  const auto ring = subdivided({{0, 0}, {12, 0}, {10, 8}, {-2, 14}}, {6, 4, 6, 4});
  Dcel d = Dcel::from_rings({ring});
  EXPECT_TRUE(is_structured_patch(d, FaceId{0}));
  fill_face(d, FaceId{0}, 1.0);
  expect_valid_quad_mesh(d, ring);
  EXPECT_EQ(d.num_faces(), 24u);
}

TEST(FaceFill, UnequalOppositeSidesIsNotStructured) {
  const Dcel d = Dcel::from_rings({rectangle(1, 1, 2, 2)});
  EXPECT_TRUE(is_structured_patch(d, FaceId{0}));
  const Dcel e = Dcel::from_rings({subdivided({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {3, 1, 1, 1})});
  EXPECT_FALSE(is_structured_patch(e, FaceId{0}));
}

TEST(FaceFill, TriangleWithFlatMidpointsGetsThreeQuads) {
  const Dcel d = fill({{0, 0}, {1, 0}, {2, 0}, {1, 1}, {0, 2}, {0, 1}});
  EXPECT_EQ(d.num_faces(), 3u);
}

TEST(FaceFill, TriangleWithBulgingSideNodes) {
  fill({{0, 0}, {1, -0.1}, {2, 0}, {1.1, 1.1}, {0, 2}, {-0.1, 1}});
}

TEST(FaceFill, TriangleWithOneFlatNodeOfFour) {
  fill({{0, 0}, {2, 0}, {1, 1}, {0, 2}});  // (2,0)-(0,2) side carries a flat node
}

TEST(FaceFill, TriangleWithLongFlatRuns) {
  // 3 corners and 9 flat nodes on each side (30 nodes).
  const auto ring = subdivided({{0, 0}, {10, 0}, {0, 10}}, {10, 10, 10});
  fill(ring);
  fill(subdivided({{0, 0}, {30, 0}, {0, 10}}, {30, 10, 10}));
}

TEST(FaceFill, Hexagons) {
  fill(regular(6));
  fill({{0, 0}, {4, 0}, {5, 1}, {4, 2}, {0, 2}, {-0.2, 1}});
  fill({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}});  // 1x2 strip
}

TEST(FaceFill, EightAndTenNodeFaces) {
  fill(regular(8));
  fill(regular(10));
  fill(subdivided({{0, 0}, {3, 0}, {3, 1}, {0, 1}}, {3, 1, 3, 1}));
  fill(subdivided({{0, 0}, {4, 0}, {4, 1}, {0, 1}}, {4, 1, 4, 1}));
  fill({{0, 0}, {2, 0}, {4, 0}, {5, 2}, {4, 4}, {2, 4}, {0, 4}, {-1, 2}});
  fill({{0, 0}, {2, 0}, {4, 0}, {6, 0}, {7, 2}, {6, 4}, {3, 5}, {0, 4}, {-1, 3}, {-1, 1}});
  // pentagon-like: 5 corners and an exact flat midpoint on each side
  fill({{0, 0}, {2, 0}, {4, 0}, {5, 2}, {6, 4}, {4, 6}, {2, 8}, {0, 6}, {-2, 4}, {-1, 2}});
}

TEST(FaceFill, RegularPolygonsUpTo100Nodes) {
  for (int k = 2; k <= 50; ++k) {
    SCOPED_TRACE(2 * k);
    fill(regular(2 * k, 3.0));
  }
}

TEST(FaceFill, ThinSlivers) {
  fill(rectangle(1e4, 1.0, 6, 1));
  fill({{0, 0}, {5e3, -0.5}, {1e4, 0}, {1e4, 1}, {5e3, 1.5}, {0, 1}});
  fill({{0, 0}, {1e4, 0}, {1e4 + 1, 0.5}, {1e4, 1}, {0, 1}, {-1, 0.5}});
  fill(subdivided({{0, 0}, {10000, 0}, {0, 1}}, {10, 1, 1}));
}

/// Fuzz finding (mesh, 2026-12-15): a thin triangle 59 ulps wide with a flat node on its short
/// side, near 2^22. The circle variants, sized by the nearest node, leave the face; the scaled
/// copy keeps the flat node flat. The copy with the flat node pushed out fills it.
TEST(FaceFill, ThinTriangleWithAFlatNodeAtTheCoordinatesPrecision) {
  const double x = 4194303.9999975464, u = std::ldexp(1.0, -31);  // the ulp there
  fill({{x, x}, {x - 29 * u, x}, {x - 59 * u, x}, {x, x - 7275 * u}});
}

TEST(FaceFill, VeryUnequalSideCounts) {
  fill(subdivided({{0, 0}, {8, 0}, {8, 8}, {0, 8}}, {1, 1, 1, 7}));
  fill(subdivided({{0, 0}, {16, 0}, {16, 16}, {0, 16}}, {1, 1, 1, 15}));
  fill(subdivided({{0, 0}, {20, 0}, {20, 2}, {0, 2}}, {20, 2, 4, 2}));
}

/// Random convex lattice polygon (hull of random integer points, scaled so each edge has
/// lattice points), with random flat nodes inserted, an even total. Exact coordinates.
std::vector<Point2> random_convex_with_flats(std::mt19937& rng) {
  std::uniform_int_distribution<int> coord(-50, 50), npts(3, 12);
  std::vector<std::pair<long, long>> pts;
  for (int i = 0, n = npts(rng); i < n; ++i) pts.emplace_back(coord(rng), coord(rng));
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  auto cross = [](auto o, auto a, auto b) {
    return (a.first - o.first) * (b.second - o.second) -
           (a.second - o.second) * (b.first - o.first);
  };
  std::vector<std::pair<long, long>> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k > 0 ? k - 1 : 0);
  if (hull.size() < 3) return {};
  const long scale = 12;  // every edge then has >= 11 interior lattice points
  std::uniform_int_distribution<int> flats(0, 4);
  std::vector<int> count(hull.size());
  int total = 0;
  for (auto& c : count) total += (c = flats(rng)) + 1;
  if (total % 2 != 0) ++count[0];
  std::vector<Point2> ring;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto a = hull[i], b = hull[(i + 1) % hull.size()];
    const long dx = (b.first - a.first) * scale, dy = (b.second - a.second) * scale;
    const long g = std::gcd(std::abs(dx), std::abs(dy));
    std::vector<long> steps(g - 1);
    std::iota(steps.begin(), steps.end(), 1);
    std::shuffle(steps.begin(), steps.end(), rng);
    steps.resize(std::min<std::size_t>(count[i], steps.size()));
    std::sort(steps.begin(), steps.end());
    ring.push_back({double(a.first * scale), double(a.second * scale)});
    for (long s : steps)
      ring.push_back({double(a.first * scale + dx / g * s), double(a.second * scale + dy / g * s)});
  }
  return ring;
}

TEST(FaceFill, ThousandRandomConvexFacesWithFlatNodes) {
  std::mt19937 rng(20240611);
  int filled = 0;
  while (filled < 1000) {
    const auto ring = random_convex_with_flats(rng);
    if (ring.size() < 4 || ring.size() % 2 != 0) continue;
    SCOPED_TRACE("case " + std::to_string(filled) + ", " + std::to_string(ring.size()) + " nodes");
    try {
      fill(ring);
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what() << " ring size " << ring.size() << ": " << [&] {
        std::string out;
        for (const Point2& p : ring) out += std::to_string(p.x) + "," + std::to_string(p.y) + " ";
        return out;
      }();
      return;
    }
    if (::testing::Test::HasFatalFailure()) return;
    ++filled;
  }
}

/// fill_growth of f's plan (deferred and not) against the records apply_face_fill adds.
void expect_growth_is_exact(const std::vector<Point2>& ring) {
  Dcel d = Dcel::from_rings({ring});
  const auto line = d.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  const FaceFill deferred = plan_face_fill(d, FaceId{0}, line, true);
  const FaceFill fill = plan_face_fill(d, FaceId{0}, line);
  const FillGrowth g = fill_growth(fill), gd = fill_growth(deferred);
  EXPECT_EQ(deferred.kind == FaceFill::Kind::kDeferred, fill.kind == FaceFill::Kind::kStructured);
  EXPECT_EQ(gd.nodes, g.nodes);
  EXPECT_EQ(gd.halfedges, g.halfedges);
  EXPECT_EQ(gd.faces, g.faces);
  const std::uint32_t nodes = d.node_capacity(), halfedges = d.halfedge_capacity(),
                      faces = d.face_capacity();
  apply_face_fill(d, FaceId{0}, fill);
  EXPECT_EQ(d.node_capacity() - nodes, g.nodes);
  EXPECT_EQ(d.halfedge_capacity() - halfedges, g.halfedges);
  EXPECT_EQ(d.face_capacity() - faces, g.faces);
}

// The fill reserves the dcel from these counts (peak memory), so they must be exact.
TEST(FaceFill, GrowthCountsTheRecordsAdded) {
  {
    SCOPED_TRACE("grid");
    expect_growth_is_exact(rectangle(3.0, 2.0, 6, 4));
  }
  {
    SCOPED_TRACE("quad");
    expect_growth_is_exact({{0, 0}, {1, 0}, {1.2, 1}, {0, 0.8}});
  }
  for (int n : {6, 8, 10, 40, 100}) {
    SCOPED_TRACE(std::to_string(n) + "-gon");
    expect_growth_is_exact(regular(n));
  }
  std::mt19937 rng(20261217);
  for (int k = 0; k < 200;) {
    const auto ring = random_convex_with_flats(rng);
    if (ring.size() < 4 || ring.size() % 2 != 0) continue;
    SCOPED_TRACE("random " + std::to_string(k++));
    expect_growth_is_exact(ring);
  }
}

TEST(FaceFill, DeferredGridFromTheRingIsThePlanOfTheFace) {
  // fill_all_faces defers the structured patches' grids and makes them later from the rings
  // alone (plan_deferred_grid): the same plan as planning the face at once, point for point.
  const std::vector<std::vector<Point2>> rings = {
      rectangle(3.0, 2.0, 6, 4),
      subdivided({{0, 0}, {4, 0.5}, {3.6, 3}, {-0.3, 2.4}}, {7, 5, 7, 5}),
      subdivided({{0, 0}, {2, 0}, {2.5, 1}, {0.5, 1.5}}, {1, 3, 1, 3}),
  };
  for (std::size_t r = 0; r < rings.size(); ++r) {
    SCOPED_TRACE(r);
    Dcel d = Dcel::from_rings({rings[r]});
    const auto line = d.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
    const FaceFill deferred = plan_face_fill(d, FaceId{0}, line, true);
    ASSERT_EQ(deferred.kind, FaceFill::Kind::kDeferred);
    const FaceFill direct = plan_face_fill(d, FaceId{0}, line, false);
    const FaceFill later = plan_deferred_grid(FaceId{0}, face_points(d, FaceId{0}));
    EXPECT_EQ(later.kind, FaceFill::Kind::kStructured);
    EXPECT_EQ(later.kind, direct.kind);
    EXPECT_EQ(later.n, deferred.n);
    EXPECT_EQ(later.m, deferred.m);
    EXPECT_EQ(later.plan.points, direct.plan.points);
    EXPECT_EQ(later.plan.quads, direct.plan.quads);
    EXPECT_EQ(later.plan.num_boundary, direct.plan.num_boundary);
  }
  // A ring that is not a structured patch is refused, naming the face.
  try {
    (void)plan_deferred_grid(FaceId{7}, regular(10));
    FAIL() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("face 7"), std::string::npos) << e.what();
  }
}

TEST(FaceFill, LargeStructuredGridIsFast) {
  const auto ring = rectangle(1.0, 1.0, 300, 200);
  Dcel d = Dcel::from_rings({ring});
  fill_face(d, FaceId{0}, 0.01);
  EXPECT_EQ(d.num_faces(), 60000u);
  EXPECT_EQ(d.check_invariants(), "");
}

TEST(FaceFill, StarShapedFaceWithSlightlyReflexChordNodes) {
  // From the pipeline: a chord's rounded sub-nodes make nodes reflex by one rounding error.
  fill({{0.5, 0.34999999999999998},
        {0.5, 0.40000000000000002},
        {0.5, 0.45000000000000001},
        {0.5, 0.5},
        {0.46153846153846156, 0.46250000000000002},
        {0.42307692307692307, 0.42499999999999999},
        {0.38461538461538464, 0.38750000000000001},
        {0.34615384615384615, 0.34999999999999998},
        {0.39743589743589747, 0.34999999999999998},
        {0.44871794871794873, 0.34999999999999998}});
}

TEST(FaceFill, RejectsOddAndReflexFaces) {
  Dcel odd = Dcel::from_rings({{{0, 0}, {1, 0}, {2, 0}, {1, 1}, {0, 1}}});
  EXPECT_THROW(fill_face(odd, FaceId{0}, 1.0), std::logic_error);
  Dcel reflex =
      Dcel::from_rings({{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 0.5}, {1, 3}, {0, 3}}});
  try {
    fill_face(reflex, FaceId{0}, 1.0);
    FAIL() << "reflex face accepted";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("face 0"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("(1, 0.5)"), std::string::npos);
  }
}

}  // namespace
// A six-node face with three nearly collinear boundary nodes (a lake's 179.4° vertex between
// two sub-nodes of its edges): every template had to use that vertex as a quad corner (scaled
// Jacobian 0.011); the ring fallback splits it and is taken. Whole mesh at a = 0.007.
TEST(FaceFill, PoorTemplateGivesWayToTheFallback) {
  const auto polygon =
      geometry::validate(geometry::read_polygon(std::string(QUADRA_TEST_SOURCE_DIR) +
                                                "/data/good/island_two_lakes.poly.txt"))
          .polygon;
  MeshOptions options;
  options.size = 0.007;
  const QualityReport q = mesh_quality(mesh_polygon(polygon, options).mesh);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_GE(q.scaled_jacobian.min, 0.3);
}

}  // namespace quadra::mesh
