// Chords: the edges that the decomposition and the splitters add, subdivided with parity.
#include "mesh/chord.hpp"

#include "geometry/precision.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadra::mesh {

std::uint32_t parity_chord_count(double length, double a, std::uint32_t n1) {
  if (!(a > 0.0)) throw std::invalid_argument("parity_chord_count: a must be > 0");
  const double r = length / a;
  const std::uint32_t first = n1 % 2 == 1 ? 1u : 2u;
  if (!(r > first)) return first;
  // The two counts of the right parity around r; a tie goes to the larger one (finer).
  auto lo = std::uint32_t(std::floor(r));
  if (lo % 2 != first % 2) --lo;
  const std::uint32_t hi = lo + 2;
  return (r - lo) < (hi - r) ? lo : hi;
}

HalfedgeId subdivide_chord_edge(Dcel& dcel, HalfedgeId h, std::uint32_t m) {
  if (m == 0) throw std::invalid_argument("subdivide_chord_edge: m must be >= 1");
  auto line = dcel.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  // Set before splitting: split_edge copies the attributes onto the new pieces.
  line[h] = line[dcel.twin(h)] = chord_line_id(h);
  const Point2 p = dcel.point(dcel.origin(h));
  const Point2 q = dcel.point(dcel.target(h));
  HalfedgeId last = h;
  for (std::uint32_t k = 1; k < m; ++k) last = dcel.split_edge(last, chord_point(p, q, k, m));
  return last;
}

HalfedgeId subdivide_chord_edge_through(Dcel& dcel, HalfedgeId h,
                                        const std::vector<Point2>& interior) {
  auto line = dcel.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  line[h] = line[dcel.twin(h)] = chord_line_id(h);
  HalfedgeId last = h;
  for (const Point2& p : interior) last = dcel.split_edge(last, p);
  return last;
}

FaceId add_chord_through(Dcel& dcel, FaceId f, HalfedgeId ei, HalfedgeId ej,
                         const std::vector<Point2>& interior) {
  const FaceId g = dcel.split_face(f, ei, ej);
  subdivide_chord_edge_through(dcel, dcel.prev(ej), interior);
  return g;
}

FaceId add_chord(Dcel& dcel, FaceId f, HalfedgeId ei, HalfedgeId ej, std::uint32_t m) {
  const FaceId g = dcel.split_face(f, ei, ej);
  // The new half-edge origin(ei) -> origin(ej) now precedes ej in the new face.
  subdivide_chord_edge(dcel, dcel.prev(ej), m);
  return g;
}

std::uint32_t cycle_distance(const Dcel& dcel, HalfedgeId ei, HalfedgeId ej) {
  std::uint32_t n = 0;
  for (HalfedgeId h = ei; h != ej; h = dcel.next(h)) {
    ++n;
    if (n > dcel.halfedge_capacity()) throw std::logic_error("cycle_distance: not on one cycle");
  }
  return n;
}

bool passes_near(Point2 at, Point2 e, Point2 q, double clearance) {
  const double ux = e.x - at.x, uy = e.y - at.y, dx = q.x - at.x, dy = q.y - at.y;
  // sqrt of the sum of squares (std::hypot is several times slower, and this runs for every
  // chord candidate), unless that would overflow or underflow.
  const double len2 = dx * dx + dy * dy;
  const double len = len2 < 1e300 && len2 > 1e-300 ? std::sqrt(len2) : std::hypot(dx, dy);
  return ux * dx + uy * dy > 0.0 && std::abs(ux * dy - uy * dx) < clearance * len;
}

double chord_clearance(double a, double magnitude) {
  return std::max(1e-6 * a, 256.0 * geometry::ulp(magnitude));
}

}  // namespace quadra::mesh
