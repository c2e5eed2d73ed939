#pragma once
// A fill plan: a quad mesh of one face given as points + quads, checked exactly before the DCEL
// is touched, then inserted into the face by split_face / split_edge (docs/algorithms-fill.md).
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// Node indices of one quad of a plan, counter-clockwise.
using PlanQuad = std::array<std::uint32_t, 4>;

/// Points [0, num_boundary) are the face's nodes in cycle order, the rest new interior nodes.
struct FillPlan {
  std::vector<Point2> points;      ///< boundary nodes first (face order), then interior nodes
  std::uint32_t num_boundary = 0;  ///< number of boundary nodes of the face
  std::vector<PlanQuad> quads;     ///< the quads, counter-clockwise, tiling the face
};

namespace detail {
/// CGAL's filtered exact orientation (the slow path of exact_orientation).
int exact_orientation_cgal(const Point2& a, const Point2& b, const Point2& c);
}  // namespace detail

/// Exact orientation of (a, b, c): +1 left turn, -1 right turn, 0 collinear.
/// Shewchuk's orient2d stage-A filter (a proven bound: the sign is exact when it passes), inline
/// for the hot loops (smoothing, plan checks), else CGAL's filtered exact predicate. Guarded
/// against overflow and underflow.
inline int exact_orientation(const Point2& a, const Point2& b, const Point2& c) {
  constexpr double kEps = 0x1p-53, kBound = (3.0 + 16.0 * kEps) * kEps;
  const double left = (a.x - c.x) * (b.y - c.y), right = (a.y - c.y) * (b.x - c.x);
  const double det = left - right, sum = std::abs(left) + std::abs(right);
  if (sum < 1e300 && sum > 1e-280 && std::abs(det) >= kBound * sum) return det > 0 ? 1 : -1;
  return detail::exact_orientation_cgal(a, b, c);
}

/// Exact: b lies strictly between a and c on their line (given a, b, c collinear).
bool strictly_between(const Point2& a, const Point2& b, const Point2& c);

/// Exact: all four corners of (a, b, c, d) are strict left turns (a strictly convex CCW quad).
inline bool strictly_convex_quad(const Point2& a, const Point2& b, const Point2& c,
                                 const Point2& d) {
  return exact_orientation(a, b, c) > 0 && exact_orientation(b, c, d) > 0 &&
         exact_orientation(c, d, a) > 0 && exact_orientation(d, a, b) > 0;
}

/// Records a fill adds to the dcel: interior nodes, half-edges, faces.
struct FillGrowth {
  std::size_t nodes = 0, halfedges = 0, faces = 0;  ///< counts of new records
};

/// What a structured grid of n × m quads adds inside its face: (n − 1)(m − 1) nodes,
/// n(m − 1) + m(n − 1) edges, n·m − 1 faces (n, m >= 1).
[[nodiscard]] inline FillGrowth structured_growth(std::size_t n, std::size_t m) {
  return {(n - 1) * (m - 1), 2 * (n * (m - 1) + m * (n - 1)), n * m - 1};
}

/// Scaled Jacobian (Verdict): min over corners of cross(e1, e2) / (|e1| |e2|); 1 = rectangle.
double scaled_jacobian(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// True if every quad of the plan is strictly convex (exact predicates).
bool plan_is_valid(const FillPlan& plan);

/// Minimum scaled Jacobian over the plan's quads (-2 for an empty plan).
double plan_min_scaled_jacobian(const FillPlan& plan);

/// Quality of a plan: minimum scaled Jacobian over its quads (+1e-3 × mean, a tie-breaker).
double plan_score(const FillPlan& plan);

/// The face's nodes' points in cycle order, starting at origin(face(f).halfedge).
std::vector<Point2> face_points(const Dcel& dcel, FaceId f);

/// Inserts a (valid) plan into face f, whose cycle order matches plan.points[0..num_boundary):
/// peels one quad at a time off the remaining face (split_face + split_edge), O(#quads).
/// Throws std::logic_error if the plan's quads cannot be peeled (a malformed plan).
void apply_fill_plan(Dcel& dcel, FaceId f, const FillPlan& plan);

}  // namespace quadra::mesh
