// smooth: interior nodes only, validity kept, quality of distorted meshes improves.
#include "mesh/smoothing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "mesh/face_fill.hpp"
#include "mesh/fill_test_util.hpp"

namespace quadra::mesh {
namespace {

using testing::expect_valid_quad_mesh;
using testing::live_faces;
using testing::quality;

std::vector<Point2> square_ring(int n) {
  std::vector<Point2> ring;
  const double h = 1.0 / n;
  for (int i = 0; i < n; ++i) ring.push_back({i * h, 0.0});
  for (int i = 0; i < n; ++i) ring.push_back({1.0, i * h});
  for (int i = n; i > 0; --i) ring.push_back({i * h, 1.0});
  for (int i = n; i > 0; --i) ring.push_back({0.0, i * h});
  return ring;
}

bool all_convex(const Dcel& d) {
  for (FaceId f : live_faces(d)) {
    const auto p = face_points(d, f);
    if (!strictly_convex_quad(p[0], p[1], p[2], p[3])) return false;
  }
  return true;
}

/// Moves every interior node (id >= ring size) randomly by up to `amp`, keeping validity.
void perturb(Dcel& d, std::size_t ring_size, double amp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  for (std::uint32_t i = std::uint32_t(ring_size); i < d.node_capacity(); ++i) {
    const Point2 old = d.point(NodeId{i});
    for (int attempt = 0; attempt < 10; ++attempt) {
      d.set_point(NodeId{i}, {old.x + u(rng), old.y + u(rng)});
      if (all_convex(d)) break;
      d.set_point(NodeId{i}, old);
    }
  }
}

Dcel filled(const std::vector<Point2>& ring) {
  Dcel d = Dcel::from_rings({ring});
  fill_face(d, FaceId{0}, 1.0);
  return d;
}

TEST(Smoothing, PerturbedGridImprovesAndStaysValid) {
  const auto ring = square_ring(10);
  Dcel d = filled(ring);
  perturb(d, ring.size(), 0.04, 7);
  ASSERT_TRUE(all_convex(d));
  const auto [min0, mean0] = quality(d);
  smooth(d, 20);
  expect_valid_quad_mesh(d, ring);
  const auto [min1, mean1] = quality(d);
  RecordProperty("quality", std::to_string(min0) + "/" + std::to_string(mean0) + " -> " +
                                std::to_string(min1) + "/" + std::to_string(mean1));
  EXPECT_GT(min1, min0);
  EXPECT_GT(mean1, mean0 + 0.05) << "mean " << mean0 << " -> " << mean1;
  EXPECT_GT(min1, 0.8) << "min " << min0 << " -> " << min1;
}

TEST(Smoothing, PerfectGridStaysPerfect) {
  const auto ring = square_ring(6);
  Dcel d = filled(ring);
  smooth(d, 5);
  expect_valid_quad_mesh(d, ring);
  EXPECT_NEAR(quality(d).first, 1.0, 1e-12);
}

// Nodes whose quads are all rectangles are not due at first (smoothing.cpp); when a neighbour
// moves, their quads stop being rectangles and they must be visited: here the nodes two steps
// from the one perturbed node start on rectangles and must move too.
TEST(Smoothing, RectangleNodesNextToAMoveAreSmoothedToo) {
  const auto ring = square_ring(8);
  Dcel d = filled(ring);
  NodeId centre;
  for (std::uint32_t i = 0; i < d.node_capacity(); ++i) {
    const Point2 p = d.point(NodeId{i});
    if (std::abs(p.x - 0.5) < 1e-12 && std::abs(p.y - 0.5) < 1e-12) centre = NodeId{i};
  }
  ASSERT_TRUE(centre.valid());
  d.set_point(centre, {0.53, 0.52});
  const Dcel before = d;
  const auto [min0, mean0] = quality(d);
  smooth(d, 20);
  expect_valid_quad_mesh(d, ring);
  const auto [min1, mean1] = quality(d);
  EXPECT_GT(min1, min0);
  EXPECT_GT(mean1, mean0);
  int far_moved = 0;  // nodes at Chebyshev distance 2 grid steps from the centre
  for (std::uint32_t i = 0; i < d.node_capacity(); ++i) {
    const Point2 p = before.point(NodeId{i});
    const double dist = std::max(std::abs(p.x - 0.5), std::abs(p.y - 0.5));
    if (std::abs(dist - 0.25) < 1e-9 && d.point(NodeId{i}) != p) ++far_moved;
  }
  EXPECT_GT(far_moved, 0);
}

// A node whose quads all have scaled Jacobian >= 0.999 is not due in the first sweep
// (kDueBelow): a grid perturbed by 1/250 of its step everywhere (every quad ~0.9999) is left
// exactly as it is; one node pushed further out is due, and the nodes two steps from it, which
// share no quad with it, become due once its neighbours move.
TEST(Smoothing, NearlyRectangularNodesWaitForAMovingNeighbour) {
  const auto ring = square_ring(8);
  Dcel d = filled(ring);
  perturb(d, ring.size(), 0.0005, 3);
  ASSERT_GT(quality(d).first, 0.999);
  ASSERT_LT(quality(d).first, 1.0 - 1e-6);
  const Dcel before = d;
  smooth(d, 20);
  for (std::uint32_t i = 0; i < d.node_capacity(); ++i)
    EXPECT_EQ(d.point(NodeId{i}), before.point(NodeId{i})) << "node " << i;

  NodeId centre;
  for (std::uint32_t i = 0; i < d.node_capacity(); ++i) {
    const Point2 p = d.point(NodeId{i});
    if (std::abs(p.x - 0.5) < 0.01 && std::abs(p.y - 0.5) < 0.01) centre = NodeId{i};
  }
  ASSERT_TRUE(centre.valid());
  d.set_point(centre, {0.53, 0.52});
  const Dcel pushed = d;
  smooth(d, 20);
  expect_valid_quad_mesh(d, ring);
  int far_moved = 0;  // nodes about 2 grid steps (0.25) from the centre, Chebyshev distance
  for (std::uint32_t i = 0; i < d.node_capacity(); ++i) {
    const Point2 p = pushed.point(NodeId{i});
    const double dist = std::max(std::abs(p.x - 0.5), std::abs(p.y - 0.5));
    if (std::abs(dist - 0.25) < 0.01 && d.point(NodeId{i}) != p) ++far_moved;
  }
  EXPECT_GT(far_moved, 0) << "moves must make the nodes of the movers' quads due";
  EXPECT_GT(quality(d).first, quality(pushed).first);
}

TEST(Smoothing, FallbackMeshDoesNotGetWorse) {
  std::vector<Point2> ring;
  for (int i = 0; i < 40; ++i) {
    const double t = 2.0 * std::numbers::pi * i / 40;
    ring.push_back({std::cos(t), 0.5 * std::sin(t)});
  }
  Dcel d = filled(ring);
  const auto [min0, mean0] = quality(d);
  smooth(d, 10);
  expect_valid_quad_mesh(d, ring);
  const auto [min1, mean1] = quality(d);
  RecordProperty("quality", std::to_string(min0) + "/" + std::to_string(mean0) + " -> " +
                                std::to_string(min1) + "/" + std::to_string(mean1));
  EXPECT_GE(min1, min0);
  EXPECT_GE(mean1, mean0);
}

TEST(Smoothing, DeterministicAndBoundaryFixed) {
  const auto ring = square_ring(8);
  Dcel a = filled(ring), b = filled(ring);
  perturb(a, ring.size(), 0.05, 3);
  perturb(b, ring.size(), 0.05, 3);
  smooth(a, 7);
  smooth(b, 7);
  for (std::uint32_t i = 0; i < a.node_capacity(); ++i)
    ASSERT_EQ(a.point(NodeId{i}), b.point(NodeId{i}));
  expect_valid_quad_mesh(a, ring);
}

// One colour's nodes are smoothed on several threads: the same points for 1, 2 and 3 threads,
// and each still never lowers validity (all quads strictly convex, worst quality not lower).
// 40 x 40 cells: each colour has hundreds of nodes, enough to be shared between threads, and
// the 1681 nodes are set up on several threads too (kMinParallelSetup).
TEST(Smoothing, SameResultForAnyThreadCountAndStillValid) {
  const auto ring = square_ring(40);
  Dcel start = filled(ring);
  perturb(start, ring.size(), 0.004, 11);
  ASSERT_TRUE(all_convex(start));
  const auto [min0, mean0] = quality(start);
  std::vector<Dcel> out;
  for (int threads : {1, 2, 3}) {
    Dcel d = start;
    smooth(d, 20, threads);
    expect_valid_quad_mesh(d, ring);
    EXPECT_TRUE(all_convex(d)) << threads << " threads";
    const auto [min1, mean1] = quality(d);
    EXPECT_GE(min1, min0) << threads << " threads";
    EXPECT_GT(mean1, mean0) << threads << " threads";
    out.push_back(std::move(d));
  }
  for (std::size_t k = 1; k < out.size(); ++k)
    for (std::uint32_t i = 0; i < start.node_capacity(); ++i)
      ASSERT_EQ(out[0].point(NodeId{i}), out[k].point(NodeId{i})) << k + 1 << " threads";
}

// Every accepted move raises one sum of quad scores, and gains under kSettledGood (kSettledPoor
// next to a quad below 0.8) make no node due:
// the sweeps settle. On a perturbed 20 x 20 grid they stop before 200 sweeps (more allowed gives
// the same points), and 3 sweeps give a different, worse mesh (the cap is not what stops them).
TEST(Smoothing, SweepsSettleBeforeTheCap) {
  const auto ring = square_ring(20);
  Dcel start = filled(ring);
  perturb(start, ring.size(), 0.015, 5);
  ASSERT_TRUE(all_convex(start));
  Dcel few = start, settled = start, more = start;
  smooth(few, 3, 1);
  smooth(settled, 200, 1);
  smooth(more, 100000, 1);
  bool differs = false;
  for (std::uint32_t i = 0; i < start.node_capacity(); ++i) {
    ASSERT_EQ(settled.point(NodeId{i}), more.point(NodeId{i})) << "node " << i;
    differs = differs || few.point(NodeId{i}) != settled.point(NodeId{i});
  }
  EXPECT_TRUE(differs);
  EXPECT_GT(quality(settled).second, quality(few).second);
  EXPECT_GE(quality(settled).first, quality(few).first);
}

/// The ascent step's score (sum of s − 4 (0.8 − s)² below 0.8, else s, over the quads around p),
/// from the quads' scaled Jacobians computed by fill_plan's scaled_jacobian.
double ring_score(const Point2& p, const std::vector<Point2>& link) {
  double score = 0.0;
  const std::size_t quads = link.size() / 2;
  for (std::size_t j = 0; j < quads; ++j) {
    const double s =
        scaled_jacobian(p, link[2 * j], link[2 * j + 1], link[(2 * j + 2) % link.size()]);
    score += s < 0.8 ? s - 4.0 * (0.8 - s) * (0.8 - s) : s;
  }
  return score;
}

TEST(Smoothing, AscentGradientMatchesCentralDifferencesOfTheScore) {
  // Link rings of 4, 4, 5, 3 and 4 quads around a node off their centre, with quads from poor
  // (below 0.8: quad_score's steeper slope) to good, and smallest corners at P, A, B and C;
  // central differences with h = 1e-7 agree with the exact gradient to ~1e-9 away from ties.
  const std::vector<std::vector<Point2>> rings = {
      {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}},
      {{1.2, 0.1},
       {0.9, 1.3},
       {-0.2, 0.8},
       {-1.1, 1.0},
       {-0.9, -0.1},
       {-1.2, -0.8},
       {0.1, -1.1},
       {1.3, -0.9}},
      {{1, 0},
       {1.2, 0.9},
       {0.31, 0.95},
       {-0.4, 1.4},
       {-0.81, 0.59},
       {-1.4, -0.2},
       {-0.81, -0.59},
       {-0.3, -1.4},
       {0.31, -0.95},
       {1.2, -0.8}},
      {{1.0, 0.0}, {0.6, 1.4}, {-0.9, 0.9}, {-0.8, -0.7}, {0.7, -1.3}, {1.5, -0.6}},
      // quad 0's smallest corner is its far corner B_0 = (3, 3) (23°): that quad adds nothing
      {{1, 0}, {3, 3}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}},
  };
  const std::vector<Point2> nodes = {
      {0.13, -0.07}, {0.21, 0.11}, {-0.05, 0.02}, {0.1, 0.05}, {0.1, 0.05}};
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const std::vector<Point2>& link = rings[r];
    const Point2 p = nodes[r];
    const Point2 g = detail::smoothing_score_gradient(p, link);
    const double h = 1e-7;
    const double gx =
        (ring_score({p.x + h, p.y}, link) - ring_score({p.x - h, p.y}, link)) / (2 * h);
    const double gy =
        (ring_score({p.x, p.y + h}, link) - ring_score({p.x, p.y - h}, link)) / (2 * h);
    SCOPED_TRACE(r);
    EXPECT_GT(std::hypot(gx, gy), 1e-3);  // a real slope, not a flat spot
    EXPECT_NEAR(g.x, gx, 1e-5);
    EXPECT_NEAR(g.y, gy, 1e-5);
  }
  // Not a ring of three or more quads: NaN.
  EXPECT_TRUE(std::isnan(detail::smoothing_score_gradient({0, 0}, {{1, 0}, {0, 1}}).x));
}

