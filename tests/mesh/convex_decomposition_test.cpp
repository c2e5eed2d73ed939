// Convex decomposition on every data polygon, on holes, and for speed and determinism.
#include "mesh/convex_decomposition.hpp"

#include <gtest/gtest.h>

#include "mesh/ring_support.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "geometry/polygon_io.hpp"
#include "geometry/polygon_measures.hpp"
#include "geometry/predicates.hpp"
#include "geometry/validate.hpp"
#include "mesh/boundary_subdivision.hpp"
#include "mesh/chord.hpp"

namespace quadra::mesh {
namespace {

using geometry::Polygon;

using test::ring;

/// Unit-ish square with two clockwise square holes.
Polygon square_with_two_holes() {
  Polygon p{ring({{0, 0}, {4, 0}, {4, 2}, {0, 2}}), {}};
  p.holes.push_back(ring({{0.5, 0.5}, {0.5, 1.5}, {1.5, 1.5}, {1.5, 0.5}}));
  p.holes.push_back(ring({{2.5, 0.7}, {2.9, 1.6}, {3.4, 0.6}}));
  return p;
}

/// Star-shaped "coastline": radius from a sum of random sines (seeded), n vertices.
Polygon coastline(std::size_t n) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> phase(0.0, 6.283185307179586);
  std::vector<double> ph(300);
  for (double& x : ph) x = phase(rng);
  std::vector<Point2> pts;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 6.283185307179586 * double(i) / double(n);
    double r = 1.0;
    for (std::size_t k = 1; k <= ph.size(); ++k)
      r += 0.35 / double(k) * std::sin(double(k) * t + ph[k - 1]);
    r = std::max(r, 0.05);
    pts.push_back({r * std::cos(t), r * std::sin(t)});
  }
  geometry::RawPolygon raw{"<coastline>", {geometry::RawRing{pts, {}}}};
  return geometry::validate(raw).polygon;
}

/// Distance of c.at from the line prev-next, relative to the coordinates' size.
double off_line(Point2 p, Point2 v, Point2 n) {
  const double dx = n.x - p.x, dy = n.y - p.y;
  const double len = std::hypot(dx, dy);
  return std::abs(dx * (v.y - p.y) - dy * (v.x - p.x)) / len;
}

/// Every property decompose_convex promises; returns the number of faces.
std::uint32_t check_decomposition(Dcel& d, double polygon_area, double a, const std::string& what) {
  EXPECT_EQ(d.check_invariants(), "") << what;
  auto line = d.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  double area = 0.0, scale = 0.0;
  for (std::uint32_t v = 0; v < d.node_capacity(); ++v)
    scale = std::max({scale, std::abs(d.point(NodeId{v}).x), std::abs(d.point(NodeId{v}).y)});
  std::uint32_t faces = 0, reflex = 0, odd = 0, inner = 0, far_off = 0;
  for (std::uint32_t fi = 0; fi < d.face_capacity(); ++fi) {
    const FaceId f{fi};
    if (d.is_removed(f)) continue;
    ++faces;
    inner += std::uint32_t(d.inner_cycles(f).size());
    const auto hs = d.face_halfedges(f);
    if (hs.size() % 2 != 0) ++odd;
    double twice = 0.0;
    for (HalfedgeId h : hs) {
      const Point2 p = d.point(d.origin(d.prev(h))), v = d.point(d.origin(h)),
                   n = d.point(d.target(h));
      twice += v.x * n.y - v.y * n.x;
      if (is_reflex_corner(d, h)) {
        ++reflex;
        ADD_FAILURE() << what << ": reflex corner at node " << d.origin(h).idx() << " (" << v.x
                      << ", " << v.y << ") in face " << fi;
      }
      // Flat-by-construction corners: exact orientation may be off by rounding only.
      const bool same_line = line[h] != kNoTag && line[h] == line[d.prev(h)];
      if (same_line && geometry::orientation(p, v, n) < 0 && off_line(p, v, n) > 1e-12 * scale)
        ++far_off;
    }
    area += 0.5 * twice;
  }
  EXPECT_EQ(reflex, 0u) << what;
  EXPECT_EQ(odd, 0u) << what;
  EXPECT_EQ(inner, 0u) << what;
  EXPECT_EQ(far_off, 0u) << what;
  EXPECT_NEAR(area, polygon_area, 1e-9 * polygon_area) << what;
  (void)a;
  return faces;
}

/// Subdivides (as subdivide_boundary, or with planned = true as the mesher does: plan_boundary,
/// stations on an orthogonal polygon), decomposes and checks; returns seconds spent in
/// decompose_convex.
double run(const Polygon& poly, double a, const std::string& what, std::uint32_t* faces = nullptr,
           bool planned = false) {
  Dcel d = make_boundary_dcel(poly, planned ? plan_boundary(poly, a) : subdivide_boundary(poly, a));
  MeshOptions opt;
  opt.size = a;
  const auto t0 = std::chrono::steady_clock::now();
  decompose_convex(d, opt);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::uint32_t nf = check_decomposition(d, geometry::signed_area(poly), a, what);
  if (faces) *faces = nf;
  return s;
}

