// Regression tests for what fuzz_mesh (tests/fuzz/mesh_fuzzer.cpp) found; the inputs are in
// tests/fuzz/corpus/mesh/finding-*. docs/robustness.md, "Fuzzing", tells the story of each.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "geometry/input_error.hpp"
#include "geometry/validate.hpp"
#include "mesh/boundary_subdivision.hpp"
#include "mesh/mesh_guarantees.hpp"
#include "mesh/quad_mesher.hpp"

namespace quadra::mesh {
namespace {

using geometry::Point2;

/// The validated polygon of an outer ring and holes.
geometry::Polygon polygon(const std::vector<Point2>& ring,
                          const std::vector<std::vector<Point2>>& holes = {}) {
  geometry::RawPolygon raw;
  raw.source = "<fuzz finding>";
  raw.rings.push_back({ring, std::vector<std::uint32_t>(ring.size(), 0)});
  for (const auto& hole : holes)
    raw.rings.push_back({hole, std::vector<std::uint32_t>(hole.size(), 0)});
  return geometry::validate(raw).polygon;
}

std::string refusal(const geometry::Polygon& p, double a) {
  MeshOptions opt;
  opt.size = a;
  opt.smooth = false;
  try {
    const QuadMesh m = mesh_polygon(p, opt).mesh;
    const std::string problem = test::check_guarantees(m, p);
    return problem.empty() ? "" : "invalid mesh: " + problem;
  } catch (const geometry::InputError& e) {
    return e.what();
  }
}

/// refusal() of the ring moved by (-offset, -offset): the same shape near the origin, where the
/// doubles are denser (the precision findings must mesh there).
std::string refusal_near_origin(const std::vector<Point2>& ring, double offset, double a) {
  std::vector<Point2> moved;
  for (const Point2& p : ring) moved.push_back({p.x - offset, p.y - offset});
  return refusal(polygon(moved), a);
}

// finding-offset-area-rounding: a quadrilateral of 6e-6 (an int16 grid times 2^-32) offset by
// 16384, where doubles are 3.6e-12 apart. The mesh was valid; the fuzzer's area check demanded
// 1e-9 relative agreement, which boundary sub-nodes rounded to that grid cannot give. The check
// now allows the perimeter times that rounding (tests/mesh/mesh_guarantees.hpp).
TEST(MeshFuzzRegression, SmallPolygonFarFromTheOrigin) {
  const double f = std::ldexp(1.0, -32), o = 16384.0;
  const geometry::Polygon p = polygon(
      {{o, o}, {-2460 * f + o, -1 * f + o}, {2659 * f + o, 12800 * f + o}, {23040 * f + o, o}});
  const double a = 25500 * f / 10;  // the finding's size: extent / (1 + 9)
  for (double size : {a, a / 4, a * 4}) EXPECT_EQ(refusal(p, size), "") << size;
}

// finding-size-below-precision: a triangle 7 ulps tall at 2^32 (doubles 2^-20 apart there),
// meshed at a = extent / 8 < 1 ulp. Boundary sub-nodes rounded onto one another and
// make_boundary_dcel threw std::invalid_argument ("two boundary nodes coincide": quadra exited 3,
// internal error). Now such sizes are refused up front, naming the precision.
TEST(MeshFuzzRegression, SizeBelowThePrecisionOfTheCoordinates) {
  const double o = std::ldexp(1.0, 32), u = std::ldexp(1.0, -20);
  const geometry::Polygon p = polygon({{o, o}, {o + 3 * u, o + 4 * u}, {o, o + 7 * u}});
  EXPECT_EQ(refusal(p, 7 * u / 8),
            "element size a = 8.34465e-07 is below the precision of the coordinates: at |x| or "
            "|y| = 4.29497e+09 doubles are 9.53674e-07 apart, and a must be at least 1024 times "
            "that (0.000976562); use a larger size or move the polygon nearer the origin");
  // The same shape near the origin meshes.
  const geometry::Polygon q = polygon({{0, 0}, {3 * u, 4 * u}, {0, 7 * u}});
  EXPECT_EQ(refusal(q, 7 * u / 8), "");
}

// The other road to coinciding sub-nodes (counts too large for an edge's length) is an
// InputError naming the ring and edge, not std::invalid_argument.
TEST(MeshFuzzRegression, CoincidingSubdivisionPointsNameTheEdge) {
  const double e = std::ldexp(1.0, -40);  // 4096 ulps of 1
  const geometry::Polygon p = polygon({{1, 1}, {1 + e, 1}, {2, 2}, {1, 2}});
  BoundaryCounts counts;
  counts.counts = {{8192, 1, 1, 2}};
  counts.total = 8196;
  try {
    make_boundary_dcel(p, counts);
    FAIL() << "expected a refusal";
  } catch (const geometry::InputError& err) {
    const std::string m = err.what();
    EXPECT_EQ(m.rfind("ring 0 (outer) edge 0: boundary subdivision point ", 0), 0u) << m;
    EXPECT_NE(m.find(" of 8192 at (1"), std::string::npos) << m;
    EXPECT_NE(m.find("coincides with another boundary point (the element size is too small for "
                     "the precision of the coordinates there)"),
              std::string::npos)
        << m;
  }
}

// Findings tests/fuzz/corpus/mesh/finding-sliver-ulp-fill{,-2}: thin wedges offset by 16384
// (doubles 1.8e-12 to 3.6e-12 apart) whose tips, at a = extent / 45 and extent / 10, would
// hold quads only one or two ulps high. They used to reach fill_face and throw logic_error
// (exit 3); the size check now refuses them up front, naming the vertex and the figures.
TEST(MeshFuzzRegression, SliverAtTheCoordinatesPrecisionIsRefused) {
  const double f = std::ldexp(1.0, -32), o = 16384.0;
  const geometry::Polygon p =
      polygon({{o, o}, {-2460 * f + o, -1 * f + o}, {2659 * f + o, o}, {36 * f + o, o}});
  const std::string m = refusal(p, 5119 * f / 45);
  EXPECT_EQ(m.rfind("ring 0 (outer) vertex 1 at (16383.999999427237, 16383.999999999767): its "
                    "corner of 0.0121 degrees is too sharp for the precision of the coordinates "
                    "at a = 2.65e-08: the quads in it would be 1.54 ulps (1.82e-12) high, below 8",
                    0),
            0u)
      << m;
  const geometry::Polygon q =
      polygon({{64 * f + o, o}, {25600 * f + o, -10 * f + o}, {25599 * f + o, 10 * f + o}, {o, o}});
  const std::string m2 = refusal(q, 25600 * f / 10);
  EXPECT_NE(m2.find("degrees is too sharp for the precision of the coordinates"), std::string::npos)
      << m2;
}

// Finding of the 2026-12-15 run (tests/fuzz/corpus/mesh/finding-thin-triangle-flat-node): two
// triangles meeting at a vertex, offset by 2^22 (doubles 4.7e-10 apart), meshed at a = its extent.
// A thin face 59 ulps wide with a flat node failed fill_face's ring fallback (logic_error); the
// fallback now also tries a scaled copy with flat nodes pushed out
// (FaceFill.ThinTriangleWithAFlatNodeAtTheCoordinatesPrecision).
TEST(MeshFuzzRegression, TwoTrianglesAtAVertexFarFromTheOrigin) {
  const double f = std::ldexp(1.0, -32), o = 4194304.0;
  auto at = [&](double x, double y) { return Point2{x * f + o, y * f + o}; };
  const geometry::Polygon p = polygon({at(-10657, -10538), at(-10538, -2346), at(15318, -10538),
                                       at(-10538, -10538), at(-10538, -25088)});
  EXPECT_EQ(refusal(p, (15318.0 + 10657.0) * f), "");
}

// Findings of the second 2026-12-15 run (tests/fuzz/corpus/mesh/finding-needle-{1,2}): needles
// with an apex of 0.0017° and 0.005° (aspect 3e8 and 1e4) near the origin. Every chord across a
// needle is nearly parallel to its sides, and a first rule for well-conditioned chords (a least
// angle) refused them all, leaving the whole needle to the ring fallback, which failed; chords
// are now judged by their distance from other nodes, in ulps.
TEST(MeshFuzzRegression, NeedlesAreSplitAcross) {
  EXPECT_EQ(refusal(polygon({{-32768, 3}, {0, -1}, {-1, -1}}), 32768.0 / 46), "");
  EXPECT_EQ(refusal(polygon({{0, 0}, {0, -1}, {-1, -12545}}), 12545.0 / 10), "");
}

// Finding of the 2026-12-17 run (tests/fuzz/corpus/mesh/finding-slit-ulp): a slit of 2e-5°
// into an octagon offset by 16384 (doubles 3.6e-12 apart), at a = extent / 45. No chord from its
// end that leaves both angles under 180° is representable, and decompose_convex threw
// logic_error (exit 3). The size check now refuses it, naming the vertex; near the origin the
// same polygon is meshed.
TEST(MeshFuzzRegression, SlitAtTheCoordinatesPrecisionIsRefused) {
  const std::vector<Point2> ring = {
      {16383.999999940395, 16383.999997666338}, {16383.999997725943, 16383.999992599944},
      {16383.999997725943, 16383.999997725943}, {16384.000000008382, 16383.999997733394},
      {16383.99999772571, 16383.999997725943},  {16383.99999770592, 16383.999997725943},
      {16384.000000050524, 16384.00000312901},  {16384.000005364418, 16384.0}};
  const double a = 2.339792748292287e-07;
  const std::string m = refusal(polygon(ring), a);
  EXPECT_EQ(m.rfind("ring 0 (outer) vertex 3 at (16384.000000008382, 16383.999997733394): its "
                    "reflex corner, a slit of 1.91e-05 degrees, is too narrow for the precision "
                    "of the coordinates at a = 2.34e-07",
                    0),
            0u)
      << m;
  EXPECT_EQ(refusal_near_origin(ring, 16384.0, a), "");
}

// Mesh fuzzer run 10 (tests/fuzz/corpus/mesh/finding-slit-16ulps): a slit of 11.6° near 2^22, 15.8
// ulps wide one element from its end, passed the 8-ulp rule and decompose_convex found no chord
// (logic_error, exit 3). Slits are now held to 32 ulps; the same polygon near the origin is meshed.
TEST(MeshFuzzRegression, SlitOfSixteenUlpsIsRefused) {
  const std::vector<Point2> ring = {{4194303.999997519, 4194303.99999751},
                                    {4194303.9999975464, 4194303.9999975464},
                                    {4194303.999997554, 4194303.9999975106},
                                    {4194303.9999975464, 4194304.000000061},
                                    {4194304.0, 4194304.0},
                                    {4194304.0, 4194303.999997529}};
  const double a = 2.550426870584488e-06;
  const std::string m = refusal(polygon(ring), a);
  EXPECT_EQ(m.rfind("ring 0 (outer) vertex 2 at (4194303.9999975539, 4194303.9999975106): its "
                    "reflex corner, a slit of 11.6 degrees, is too narrow",
                    0),
            0u)
      << m;
  EXPECT_NE(m.find("15.8 ulps"), std::string::npos) << m;
  EXPECT_EQ(refusal_near_origin(ring, 4194304.0, a), "");
}

// Mesh fuzzer run 10 (tests/fuzz/corpus/mesh/finding-vertex-near-edge): a reflex vertex near 32768
// half an ulp from an edge it is not on (the polygon does not cross itself) left decompose_convex
// without a chord (logic_error, exit 3). check_narrow_gaps refuses it, naming the vertex and the
// edge; near the origin it is meshed.
TEST(MeshFuzzRegression, VertexHalfAnUlpFromAnEdgeIsRefused) {
  const std::vector<Point2> ring = {{32768.00000005937, 32768.00000011921},
                                    {32768.000000000466, 32768.0},
                                    {32768.0, 32768.0},
                                    {32767.999999999767, 32768.00000011898},
                                    {32767.999999999767, 32767.999999999767},
                                    {32768.00000363565, 32768.00000119209}};
  const double a = 8.868008125119093e-08;
  const std::string m = refusal(polygon(ring), a);
  EXPECT_EQ(m.rfind("ring 0 (outer) vertex 1 at (32768.000000000466, 32768) is 0.5 ulps (7.28e-12) "
                    "from ring 0 (outer) edge 4, closer than 8",
                    0),
            0u)
      << m;
  EXPECT_EQ(refusal_near_origin(ring, 32768.0, a), "");
}

// The same wedge near the origin (doubles 1e-26 apart there) is meshed validly.
TEST(MeshFuzzRegression, TheSameSliverNearTheOriginIsMeshed) {
  const double f = std::ldexp(1.0, -32);
  const geometry::Polygon p = polygon({{0, 0}, {-2460 * f, -1 * f}, {2659 * f, 0}, {36 * f, 0}});
  EXPECT_EQ(refusal(p, 5119 * f / 45), "");
}

// Finding of the 2026-12-17 run 11 (tests/fuzz/corpus/mesh/finding-ray-at-a-bridge): a thin
// triangular hole joined to the outer ring by a bridge. A reflex corner sees only the bridge,
// whose two sides both belong to its face; the ray's target was put on the far side, whose
// wedge does not hold the corner, and decompose_convex threw "no valid chord" (exit 3). The
// target now goes on the side that has the corner on its left.
TEST(MeshFuzzRegression, RayThatHitsABridgeToAHole) {
  const geometry::Polygon p = polygon({{0.0, 2.5033950805664062e-06},
                                       {3.862194716930389e-06, 1.0747462511062622e-06},
                                       {-1.1801254004240036e-05, -1.5253666788339615e-05},
                                       {2.4586915969848633e-07, 4.656612873077393e-10},
                                       {0.0, 0.0},
                                       {-8.224975317716599e-06, -4.754401743412018e-07},
                                       {0.0, 1.1920928955078125e-07}},
                                      {{{8.707866072654724e-08, 1.9073486328125e-06},
                                        {1.1995434761047363e-06, -4.656612873077393e-10},
                                        {1.261010766029358e-06, 4.6566128730773926e-09}}});
  for (double a : {1.775706186890602e-05, 1.775706186890602e-06, 2e-7})
    EXPECT_EQ(refusal(p, a), "") << a;
}

// Findings of run 11 (tests/fuzz/corpus/mesh/finding-strip-64ulps, finding-strip-2): faces 64
// ulps high near 32768 (doubles 3.6e-12 apart below it, 7.3e-12 above), one a strip of 72 nodes
// between two needle tips, one a needle triangle with a flat node. Every inner copy of the ring
// fallback either collapsed (the circles, sized by the nearest node, are a few ulps across) or
// kept the sides' flat runs (180° corners, or a ladder whose ends cannot close), and fill_face
// threw (exit 3). The fallback now also tries copies whose flat runs bulge out towards their
// sides (bulged_copy). Each polygon at sizes that failed and at neighbours of them.
TEST(MeshFuzzRegression, StripsSixtyFourUlpsHighAreFilled) {
  const std::vector<Point2> strip = {{32768.00000005937, 32768.00000011921},
                                     {32768.000000000466, 32767.99999994901},
                                     {32767.999999999767, 32767.999999999767},
                                     {32767.99999320507, 32767.999999999767},
                                     {32767.99999357667, 32768.0},
                                     {32768.0, 32768.0}};
  for (double a : {1.713575329631567e-07, 1e-7, 3e-7, 1e-6})
    EXPECT_EQ(refusal(polygon(strip), a), "") << a;
  const std::vector<Point2> needle = {{32768.000002145534, 32767.999999999767},
                                      {32768.0, 32768.0},
                                      {32767.999999999767, 32767.999999999534},
                                      {32767.999999999767, 32767.999999999767},
                                      {32767.999999999767, 32768.00000256137}};
  for (double a : {6.248379444203726e-08, 3e-8, 1e-7, 3e-7})
    EXPECT_EQ(refusal(polygon(needle), a), "") << a;
}

// Findings of run 12 (tests/fuzz/corpus/mesh/finding-slit-end-near-wall-{1,2}): slits of 0.09°
// and 0.12° whose ends lie 64 and 128 ulps from a wall, near 32768 and 4096. A chord from a
// slit's end must stay within the slit's angle of its bisector, and where that cone meets the
// wall it is a fraction of an ulp wide: decompose_convex found no chord (logic_error, exit 3).
// check_narrow_gaps now refuses both, naming the vertex and the edge; near the origin they mesh.
TEST(MeshFuzzRegression, SlitEndsNearAWallAreRefused) {
  const std::vector<Point2> first = {{32767.999999999767, 32767.999999999767},
                                     {32767.999999999767, 32768.000000834465},
                                     {32768.00000000023, 32768.00000628363},
                                     {32768.00000604568, 32768.000003845664},
                                     {32768.00000572228, 32768.00000002235},
                                     {32768.00000655651, 32768.00000000023},
                                     {32768.0, 32768.000000074506},
                                     {32768.0000057444, 32768.0},
                                     {32768.000000085216, 32768.0}};
  const double a1 = 5.463953129947186e-07;
  std::string m = refusal(polygon(first), a1);
  EXPECT_NE(m.find("ring 0 (outer) vertex 6 at (32768, 32768.000000074506): its reflex corner, "
                   "a slit of 0.0941 degrees, ends 2.33e-10"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("from ring 0 (outer) edge 0"), std::string::npos) << m;
  EXPECT_EQ(refusal_near_origin(first, 32768.0, a1), "");
  const std::vector<Point2> second = {{4096.0, 4096.0},
                                      {4096.000000954606, 4096.000000000233},
                                      {4096.0, 4095.999999999767},
                                      {4095.999999999767, 4096.000000000233},
                                      {4096.0000000006985, 4096.000002387911},
                                      {4096.0000057816505, 4096.000000013271}};
  const double a2 = 1.4454708434641361e-06;
  m = refusal(polygon(second), a2);
  EXPECT_NE(m.find("vertex 0 at (4096, 4096): its reflex corner, a slit of 0.118 degrees"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("from ring 0 (outer) edge 2"), std::string::npos) << m;
  EXPECT_EQ(refusal_near_origin(second, 4096.0, a2), "");
}

// The one input of the thin-strip stress (tests/fuzz/make_thin_strips.py seed 1, case 98) that the
// ring fallback cannot fill: a strip 64 ulps high near 2^22 whose sides have 30 and 32 segments
// between two 0.1° tips. No fill of doubles was found; a face that thin is refused as beyond the
// coordinates' precision (exit 1, naming its place) instead of failing as a bug. Near the origin
// the same strip is meshed.
TEST(MeshFuzzRegression, FaceTooThinForThePrecisionIsRefused) {
  const std::vector<Point2> strip = {{4194304.0, 4194304.0},
                                     {4194303.9985958217, 4194304.0},
                                     {4194303.998562049, 4194303.9999999404},
                                     {4194304.00005902, 4194303.9999999404}};
  const double a = 4.680594729705188e-05;
  const std::string m = refusal(polygon(strip), a);
  EXPECT_NE(m.find("the polygon is too thin near (4194303.99930442"), std::string::npos) << m;
  EXPECT_NE(m.find("ulps (9.31e-10) across, and no strictly convex quads of doubles fill it"),
            std::string::npos)
      << m;
  EXPECT_EQ(refusal_near_origin(strip, 4194304.0, a), "");
}

}  // namespace
}  // namespace quadra::mesh