/// Bitwise equality of two smoothing qualities (invalid ones: only that).
void expect_same_quality(const detail::SmoothingQuality& a, const detail::SmoothingQuality& b) {
  ASSERT_EQ(a.valid, b.valid);
  if (!a.valid) return;
  EXPECT_EQ(a.min_sj, b.min_sj);
  EXPECT_EQ(a.sum_sj, b.sum_sj);
  EXPECT_EQ(a.score, b.score);
}

TEST(Smoothing, PairedQualityIsTheSingleOneToTheBit) {
  // Random rings of 3 to 8 quads (a perturbed regular polygon of edge neighbours, the diagonal
  // ones pushed out so that every far corner is convex), positions inside, near and outside the
  // ring, and the degenerate ones where the exact predicate decides: P on the segment between
  // two edge neighbours (a straight corner), P on an edge neighbour. Each position in either
  // lane, with every rejection bound the sweeps use.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int valid = 0, invalid = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int quads = 3 + trial % 6;
    std::vector<Point2> link;
    const double pi = std::acos(-1.0);
    for (int j = 0; j < quads; ++j) {
      const double t = 2 * pi * (j + 0.15 * u(rng)) / quads, t2 = 2 * pi * (j + 0.5) / quads;
      link.push_back({std::cos(t) * (1 + 0.2 * u(rng)), std::sin(t) * (1 + 0.2 * u(rng))});
      link.push_back({std::cos(t2) * 2.5, std::sin(t2) * 2.5});
    }
    std::vector<Point2> points = {{0, 0}, {0.5 * u(rng), 0.5 * u(rng)}, {3 * u(rng), 3 * u(rng)}};
    const Point2 a0 = link[0], a1 = link[2];
    points.push_back({0.5 * (a0.x + a1.x), 0.5 * (a0.y + a1.y)});  // straight corner at P
    points.push_back(a0);                                          // P on A_0
    points.push_back({0.999 * a0.x, 0.999 * a0.y});
    for (double bound : {-double(INFINITY), 0.0, 0.5, 0.8}) {
      for (const Point2& p : points) {
        for (const Point2& q : points) {
          const auto pair = detail::smoothing_local_quality_pair(p, q, link, bound);
          SCOPED_TRACE(::testing::Message() << "trial " << trial << " p " << p.x << "," << p.y
                                            << " q " << q.x << "," << q.y << " bound " << bound);
          expect_same_quality(pair[0], detail::smoothing_local_quality(p, link, bound));
          expect_same_quality(pair[1], detail::smoothing_local_quality(q, link, bound));
          (pair[0].valid ? valid : invalid) += 1;
        }
      }
    }
  }
  // Both outcomes well represented (the comparison is not vacuous).
  EXPECT_GT(valid, 5000);
  EXPECT_GT(invalid, 5000);
  // The degenerate positions are decided exactly: a straight corner at P is not strictly convex.
  const std::vector<Point2> square = {{1, 0},  {1, 1},   {0, 1},  {-1, 1},
                                      {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
  EXPECT_FALSE(detail::smoothing_local_quality({0.5, 0.5}, square, -INFINITY).valid);
  EXPECT_FALSE(
      detail::smoothing_local_quality_pair({0, 0}, {0.5, 0.5}, square, -INFINITY)[1].valid);
  EXPECT_TRUE(detail::smoothing_local_quality_pair({0, 0}, {0.5, 0.5}, square, -INFINITY)[0].valid);
  EXPECT_EQ(detail::smoothing_local_quality({0, 0}, square, -INFINITY).min_sj, 1.0);
}

/// A random link ring of `quads` quads around the origin: 2·quads nodes at angles π·(j + jitter·u)
/// / quads, edge neighbours (even j) at radius 1 + edge_spread·u, diagonal ones at
/// diag_radius + diag_spread·u, u uniform in [−1, 1].
std::vector<Point2> random_link(std::mt19937& rng, int quads, double jitter, double edge_spread,
                                double diag_radius, double diag_spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double pi = std::acos(-1.0);
  std::vector<Point2> link;
  for (int j = 0; j < 2 * quads; ++j) {
    const double t = pi * (j + jitter * u(rng)) / quads;
    const double r = j % 2 == 0 ? 1.0 + edge_spread * u(rng) : diag_radius + diag_spread * u(rng);
    link.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return link;
}

TEST(Smoothing, AngleTargetIsTheMeanOfTheRotationsOntoTheBisectors) {
  // Against the rotation written with angles (Zhou & Shimada): P turned about each link vertex V
  // onto the bisector of the link polygon's angle at V, |P − V| kept; the mean of these. Convex
  // rings with P inside (inside every angle), angles at the edge neighbours near 180° and at the
  // diagonal ones near 90°: both of the code's bisector formulas, in both of its lanes.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double pi = std::acos(-1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const int quads = 3 + trial % 6;
    const std::vector<Point2> link = random_link(rng, quads, 0.2, 0.1, 1.6, 0.1);
    const Point2 p{0.3 * u(rng), 0.3 * u(rng)};
    const std::size_t n = link.size();
    double tx = 0.0, ty = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 v = link[i], next = link[(i + 1) % n], prev = link[(i + n - 1) % n];
      const double to_next = std::atan2(next.y - v.y, next.x - v.x);
      double angle = std::atan2(prev.y - v.y, prev.x - v.x) - to_next;  // from next to prev, CCW
      while (angle <= 0) angle += 2 * pi;
      const double bisector = to_next + angle / 2, r = std::hypot(p.x - v.x, p.y - v.y);
      tx += v.x + r * std::cos(bisector);
      ty += v.y + r * std::sin(bisector);
    }
    const Point2 t = detail::smoothing_angle_target(p, link);
    SCOPED_TRACE(trial);
    EXPECT_NEAR(t.x, tx / double(n), 1e-12);
    EXPECT_NEAR(t.y, ty / double(n), 1e-12);
  }
}

