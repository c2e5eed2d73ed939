#pragma once
// Shared checks for the face-fill and smoothing tests: validity of a filled single-ring face.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mesh/dcel.hpp"
#include "mesh/fill_plan.hpp"

namespace quadra::mesh::testing {

/// Shoelace area of a closed ring.
inline double ring_area(const std::vector<Point2>& r) {
  double a = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Point2 &p = r[i], &q = r[(i + 1) % r.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

/// The live bounded faces of a DCEL.
inline std::vector<FaceId> live_faces(const Dcel& d) {
  std::vector<FaceId> out;
  for (std::uint32_t i = 0; i < d.face_capacity(); ++i)
    if (!d.is_removed(FaceId{i})) out.push_back(FaceId{i});
  return out;
}

/// Minimum and mean scaled Jacobian over all faces (all must be quads).
inline std::pair<double, double> quality(const Dcel& d) {
  double lo = 1.0, sum = 0.0;
  const auto faces = live_faces(d);
  for (FaceId f : faces) {
    const auto p = face_points(d, f);
    const double sj = scaled_jacobian(p[0], p[1], p[2], p[3]);
    lo = std::min(lo, sj);
    sum += sj;
  }
  return {lo, sum / double(faces.size())};
}

/// Asserts the DCEL built from `ring` and filled is a valid all-quad mesh of the ring:
/// invariants, quads only, strictly convex (exact), areas sum up, boundary untouched.
inline void expect_valid_quad_mesh(const Dcel& d, const std::vector<Point2>& ring) {
  ASSERT_EQ(d.check_invariants(), "");
  double area = 0.0;
  for (FaceId f : live_faces(d)) {
    const auto p = face_points(d, f);
    ASSERT_EQ(p.size(), 4u) << "face " << f.idx();
    ASSERT_TRUE(strictly_convex_quad(p[0], p[1], p[2], p[3])) << "face " << f.idx();
    area += ring_area(p);
  }
  const double expected = ring_area(ring);
  EXPECT_NEAR(area, expected, 1e-12 * std::abs(expected));
  std::size_t boundary_edges = 0;
  for (std::uint32_t h = 0; h < d.halfedge_capacity(); ++h)
    if (!d.is_removed(HalfedgeId{h}) && d.face_of(HalfedgeId{h}) == kOuter) ++boundary_edges;
  EXPECT_EQ(boundary_edges, ring.size());
  for (std::uint32_t i = 0; i < ring.size(); ++i) {
    ASSERT_EQ(d.point(NodeId{i}), ring[i]) << "boundary node " << i << " moved";
    bool on_boundary = false;
    d.for_each_outgoing(NodeId{i}, [&](HalfedgeId h) { on_boundary |= d.is_boundary(h); });
    EXPECT_TRUE(on_boundary) << "node " << i;
  }
}

}  // namespace quadra::mesh::testing
