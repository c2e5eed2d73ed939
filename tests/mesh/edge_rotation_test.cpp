// Edge rotations: a grid is left alone; on fans next to a dense hole every rotation lowers the
// valence cost, keeps every quad strictly convex and the boundary as it was, and the smoothed
// mesh is better for it (golden figures).
#include "mesh/edge_rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "geometry/predicates.hpp"
#include "geometry/validate.hpp"
#include "mesh/mesh_options.hpp"
#include "mesh/quad_mesher.hpp"
#include "mesh/quality.hpp"

namespace quadra::mesh {
namespace {

/// A 10 × 10 square around a circular hole of radius 1 with 400 vertices (spacing 0.016).
geometry::Polygon square_around_dense_hole() {
  geometry::RawRing outer, hole;
  outer.points = {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
  for (int i = 0; i < 400; ++i) {
    const double t = -2.0 * std::numbers::pi * i / 400;  // clockwise
    hole.points.push_back({std::cos(t) + 0.3, std::sin(t) - 0.2});
  }
  return geometry::validate(geometry::RawPolygon{"<dense hole>", {outer, hole}}).polygon;
}

/// The fill's mesh (no rotation, no smoothing) at element size a, without boundary layers (they
/// would grade the dense hole and leave no fan to rotate).
Dcel filled(const geometry::Polygon& polygon, double a) {
  MeshOptions options;
  options.size = a;
  options.threads = 1;
  options.layers = false;
  options.rotate = false;
  options.smooth = false;
  return mesh_polygon_dcel(polygon, options);
}

/// Whether every live bounded face is a strictly convex quad (exact orientations).
bool all_strictly_convex_quads(const Dcel& d) {
  for (std::uint32_t k = 0; k < d.face_capacity(); ++k) {
    const FaceId f{k};
    if (d.is_removed(f) || f == kOuter) continue;
    const std::vector<NodeId> n = d.face_nodes(f);
    if (n.size() != 4) return false;
    for (int c = 0; c < 4; ++c)
      if (geometry::orientation(d.point(n[(c + 3) % 4]), d.point(n[c]), d.point(n[(c + 1) % 4])) <=
          0)
        return false;
  }
  return true;
}

/// The boundary edges as (origin, target) node ids, sorted.
std::vector<std::pair<std::uint32_t, std::uint32_t>> boundary_edges(const Dcel& d) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
  for (std::uint32_t k = 0; k < d.halfedge_capacity(); ++k) {
    const HalfedgeId h{k};
    if (!d.is_removed(h) && d.face_of(h) == kOuter)
      e.emplace_back(d.origin(h).idx(), d.target(h).idx());
  }
  std::sort(e.begin(), e.end());
  return e;
}

TEST(EdgeRotation, AGridIsLeftAlone) {
  geometry::RawRing ring;
  ring.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto square = geometry::validate(geometry::RawPolygon{"<square>", {ring}}).polygon;
  Dcel d = filled(square, 0.1);
  const std::uint32_t edges = d.num_edges();
  const RotationStats s = rotate_edges(d);
  EXPECT_EQ(s.rotations, 0u);
  EXPECT_EQ(s.cost_before, 0);
  EXPECT_EQ(d.num_edges(), edges);
}

TEST(EdgeRotation, FansNextToADenseHoleAreSpread) {
  Dcel d = filled(square_around_dense_hole(), 0.5);
  const std::uint32_t faces = d.num_faces(), nodes = d.num_nodes();
  const auto boundary = boundary_edges(d);
  ASSERT_TRUE(all_strictly_convex_quads(d));
  const RotationStats s = rotate_edges(d);
  EXPECT_EQ(d.check_invariants(), "");
  EXPECT_TRUE(all_strictly_convex_quads(d));
  EXPECT_EQ(d.num_faces(), faces);
  EXPECT_EQ(d.num_nodes(), nodes);
  EXPECT_EQ(boundary_edges(d), boundary);
  // Golden counts (every rotation lowers the integer cost by 1 or more).
  EXPECT_EQ(s.rotations, 12u);
  EXPECT_EQ(s.cost_before, 1544);
  EXPECT_EQ(s.cost_after, 1508);
  EXPECT_LE(s.cost_after, s.cost_before - (long long)s.rotations);
}

TEST(EdgeRotation, TheSmoothedMeshIsBetterForIt) {
  const geometry::Polygon p = square_around_dense_hole();
  MeshOptions options;
  options.size = 0.5;
  options.threads = 1;
  options.layers = false;  // the fans of the decomposition, not the layers' grading
  const QualityReport with = mesh_quality(mesh_polygon(p, options).mesh);
  options.rotate = false;
  const QualityReport without = mesh_quality(mesh_polygon(p, options).mesh);
  EXPECT_EQ(with.quads, without.quads);
  EXPECT_EQ(with.invalid, 0u);
  EXPECT_EQ(with.quads, 3317u);
  // Golden: mean, min and irregular share with the rotations, and without them.
  EXPECT_NEAR(with.scaled_jacobian.mean, 0.84981, 1e-5);
  EXPECT_NEAR(without.scaled_jacobian.mean, 0.84434, 1e-5);
  EXPECT_NEAR(with.scaled_jacobian.min, 0.41296, 1e-5);
  EXPECT_NEAR(without.scaled_jacobian.min, 0.25079, 1e-5);
  EXPECT_NEAR(with.irregular_fraction, 0.39694, 1e-5);
  EXPECT_NEAR(without.irregular_fraction, 0.40340, 1e-5);
}

}  // namespace
}  // namespace quadra::mesh
