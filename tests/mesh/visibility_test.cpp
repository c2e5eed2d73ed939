// EdgeIndex against every edge: cast_ray's nearest hit, whatever the pieces the ray is searched
// in, and segment_has_clearance's decision, whatever shortcut spares its square roots.
#include "mesh/visibility.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "geometry/predicates.hpp"
#include "mesh/polygon_generators.hpp"

namespace quadra::mesh {
namespace {

/// A wavy ring of n vertices (r = 1 + 0.2 sin 5θ + 0.05 sin 17θ): 5 lobes, so rays from its
/// nodes hit the ring near and far.
std::vector<Point2> wavy_ring(int n) {
  std::vector<Point2> ring;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    const double r = 1.0 + 0.2 * std::sin(5.0 * t) + 0.05 * std::sin(17.0 * t);
    ring.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return ring;
}

/// The first edge the ray hits, by testing every edge as cast_ray tests one (the least
/// (t, edge) with t in (0, max_t]), or nothing.
std::optional<RayHit> every_edge_hit(const Dcel& d, Point2 o, Point2 dir, NodeId origin,
                                     double max_t) {
  const double norm = std::hypot(dir.x, dir.y);
  const Point2 u{dir.x / norm, dir.y / norm};
  std::optional<RayHit> best;
  for (std::uint32_t e = 0; 2 * e < d.halfedge_capacity(); ++e) {
    const HalfedgeId h{2 * e}, t{2 * e + 1};
    if (d.origin(h) == origin || d.origin(t) == origin) continue;
    const Point2 a = d.point(d.origin(h)), b = d.point(d.origin(t));
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double den = u.x * ey - u.y * ex;
    if (den == 0.0) continue;
    const double wx = a.x - o.x, wy = a.y - o.y;
    const double tr = (wx * ey - wy * ex) / den;
    const double se = (wx * u.y - wy * u.x) / den;
    if (tr <= 0.0 || se < 0.0 || se > 1.0 || tr > max_t) continue;
    if (!best || tr < best->t_ray) best = RayHit{h, tr, se};
  }
  return best;
}

TEST(EdgeIndex, CastRayFindsTheNearestHitOfEveryEdge) {
  const std::vector<Point2> ring = wavy_ring(20000);
  const Dcel d = Dcel::from_rings({ring});
  const EdgeIndex index(d);
  std::mt19937_64 rng(7);
  auto u = [&] { return test::unit_double(rng); };
  const double max_t = 3.0;  // about the ring's diagonal
  int hits = 0, far = 0;
  for (int k = 0; k < 400; ++k) {
    const NodeId origin{std::uint32_t(rng() % ring.size())};
    const double angle = 2.0 * std::numbers::pi * u();
    const Point2 dir{std::cos(angle), std::sin(angle)};
    const Point2 o = d.point(origin);
    const auto got = index.cast_ray(o, dir, origin, max_t);
    const auto want = every_edge_hit(d, o, dir, origin, max_t);
    ASSERT_EQ(got.has_value(), want.has_value()) << "ray " << k;
    if (!got) continue;
    ++hits;
    if (want->t_ray > max_t / 16.0) ++far;
    EXPECT_EQ(got->t_ray, want->t_ray) << "ray " << k;
    EXPECT_EQ(got->s_edge, want->s_edge) << "ray " << k;
    EXPECT_EQ(got->halfedge.idx() / 2, want->halfedge.idx() / 2) << "ray " << k;
  }
  // Rays into the ring and out of it, and among those in, long ones across a lobe or more.
  EXPECT_GT(hits, 100);
  EXPECT_GT(far, 20);
}

/// Distance from p to the segment [a, b] as segment_has_clearance's reference measures it.
double point_segment_hypot(Point2 p, Point2 a, Point2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
  double t = len2 > 0.0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * ex), p.y - (a.y + t * ey));
}

/// The least distance between [p, q] and an edge not at np or nq (hypot of the nearest offset
/// over the four endpoint-to-segment pairs, every edge tested).
double least_distance(const Dcel& d, Point2 p, Point2 q, NodeId np, NodeId nq) {
  double least = INFINITY;
  for (std::uint32_t e = 0; 2 * e < d.halfedge_capacity(); ++e) {
    const NodeId a = d.origin(HalfedgeId{2 * e}), b = d.origin(HalfedgeId{2 * e + 1});
    if (a == np || b == np || a == nq || b == nq) continue;
    const Point2 pa = d.point(a), pb = d.point(b);
    least = std::min({least, point_segment_hypot(pa, p, q), point_segment_hypot(pb, p, q),
                      point_segment_hypot(p, pa, pb), point_segment_hypot(q, pa, pb)});
  }
  return least;
}