TEST(Smoothing, AngleTargetTwoAtATimeIsOneByOneToTheBit) {
  // Every branch of the bisector: rings with the diagonal neighbours pulled in or pushed out
  // (link angles from sharp to over 270° at the edge neighbours), P inside and far outside
  // the ring (P outside a vertex's angle flips the bisector).
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int quads = 3 + trial % 6;
    const std::vector<Point2> link = random_link(rng, quads, 0.3, 0.2, 1.2, 0.9);
    for (const Point2 p : {Point2{0.2 * u(rng), 0.2 * u(rng)}, Point2{3 * u(rng), 3 * u(rng)},
                           Point2{0.9 * u(rng), 0.9 * u(rng)}}) {
      Point2 one{}, two{};
      try {
        one = detail::smoothing_angle_target_one_by_one(p, link);
        two = detail::smoothing_angle_target(p, link);
      } catch (const std::invalid_argument&) {
        continue;  // a far corner not convex: not a ring smoothing visits
      }
      SCOPED_TRACE(trial);
      EXPECT_EQ(two.x, one.x);
      EXPECT_EQ(two.y, one.y);
      ++compared;
    }
  }
  EXPECT_GT(compared, 600);  // about 870: the rest have a far corner that is not convex
}

TEST(Smoothing, ZeroIterationsIsNoOp) {
  const auto ring = square_ring(4);
  Dcel d = filled(ring);
  perturb(d, ring.size(), 0.05, 1);
  const Dcel before = d;
  smooth(d, 0);
  for (std::uint32_t i = 0; i < d.node_capacity(); ++i)
    EXPECT_EQ(d.point(NodeId{i}), before.point(NodeId{i}));
}

}  // namespace
}  // namespace quadra::mesh
