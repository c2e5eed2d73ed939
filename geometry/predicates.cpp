// Exact predicates: thin wrappers over CGAL's Exact_predicates_inexact_constructions_kernel.
#include "geometry/predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace quadra::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using KPoint = Kernel::Point_2;

KPoint to_cgal(const Point2& p) { return KPoint(p.x, p.y); }

}  // namespace

int orientation(const Point2& a, const Point2& b, const Point2& c) {
  switch (CGAL::orientation(to_cgal(a), to_cgal(b), to_cgal(c))) {
    case CGAL::LEFT_TURN:
      return 1;
    case CGAL::RIGHT_TURN:
      return -1;
    default:
      return 0;
  }
}

bool collinear_are_ordered_along_line(const Point2& p, const Point2& q, const Point2& r) {
  return CGAL::collinear_are_ordered_along_line(to_cgal(p), to_cgal(q), to_cgal(r));
}

bool point_on_segment(const Point2& p, const Point2& a, const Point2& b) {
  return orientation(a, b, p) == 0 && collinear_are_ordered_along_line(a, p, b);
}

bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return CGAL::do_intersect(Kernel::Segment_2(to_cgal(a), to_cgal(b)),
                            Kernel::Segment_2(to_cgal(c), to_cgal(d)));
}

bool segments_cross_properly(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o1 = orientation(a, b, c);
  const int o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a);
  const int o4 = orientation(c, d, b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

Point2 segment_intersection_point(const Point2& a, const Point2& b, const Point2& c,
                                  const Point2& d) {
  const double rx = b.x - a.x, ry = b.y - a.y;
  const double sx = d.x - c.x, sy = d.y - c.y;
  const double denom = rx * sy - ry * sx;
  if (denom == 0.0) return a;
  const double t = ((c.x - a.x) * sy - (c.y - a.y) * sx) / denom;
  return Point2{a.x + t * rx, a.y + t * ry};
}

RingSide point_in_ring(std::span<const Point2> ring, const Point2& p) {
  const std::size_t n = ring.size();
  bool inside = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % n];
    if (point_on_segment(p, a, b)) return RingSide::on_boundary;
    // Half-open rule on y: the edge counts if it straddles the horizontal line through p.
    const bool a_above = a.y > p.y;
    const bool b_above = b.y > p.y;
    if (a_above == b_above) continue;
    // Crossing to the right of p: p is left of an upward edge, or right of a downward one.
    const int o = orientation(a, b, p);
    if (b_above ? o > 0 : o < 0) inside = !inside;
  }
  return inside ? RingSide::inside : RingSide::outside;
}

}  // namespace quadra::geometry