// The clearance test decides as the distances' hypot does, to the last bit: a chord between two
// nodes of the ring is clear of an edge at distance D for the clearance D itself and not for the
// next double above it.
TEST(EdgeIndex, SegmentClearanceDecidesAsTheDistancesHypot) {
  const std::vector<Point2> ring = wavy_ring(2000);
  const Dcel d = Dcel::from_rings({ring});
  const EdgeIndex index(d);
  std::mt19937_64 rng(11);
  for (int k = 0; k < 300; ++k) {
    const NodeId np{std::uint32_t(rng() % ring.size())};
    const NodeId nq{std::uint32_t((np.idx() + 2 + rng() % 40) % ring.size())};
    const Point2 p = d.point(np), q = d.point(nq);
    const double least = least_distance(d, p, q, np, nq);
    ASSERT_TRUE(least > 0.0 && std::isfinite(least)) << "chord " << k;
    EXPECT_TRUE(index.segment_has_clearance(p, q, np, nq, least)) << "chord " << k;
    EXPECT_FALSE(index.segment_has_clearance(p, q, np, nq, std::nextafter(least, INFINITY)))
        << "chord " << k;
    EXPECT_TRUE(index.segment_has_clearance(p, q, np, nq, 0.5 * least)) << "chord " << k;
    EXPECT_FALSE(index.segment_has_clearance(p, q, np, nq, 2.0 * least)) << "chord " << k;
  }
}

/// Whether [p, q] meets an edge not at np or nq, every edge tested (segment_clear's reference).
bool meets_an_edge(const Dcel& d, Point2 p, Point2 q, NodeId np, NodeId nq) {
  for (std::uint32_t e = 0; 2 * e < d.halfedge_capacity(); ++e) {
    const NodeId a = d.origin(HalfedgeId{2 * e}), b = d.origin(HalfedgeId{2 * e + 1});
    if (a == np || b == np || a == nq || b == nq) continue;
    if (geometry::segments_intersect(p, q, d.point(a), d.point(b))) return true;
  }
  return false;
}

// Long diagonal chords, whose queries go piece by piece (more than 32 mean edge lengths across
// in both directions): both tests decide as every edge does, crossing chords and clear ones.
TEST(EdgeIndex, LongChordsAreTestedAgainstEveryEdge) {
  const std::vector<Point2> ring = wavy_ring(4000);
  const Dcel d = Dcel::from_rings({ring});
  const EdgeIndex index(d);
  double mean = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 a = ring[i], b = ring[(i + 1) % ring.size()];
    mean += std::hypot(b.x - a.x, b.y - a.y) / double(ring.size());
  }
  std::mt19937_64 rng(13);
  int long_clear = 0, long_crossing = 0;
  for (int k = 0; k < 400; ++k) {
    const NodeId np{std::uint32_t(rng() % ring.size())};
    const NodeId nq{std::uint32_t((np.idx() + 2 + rng() % 1500) % ring.size())};
    const Point2 p = d.point(np), q = d.point(nq);
    const bool crossing = meets_an_edge(d, p, q, np, nq);
    ASSERT_EQ(index.segment_clear(p, q, np, nq), !crossing) << "chord " << k;
    const bool is_long = std::min(std::abs(q.x - p.x), std::abs(q.y - p.y)) > 64.0 * mean;
    if (crossing) {
      long_crossing += is_long;
      continue;
    }
    const double least = least_distance(d, p, q, np, nq);
    EXPECT_TRUE(index.segment_has_clearance(p, q, np, nq, least)) << "chord " << k;
    EXPECT_FALSE(index.segment_has_clearance(p, q, np, nq, std::nextafter(least, INFINITY)))
        << "chord " << k;
    long_clear += is_long;
  }
  EXPECT_GT(long_clear, 10);
  EXPECT_GT(long_crossing, 10);
}

}  // namespace
}  // namespace quadra::mesh
