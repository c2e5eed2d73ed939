// Fill-plan helpers: exact predicates, scaled Jacobian, templates, TFI, the ring fallback.
#include "mesh/fill_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "mesh/quad_templates.hpp"
#include "mesh/ring_fan_fill.hpp"
#include "mesh/structured_fill.hpp"

namespace quadra::mesh {
namespace {

TEST(FillPlan, ExactOrientationOnNearlyCollinearPoints) {
  EXPECT_EQ(exact_orientation({0, 0}, {1, 0}, {2, 0}), 0);
  EXPECT_EQ(exact_orientation({0, 0}, {1, 0}, {0.5, 1e-300}), 1);
  EXPECT_EQ(exact_orientation({0.1, 0.1}, {0.2, 0.2}, {0.3, 0.3}), 0);  // all on y = x
  EXPECT_EQ(exact_orientation({0.1, 0.3}, {0.2, 0.6}, {0.3, 0.9}), 1);  // rounding: not 0
  const double e = std::nextafter(1.0, 2.0);
  EXPECT_EQ(exact_orientation({0, 0}, {1, 1}, {e, 1}), -1);
  EXPECT_TRUE(strictly_between({0, 0}, {1, 1}, {2, 2}));
  EXPECT_FALSE(strictly_between({0, 0}, {3, 3}, {2, 2}));
}

TEST(FillPlan, ScaledJacobian) {
  EXPECT_DOUBLE_EQ(scaled_jacobian({0, 0}, {2, 0}, {2, 1}, {0, 1}), 1.0);
  EXPECT_NEAR(scaled_jacobian({0, 0}, {1, 0}, {2, 1}, {1, 1}), std::sqrt(0.5), 1e-15);
  EXPECT_LT(scaled_jacobian({0, 0}, {2, 0}, {0.5, 0.5}, {0, 2}), 0.0);
  EXPECT_FALSE(strictly_convex_quad({0, 0}, {1, 0}, {2, 0}, {1, 1}));  // 180° corner
}

TEST(FillPlan, RingFallbackValidOnRegularAndFlatRuns) {
  for (int n = 4; n <= 100; n += 2) {
    std::vector<Point2> ring;
    for (int i = 0; i < n; ++i)
      ring.push_back(
          {std::cos(2 * std::numbers::pi * i / n), std::sin(2 * std::numbers::pi * i / n)});
    const FillPlan plan = ring_fan_plan(ring);
    EXPECT_TRUE(plan_is_valid(plan)) << n;
    EXPECT_GE(plan.quads.size(), std::size_t(n + 1)) << n;  // ring + inner template/ladder
  }
  // triangle with one flat node per side, and with 9 per side
  for (int k : {1, 9}) {
    std::vector<Point2> ring;
    const Point2 c[3] = {{0, 0}, {double(k + 1), 0}, {0, double(k + 1)}};
    for (int s = 0; s < 3; ++s)
      for (int i = 0; i <= k; ++i) {
        const Point2 a = c[s], b = c[(s + 1) % 3];
        ring.push_back(
            {(a.x * (k + 1 - i) + b.x * i) / (k + 1), (a.y * (k + 1 - i) + b.y * i) / (k + 1)});
      }
    if (ring.size() % 2 != 0) continue;
    EXPECT_TRUE(plan_is_valid(ring_fan_plan(ring))) << k;
  }
}

TEST(FillPlan, StrictInteriorPointOfSliver) {
  const std::vector<Point2> ring{{0, 0}, {1e4, 0}, {1e4, 1}, {0, 1}};
  const auto c = strict_interior_point(ring);
  ASSERT_TRUE(c.has_value());
  EXPECT_GT(c->y, 0.0);
  EXPECT_LT(c->y, 1.0);
}

TEST(FillPlan, LadderTilesAConvexPolygon) {
  std::vector<Point2> pts;
  std::vector<std::uint32_t> v;
  for (int i = 0; i < 12; ++i) {
    pts.push_back({std::cos(i * std::numbers::pi / 6), 0.3 * std::sin(i * std::numbers::pi / 6)});
    v.push_back(std::uint32_t(i));
  }
  const auto quads = ladder_quads(pts, v);
  EXPECT_EQ(quads.size(), 5u);
  for (const auto& q : quads)
    EXPECT_TRUE(strictly_convex_quad(pts[q[0]], pts[q[1]], pts[q[2]], pts[q[3]]));
}

TEST(FillPlan, TemplatesForSixEightTen) {
  // triangle with flat midpoints: only the centre pattern is valid
  const auto tri = best_template_plan({{0, 0}, {1, 0}, {2, 0}, {1, 1}, {0, 2}, {0, 1}});
  ASSERT_TRUE(tri.has_value());
  EXPECT_EQ(tri->quads.size(), 3u);
  EXPECT_TRUE(plan_is_valid(*tri));
  // 1x3 strip: three quads, all rectangles
  const auto strip =
      best_template_plan({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {2, 1}, {1, 1}, {0, 1}});
  ASSERT_TRUE(strip.has_value());
  EXPECT_EQ(strip->quads.size(), 3u);
  EXPECT_NEAR(plan_score(*strip), 1.001, 1e-9);
  // 2x3 grid shape with 10 nodes: six unit squares
  const auto grid = best_template_plan(
      {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {2, 2}, {1, 2}, {0, 2}, {0, 1}});
  ASSERT_TRUE(grid.has_value());
  EXPECT_NEAR(plan_score(*grid), 1.001, 1e-9);
  EXPECT_FALSE(best_template_plan({{0, 0}, {1, 0}, {2, 0}, {2, 1}}).has_value());  // flat node
  EXPECT_FALSE(best_template_plan(std::vector<Point2>(12, Point2{})).has_value());
}

TEST(FillPlan, StructuredCornersAndPlan) {
  std::vector<Point2> ring;
  for (int i = 0; i < 3; ++i) ring.push_back({double(i), 0});
  for (int j = 0; j < 2; ++j) ring.push_back({3, double(j)});
  for (int i = 3; i > 0; --i) ring.push_back({double(i), 2});
  for (int j = 2; j > 0; --j) ring.push_back({0, double(j)});
  const auto c = structured_corners(ring);
  ASSERT_TRUE(c.has_value());
  const FillPlan plan = structured_plan(ring, *c);
  EXPECT_EQ(plan.quads.size(), 6u);
  EXPECT_EQ(plan.points.size(), ring.size() + 2);
  EXPECT_TRUE(plan_is_valid(plan));
  EXPECT_NEAR(plan_score(plan), 1.001, 1e-12);
  EXPECT_FALSE(structured_corners({{0, 0}, {1, 0}, {2, 0}, {1, 1}, {0, 2}, {0, 1}}).has_value());
}

TEST(FillPlan, ApplyRejectsAPlanThatDoesNotTile) {
  Dcel d = Dcel::from_rings({{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}}});
  FillPlan bad;
  bad.points = face_points(d, FaceId{0});
  bad.num_boundary = 6;
  bad.quads = {};  // covers nothing
  EXPECT_THROW(apply_fill_plan(d, FaceId{0}, bad), std::logic_error);
}

}  // namespace
}  // namespace quadra::mesh
