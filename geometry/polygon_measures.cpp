// Signed area, ring orientation and reflex count.
#include "geometry/polygon_measures.hpp"

#include "geometry/predicates.hpp"

namespace quadra::geometry {

double signed_area(std::span<const Point2> ring) {
  const std::size_t n = ring.size();
  if (n < 3) return 0.0;
  // Shoelace about the first vertex, which keeps the terms small for far-from-origin inputs.
  const Point2 o = ring[0];
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double ax = ring[i].x - o.x, ay = ring[i].y - o.y;
    const double bx = ring[i + 1].x - o.x, by = ring[i + 1].y - o.y;
    twice += ax * by - ay * bx;
  }
  return 0.5 * twice;
}

double signed_area(const Polygon& polygon) {
  double area = signed_area(polygon.outer.points);
  for (const Ring& hole : polygon.holes) area += signed_area(hole.points);  // holes are CW: < 0
  return area;
}

int ring_orientation(std::span<const Point2> ring) {
  const std::size_t n = ring.size();
  if (n < 3) return 0;
  std::size_t m = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (ring[i].x < ring[m].x || (ring[i].x == ring[m].x && ring[i].y < ring[m].y)) m = i;
  }
  // At the lexicographic minimum both neighbours are lexicographically larger, so (unless the
  // ring folds back there) the turn is strict and its sign is the ring's orientation.
  return orientation(ring[(m + n - 1) % n], ring[m], ring[(m + 1) % n]);
}

std::size_t reflex_count(std::span<const Point2> ring) {
  const std::size_t n = ring.size();
  std::size_t count = 0;
  for (std::size_t i = 0; i < n && n >= 3; ++i) {
    if (orientation(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]) < 0) ++count;
  }
  return count;
}

std::size_t reflex_count(const Polygon& polygon) {
  std::size_t count = reflex_count(polygon.outer.points);
  for (const Ring& hole : polygon.holes) count += reflex_count(hole.points);
  return count;
}

}  // namespace quadra::geometry