std::vector<std::string> data_files() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(QUADRA_TEST_DATA_DIR)) {
    const std::string p = e.path().string();
    if (p.size() > 9 && p.ends_with(".poly.txt")) files.push_back(p);
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(DecomposeConvex, EveryDataPolygonAtTwoSizes) {
  const auto files = data_files();
  ASSERT_GE(files.size(), 13u);
  for (const auto& file : files) {
    const Polygon poly = geometry::load_polygon(file);
    const double area = geometry::signed_area(poly);
    for (double n : {1000.0, 10000.0}) {
      const double a = std::sqrt(area / n);
      std::uint32_t faces = 0;
      const double s = run(poly, a, file + " a=sqrt(area/" + std::to_string(int(n)) + ")", &faces);
      std::cout << "[decompose] " << std::filesystem::path(file).filename().string() << " n=" << n
                << " faces=" << faces << " time=" << s * 1e3 << " ms\n";
    }
  }
}

TEST(DecomposeConvex, SweepOfSizes) {
  // Coarse sizes (a above most edges) and fine ones: rounded chord sub-nodes once left a
  // reflex corner by a hair at norway n = 2e5; every size must give the same guarantees.
  for (const auto& file : data_files()) {
    const Polygon poly = geometry::load_polygon(file);
    const double area = geometry::signed_area(poly);
    for (double n : {20.0, 77.0, 300.0, 3000.0, 30000.0})
      run(poly, std::sqrt(area / n), file + " n=" + std::to_string(int(n)));
  }
  const Polygon norway = geometry::load_polygon(QUADRA_TEST_DATA_DIR "/norway.poly.txt");
  run(norway, std::sqrt(geometry::signed_area(norway) / 2e5), "norway n=2e5");
}

TEST(DecomposeConvex, ConvexPolygonGetsNoChord) {
  const Polygon sq{ring({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), {}};
  Dcel d = make_boundary_dcel(sq, subdivide_boundary(sq, 0.1));
  const auto before = d.num_edges();
  MeshOptions opt;
  opt.size = 0.1;
  decompose_convex(d, opt);
  EXPECT_EQ(d.num_edges(), before);
  EXPECT_EQ(d.num_faces(), 1u);
}

TEST(DecomposeConvex, SquareWithTwoHoles) {
  const Polygon p = square_with_two_holes();
  for (double a : {0.5, 0.2, 0.05, 0.013}) {
    std::uint32_t faces = 0;
    run(p, a, "two holes a=" + std::to_string(a), &faces);
    EXPECT_GE(faces, 2u);  // each hole needs at least its bridges plus a cut
  }
}

TEST(DecomposeConvex, GridRaysToTargetsOffTheStationsKeepEveryFaceEven) {
  // Integer floor plans with columns (a robustness campaign's finding: 28 of 280 random plans
  // failed): an axis-parallel ray from a column's corner to a Steiner target between stations
  // was counted one piece short of the pieces put on it, and left an odd face (exit 3 in fill).
  const Polygon hall{ring({{0, 0}, {100, 0}, {100, 40}, {75, 40}, {75, 80}, {0, 80}}),
                     {ring({{55, 25}, {55, 26}, {56, 26}, {56, 25}})}};
  for (double a : {0.58, 0.6, 1.0, 2.0})
    run(hall, a, "hall with a column a=" + std::to_string(a), nullptr, true);
  const Polygon plan{
      ring({{0, 0}, {80, 0}, {80, 50}, {0, 50}}),
      {ring({{14, 17}, {14, 20}, {17, 20}, {17, 17}}), ring({{3, 4}, {3, 6}, {5, 6}, {5, 4}}),
       ring({{11, 30}, {11, 33}, {14, 33}, {14, 30}}), ring({{6, 17}, {6, 18}, {7, 18}, {7, 17}})}};
  for (double a : {1.0, 0.7, 1.3})
    run(plan, a, "plan with four columns a=" + std::to_string(a), nullptr, true);
}

/// A square whose bottom side is an arc of 200 vertices bulging inwards (every one reflex, 0.005
/// apart) at a = 0.1: the chords from those reflex corners are graded from that end, their first
/// piece as long as the corner's shorter edge, so that the next corner of the run finds a
/// sub-node near it (docs/algorithms.md §2, "Graded chords"); with even pieces of about a they
/// went to a common far node, a fan of slivers.
TEST(DecomposeConvex, ChordsFromADenseRunAreGradedFromItsEnd) {
  std::vector<Point2> pts;
  const int n = 200;
  for (int i = 0; i <= n; ++i) {
    const double x = double(i) / n;
    pts.push_back({x, 0.05 * std::sin(3.141592653589793 * x)});
  }
  pts.push_back({1.0, 1.0});
  pts.push_back({0.0, 1.0});
  const Polygon p =
      geometry::validate(geometry::RawPolygon{"<arc>", {geometry::RawRing{pts, {}}}}).polygon;
  const double a = 0.1;
  Dcel d = make_boundary_dcel(p, subdivide_boundary(p, a));
  MeshOptions opt;
  opt.size = a;
  decompose_convex(d, opt);
  check_decomposition(d, geometry::signed_area(p), a, "dense arc");
  // First pieces of the chords from the arc's reflex corners (to a node that is not an input
  // vertex), over the arc's spacing h.
  std::vector<double> first;
  const auto is_input = [&](Point2 q) { return std::find(pts.begin(), pts.end(), q) != pts.end(); };
  for (std::uint32_t hi = 0; hi < d.halfedge_capacity(); ++hi) {
    const HalfedgeId h{hi};
    if (d.is_removed(h)) continue;
    const Point2 from = d.point(d.origin(h)), to = d.point(d.target(h));
    if (!is_input(from) || is_input(to) || from.y <= 0.0 || from.y >= 1.0) continue;
    first.push_back(std::hypot(to.x - from.x, to.y - from.y) / 0.005);
  }
  ASSERT_GE(first.size(), 20u);
  std::sort(first.begin(), first.end());
  EXPECT_LT(first[first.size() / 2], 1.5) << "median first piece / h";
}

TEST(DecomposeConvex, LShapeOneChordFromTheReflexCorner) {
  const Polygon l = geometry::load_polygon(QUADRA_TEST_DATA_DIR "/lshape.poly.txt");
  Dcel d = make_boundary_dcel(l, subdivide_boundary(l, 0.1));
  MeshOptions opt;
  opt.size = 0.1;
  decompose_convex(d, opt);
  EXPECT_EQ(d.num_faces(), 2u);
  check_decomposition(d, 0.75, 0.1, "lshape");
}

TEST(DecomposeConvex, Deterministic) {
  const Polygon poly = geometry::load_polygon(QUADRA_TEST_DATA_DIR "/randsimple1000.poly.txt");
  const double a = std::sqrt(geometry::signed_area(poly) / 10000.0);
  MeshOptions opt;
  opt.size = a;
  Dcel d1 = make_boundary_dcel(poly, subdivide_boundary(poly, a));
  Dcel d2 = make_boundary_dcel(poly, subdivide_boundary(poly, a));
  decompose_convex(d1, opt);
  decompose_convex(d2, opt);
  ASSERT_EQ(d1.node_capacity(), d2.node_capacity());
  ASSERT_EQ(d1.halfedge_capacity(), d2.halfedge_capacity());
  for (std::uint32_t v = 0; v < d1.node_capacity(); ++v)
    ASSERT_EQ(d1.point(NodeId{v}), d2.point(NodeId{v}));
  for (std::uint32_t h = 0; h < d1.halfedge_capacity(); ++h)
    ASSERT_EQ(d1.next(HalfedgeId{h}), d2.next(HalfedgeId{h}));
}

#ifdef QUADRA_SANITIZED_TESTS
constexpr double kSlowdown = 5.0;  // ASan + UBSan make this code 3-5x slower
#else
constexpr double kSlowdown = 1.0;
#endif

TEST(DecomposeConvex, CoastlineOf10000VerticesIsFast) {
  const Polygon poly = coastline(10000);
  const double area = geometry::signed_area(poly);
  for (double n : {1e4, 1e5}) {
    const double a = std::sqrt(area / n);
    std::uint32_t faces = 0;
    const double s = run(poly, a, "coastline10000", &faces);
    std::cout << "[decompose] coastline10000 reflex=" << geometry::reflex_count(poly) << " n=" << n
              << " faces=" << faces << " time=" << s * 1e3 << " ms\n";
    EXPECT_LT(s, 3.0 * kSlowdown);  // loose bound for a shared machine; times are printed
  }
}

TEST(DecomposeConvex, NorwayIsFast) {
  const Polygon poly = geometry::load_polygon(QUADRA_TEST_DATA_DIR "/norway.poly.txt");
  const double area = geometry::signed_area(poly);
  for (double n : {1e4, 1e5}) {
    std::uint32_t faces = 0;
    const double s = run(poly, std::sqrt(area / n), "norway", &faces);
    std::cout << "[decompose] norway n=" << n << " faces=" << faces << " time=" << s * 1e3
              << " ms\n";
    EXPECT_LT(s, 3.0 * kSlowdown);
  }
}

/// Chords added by decompose_convex: per construction line id (chord_line_id), the chord's
/// interior half-edges (boundary ones carry a ring tag).
std::map<std::uint32_t, std::vector<HalfedgeId>> chords_by_line(Dcel& d) {
  auto ring_of = d.halfedge_attribute<std::uint32_t>(kRingAttribute, kNoTag);
  auto line = d.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  std::map<std::uint32_t, std::vector<HalfedgeId>> out;
  for (std::uint32_t hi = 0; hi < d.halfedge_capacity(); ++hi) {
    const HalfedgeId h{hi};
    if (d.is_removed(h) || ring_of[h] != kNoTag) continue;
    if (d.face_of(h) == kOuter) continue;
    out[line[h]].push_back(h);
  }
  return out;
}

/// Decomposition of a data polygon at a with plan_boundary (as the pipeline does).
Dcel decompose_file(const std::string& file, double a, Polygon* out = nullptr) {
  const Polygon poly = geometry::load_polygon(file);
  Dcel d = make_boundary_dcel(poly, plan_boundary(poly, a));
  MeshOptions opt;
  opt.size = a;
  decompose_convex(d, opt);
  check_decomposition(d, geometry::signed_area(poly), a, file);
  if (out) *out = poly;
  return d;
}

TEST(DecomposeConvex, DiagonalsChosenAtTheLShapesAndCombsReflexCorners) {
  {
    // L-shape: one chord from the reflex vertex (0.5, 0.5) along the extension of an
    // incident edge; the code picks the vertical one, down to (0.5, 0).
    Dcel d = decompose_file(QUADRA_TEST_DATA_DIR "/lshape.poly.txt", 0.05);
    EXPECT_EQ(d.num_faces(), 2u);
    const auto chords = chords_by_line(d);
    ASSERT_EQ(chords.size(), 1u);
    const auto& hs = chords.begin()->second;
    ASSERT_FALSE(hs.empty());
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (HalfedgeId h : hs) {
      const Point2 p = d.point(d.origin(h)), q = d.point(d.target(h));
      EXPECT_EQ(p.x, q.x) << "chord piece not vertical";  // axis-parallel, exactly
      for (Point2 v : {p, q})
        xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y),
        ymax = std::max(ymax, v.y);
    }
    EXPECT_EQ(xmin, 0.5);
    EXPECT_EQ(xmax, 0.5);
    EXPECT_EQ(ymin, 0.0);          // ends at (0.5, 0)
    EXPECT_EQ(ymax, 0.5);          // starts at the reflex vertex (0.5, 0.5)
    EXPECT_EQ(hs.size() % 2, 0u);  // both directions of every chord piece
  }
  {
    // Comb: every chord axis-parallel, every face a rectangle (4 strict corners, all 90°).
    Polygon poly;
    const std::string file = QUADRA_TEST_DATA_DIR "/comb10.poly.txt";
    const Polygon p0 = geometry::load_polygon(file);
    const double a = std::sqrt(geometry::signed_area(p0) / 1e4);
    Dcel d = decompose_file(file, a, &poly);
    const auto chords = chords_by_line(d);
    EXPECT_GE(chords.size(), 1u);
    for (const auto& [id, hs] : chords)
      for (HalfedgeId h : hs) {
        const Point2 p = d.point(d.origin(h)), q = d.point(d.target(h));
        EXPECT_TRUE(p.x == q.x || p.y == q.y)
            << "chord " << id << " piece (" << p.x << ", " << p.y << ") -> (" << q.x << ", " << q.y
            << ") is not axis-parallel";
      }
    std::uint32_t faces = 0;
    for (std::uint32_t fi = 0; fi < d.face_capacity(); ++fi) {
      const FaceId f{fi};
      if (d.is_removed(f)) continue;
      ++faces;
      std::uint32_t strict = 0;
      for (HalfedgeId h : d.face_halfedges(f)) {
        const Point2 p = d.point(d.origin(d.prev(h))), v = d.point(d.origin(h)),
                     n = d.point(d.target(h));
        if (geometry::orientation(p, v, n) == 0) continue;
        ++strict;
        const double dp = (p.x - v.x) * (n.x - v.x) + (p.y - v.y) * (n.y - v.y);
        EXPECT_EQ(dp, 0.0) << "face " << fi << ": corner at (" << v.x << ", " << v.y
                           << ") is not a right angle";
      }
      EXPECT_EQ(strict, 4u) << "face " << fi << " is not a rectangle";
    }
    EXPECT_GE(faces, 2u);
  }
}

TEST(DecomposeConvex, RejectsBadSize) {
  const Polygon sq{ring({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), {}};
  Dcel d = make_boundary_dcel(sq, subdivide_boundary(sq, 0.1));
  EXPECT_THROW(decompose_convex(d, MeshOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace quadra::mesh
