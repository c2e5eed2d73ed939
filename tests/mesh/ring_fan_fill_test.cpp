// The ring fallback's cheap bound (ring_fan_may_reach) against the plans it bounds, and the
// fill of a dense annulus, whose poor templates it spares the fallback's template searches.
#include "mesh/ring_fan_fill.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/validate.hpp"
#include "mesh/fill_plan.hpp"
#include "mesh/polygon_generators.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

/// A face of a densely sampled boundary: m nodes on an arc of radius 10, spacing h in
/// [0.002, 0.022), closed by two nodes 0.2–2.2 inwards (std::mt19937_64 seeded 5), CCW.
std::vector<std::vector<Point2>> arc_faces(int count) {
  std::mt19937_64 rng(5);
  auto u = [&] { return test::unit_double(rng); };
  std::vector<std::vector<Point2>> faces;
  for (int k = 0; k < count; ++k) {
    const int m = 8 + 2 * (k % 2);
    const double radius = 10.0, h = 0.002 + 0.02 * u(), span = h * (m - 1) / radius;
    const double depth = 0.2 + 2.0 * u();
    std::vector<Point2> ring;
    for (int i = m - 1; i >= 0; --i) {
      const double t = -span / 2 + span * i / (m - 1);
      ring.push_back({radius * std::cos(t), radius * std::sin(t)});
    }
    ring.push_back({radius - depth, -0.3 * depth * u()});
    ring.push_back({radius - depth, 0.3 * depth * u() + 1e-3});
    std::reverse(ring.begin(), ring.end());  // the arc runs clockwise as built
    faces.push_back(ring);
  }
  return faces;
}

// Where the bound says no, the fallback's plan has a quad below it (here at 0.15, the bar a
// fallback must reach to replace a poor template); both answers occur.
TEST(RingFanFill, MayReachBoundsEveryPlan) {
  int yes = 0, no = 0;
  for (const auto& ring : arc_faces(600)) {
    const FillPlan plan = ring_fan_plan(ring);
    ASSERT_TRUE(plan_is_valid(plan));
    if (ring_fan_may_reach(ring, 0.15)) {
      ++yes;
      continue;
    }
    ++no;
    EXPECT_LT(plan_min_scaled_jacobian(plan), 0.15);
  }
  EXPECT_GT(yes, 30);
  EXPECT_GT(no, 300);
}

// Rings of 3000 vertices 12.5 a apart: every face along them has a poor template and a
// fallback that cannot reach 0.15. The mesh is the one of the full fallback search (commit
// 4f36371: 30 091 quads, mean and min scaled Jacobian as below, to the bit).
TEST(RingFanFill, DenseAnnulusKeepsItsMesh) {
  geometry::RawRing outer, hole;
  for (int i = 0; i < 3000; ++i) {
    const double t = 2.0 * std::numbers::pi * i / 3000,
                 s = 2.0 * std::numbers::pi * (2999 - i) / 3000;
    outer.points.push_back({10.0 * std::cos(t), 10.0 * std::sin(t)});
    hole.points.push_back({5.0 * std::cos(s), 5.0 * std::sin(s)});  // clockwise
  }
  const auto polygon = geometry::validate(geometry::RawPolygon{"<annulus>", {outer, hole}}).polygon;
  MeshOptions options;
  options.size = 0.4;
  options.threads = 1;
  options.rotate = false;  // the fill's mesh, as recorded
  options.layers = false;  // (the layers would grade both rings: no fan faces to fill)
  const QualityReport q = mesh_quality(mesh_polygon(polygon, options).mesh);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_EQ(q.quads, 30091u);
  EXPECT_EQ(q.scaled_jacobian.mean, 0.7657123423036806);
  EXPECT_EQ(q.scaled_jacobian.min, 0.0020943935711031283);
}

}  // namespace
}  // namespace quadra::mesh
