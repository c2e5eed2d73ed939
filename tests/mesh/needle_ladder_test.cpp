// cut_needle: the ladder of 2-segment rungs and the kite at a needle's tip; the mesher on
// needles of 1°, 5° and 15°: one quad keeps the tip's angle, every other is good.
#include "mesh/needle_ladder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/validate.hpp"
#include "mesh/fill_plan.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

/// Isosceles needle: base from (0, -h) to (0, h), tip at (10, 0), h from the tip angle (deg).
std::array<Point2, 3> needle(double tip_deg) {
  const double h = 10.0 * std::tan(0.5 * tip_deg * kDegree);
  return {Point2{0.0, -h}, Point2{10.0, 0.0}, Point2{0.0, h}};
}

/// The needle's ring with each long side in `side` sub-edges and the base in `base`.
std::vector<Point2> needle_ring(double tip_deg, int side, int base) {
  const auto v = needle(tip_deg);
  std::vector<Point2> ring;
  auto run = [&](Point2 p, Point2 q, int m) {
    for (int k = 0; k < m; ++k)
      ring.push_back({p.x + (q.x - p.x) * k / m, p.y + (q.y - p.y) * k / m});
  };
  run(v[0], v[1], side);
  run(v[1], v[2], side);
  run(v[2], v[0], base);
  return ring;
}

/// Smallest interior angle of quad q of the dcel, degrees.
double min_angle_deg(const Dcel& d, FaceId f) {
  std::vector<Point2> p;
  for (HalfedgeId h : d.face_halfedges(f)) p.push_back(d.point(d.origin(h)));
  double lo = 360.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 a = p[(i + p.size() - 1) % p.size()], b = p[i], c = p[(i + 1) % p.size()];
    const double u = std::atan2(a.y - b.y, a.x - b.x), w = std::atan2(c.y - b.y, c.x - b.x);
    double ang = (u - w) / kDegree;
    if (ang < 0) ang += 360.0;
    lo = std::min(lo, ang);
  }
  return lo;
}

// A 3° needle, sides of 12 sub-edges of length 10/12, base of 2: rungs at k = 2 … 11 (all
// under 1.5 a, at right angles to the axis), so 9 ladder hexagons, the kite's 3 quads and the
// rest (p11, p12, base, q12, q11, c11: 6 nodes) — 13 faces, all even; only the tip quad has
// an angle under 40°, and it is the tip's 3°.
TEST(NeedleLadder, CutsTheLadderAndTheKite) {
  const double a = 10.0 / 12.0;
  Dcel d = Dcel::from_rings({needle_ring(3.0, 12, 2)});
  const FaceId f{0};
  ASSERT_TRUE(cut_needle(d, f, face_shape(d, f), a));
  std::size_t faces = 0, quads = 0, hexagons = 0, sharp = 0;
  for (std::uint32_t k = 0; k < d.face_capacity(); ++k) {
    const FaceId g{k};
    if (d.is_removed(g) || g == kOuter) continue;
    ++faces;
    const std::uint32_t size = d.face_size(g);
    EXPECT_EQ(size % 2, 0u) << "face " << k;
    quads += size == 4;
    hexagons += size == 6;
    if (size == 4 && min_angle_deg(d, g) < 40.0) {
      ++sharp;
      EXPECT_NEAR(min_angle_deg(d, g), 3.0, 1e-9);
    }
  }
  EXPECT_EQ(faces, 13u);
  EXPECT_EQ(quads, 3u);
  EXPECT_EQ(hexagons, 10u);  // 9 between rungs, and the rest beyond rung 11
  EXPECT_EQ(sharp, 1u);
  EXPECT_EQ(f.idx(), 0u);
  EXPECT_EQ(d.face_size(f), 6u) << "f is the rest of the face";
}

TEST(NeedleLadder, LeavesAFaceWithoutASharpCornerAlone) {
  Dcel d = Dcel::from_rings({needle_ring(40.0, 6, 2)});
  const std::uint32_t before = d.face_capacity();
  EXPECT_FALSE(cut_needle(d, FaceId{0}, face_shape(d, FaceId{0}), 1.0));
  EXPECT_EQ(d.face_capacity(), before);
}

// A needle wider than 1.5 a two nodes from its tip gets no rung, hence no cut.
TEST(NeedleLadder, NoRungFitsAWideNeedle) {
  Dcel d = Dcel::from_rings({needle_ring(20.0, 6, 4)});
  const double a = 0.3;  // the rung at k = 2 is about 2 · 3.4 · tan(10°) = 1.19 long: over 1.5 a
  EXPECT_FALSE(cut_needle(d, FaceId{0}, face_shape(d, FaceId{0}), a));
}

geometry::Polygon polygon_of(const std::array<Point2, 3>& v) {
  geometry::RawPolygon raw;
  raw.rings.push_back({{v.begin(), v.end()}, std::vector<std::uint32_t>(3, 0)});
  return geometry::validate(raw).polygon;
}

class MeshedNeedle : public ::testing::TestWithParam<double> {};

// The whole mesher on the needle at a = 0.25 (40 elements along a side): the worst quad is the
// tip's, exactly sin(tip angle) (its corner at the tip is fixed), and it is the only quad under
// 0.4. (Before the ladder, the 1° needle had 19 quads under 0.5, 7 of them under 0.025 along
// its bisector. The next worst now are at the base, 0.46 on the 1° needle, whose base is one
// sub-edge of 0.7 a between corners of 89.5°.)
TEST_P(MeshedNeedle, OnlyTheTipQuadIsSharp) {
  const double tip = GetParam();
  MeshOptions opt;
  opt.size = 0.25;
  opt.threads = 1;
  const QuadMesh m = mesh_polygon(polygon_of(needle(tip)), opt).mesh;
  std::size_t below = 0;
  double worst = 1.0;
  for (const auto& q : m.quads) {
    const double sj =
        quad_quality({m.nodes[q[0]], m.nodes[q[1]], m.nodes[q[2]], m.nodes[q[3]]}).scaled_jacobian;
    worst = std::min(worst, sj);
    below += sj < 0.4;
  }
  EXPECT_NEAR(worst, std::sin(tip * kDegree), 1e-9) << tip << "°";
  EXPECT_EQ(below, 1u) << tip << "°";
}

INSTANTIATE_TEST_SUITE_P(TipAngles, MeshedNeedle, ::testing::Values(1.0, 5.0, 15.0));

}  // namespace
}  // namespace quadra::mesh
