// The shape of one face: exact turns for decisions, angles for structure and scoring.
#include "mesh/face_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/predicates.hpp"
#include "mesh/chord.hpp"

namespace quadra::mesh {

namespace {

/// Interior angle at b of the counter-clockwise chain a -> b -> c, in degrees (0, 360).
double interior_angle(Point2 a, Point2 b, Point2 c) {
  const double ux = a.x - b.x, uy = a.y - b.y;  // back to the previous node
  const double vx = c.x - b.x, vy = c.y - b.y;  // on to the next node
  // Interior is on the left of a->b->c, i.e. sweeping from (c - b) to (a - b) counter-clockwise.
  double ang = std::atan2(vx * uy - vy * ux, vx * ux + vy * uy);
  if (ang < 0) ang += 2 * std::numbers::pi;
  return ang * 180.0 / std::numbers::pi;
}

}  // namespace

FaceShape face_shape(Dcel& dcel, FaceId f) {
  const auto line = dcel.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  FaceShape s;
  s.halfedges = dcel.face_halfedges(f);
  const std::size_t n = s.halfedges.size();
  s.points.reserve(n);
  for (HalfedgeId h : s.halfedges) s.points.push_back(dcel.point(dcel.origin(h)));
  s.turn.resize(n);
  s.angle.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = s.points[(i + n - 1) % n], b = s.points[i], c = s.points[(i + 1) % n];
    const std::uint32_t in = line[s.halfedges[(i + n - 1) % n]], out = line[s.halfedges[i]];
    s.turn[i] = in != kNoTag && in == out ? 0 : geometry::orientation(a, b, c);
    s.angle[i] = s.turn[i] == 0 ? 180.0 : interior_angle(a, b, c);
    if (s.turn[i] > 0 && s.angle[i] < kCornerAngleDeg) s.corners.push_back(std::uint32_t(i));
    s.area += 0.5 * (b.x * c.y - c.x * b.y);
  }
  // Backwards twice round the cycle, so that the distances wrap past node 0.
  s.to_turn.assign(n, std::uint32_t(n));
  for (std::size_t step = 2 * n; step-- > 0;) {
    const std::size_t k = step % n;
    if (s.turn[k] != 0)
      s.to_turn[k] = 0;
    else if (s.to_turn[(k + 1) % n] < n)
      s.to_turn[k] = s.to_turn[(k + 1) % n] + 1;
  }
  return s;
}

std::vector<std::uint32_t> side_counts(const FaceShape& shape) {
  std::vector<std::uint32_t> counts;
  const std::size_t k = shape.corners.size();
  if (k < 2) return counts;
  const std::uint32_t n = shape.size();
  for (std::size_t j = 0; j < k; ++j) {
    const std::uint32_t a = shape.corners[j], b = shape.corners[(j + 1) % k];
    counts.push_back((b + n - a) % n == 0 ? n : (b + n - a) % n);
  }
  return counts;
}

bool chord_is_interior(const FaceShape& shape, std::uint32_t i, std::uint32_t j) {
  const std::uint32_t n = shape.size();
  // Whether a node strictly between from and to (along the cycle) turns: the first turning node
  // from from + 1 on lies before to.
  auto arc_turns = [&](std::uint32_t from, std::uint32_t to) {
    const std::uint32_t len = wrap(to + n - from, n);
    return 1 + std::uint64_t(shape.to_turn[wrap(from + 1, n)]) < len;
  };
  if (i == j || wrap(i + 1, n) == j || wrap(j + 1, n) == i) return false;
  return arc_turns(i, j) && arc_turns(j, i);
}

namespace {

/// Sine of kSliverDeg = 1°, the end angle under which chord_is_conditioned calls a piece thin.
constexpr double kSliverSin = 0.017452406437283512;

/// Whether the angle at `at` between the rays to `along` and to `other` is under the angle
/// whose sine is sin_max (and below 90°).
bool sharper_than(Point2 at, Point2 along, Point2 other, double sin_max) {
  const double ux = along.x - at.x, uy = along.y - at.y, vx = other.x - at.x, vy = other.y - at.y;
  const double lu = std::sqrt(ux * ux + uy * uy), lv = std::sqrt(vx * vx + vy * vy);
  return ux * vx + uy * vy > 0.0 && std::abs(ux * vy - uy * vx) < sin_max * lu * lv;
}

}  // namespace

bool chord_is_conditioned(const FaceShape& shape, std::uint32_t i, std::uint32_t j, double a) {
  const std::uint32_t n = shape.size();
  const Point2 p = shape.points[i], q = shape.points[j];
  const double clearance =
      chord_clearance(a, std::max({std::abs(p.x), std::abs(p.y), std::abs(q.x), std::abs(q.y)}));
  for (const std::uint32_t k : {wrap(i + 1, n), wrap(i + n - 1, n)})
    if (passes_near(p, shape.points[k], q, clearance)) return false;
  for (const std::uint32_t k : {wrap(j + 1, n), wrap(j + n - 1, n)})
    if (passes_near(q, shape.points[k], p, clearance)) return false;
  // A piece whose angles at both ends of the chord are under kSliverDeg lies inside the thin
  // triangle of the chord and those two edges' lines: a sliver, at worst as thin as the
  // coordinates allow (a densely sampled curve, a face side of nodes 1e-5° from flat, gave one
  // 1e-10 across that no fill could fill).
  const auto& pts = shape.points;
  const bool first_sliver = sharper_than(p, pts[wrap(i + 1, n)], q, kSliverSin) &&
                            sharper_than(q, pts[wrap(j + n - 1, n)], p, kSliverSin);
  const bool second_sliver = sharper_than(q, pts[wrap(j + 1, n)], p, kSliverSin) &&
                             sharper_than(p, pts[wrap(i + n - 1, n)], q, kSliverSin);
  return !first_sliver && !second_sliver;
}

}  // namespace quadra::mesh
