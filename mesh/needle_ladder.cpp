// Needle tips (docs/algorithms.md §3). A needle of the input, narrower than a for several
// elements from its tip, left to the diagonal splitter got rungs of 4 segments across 0.1 a
// and a tip triangle whose centre pattern put nodes along the bisector: 6-9 sliver kites per
// needle (randstar200 at 1e4 quads: its 1st percentile of scaled Jacobian 0.09). Across a
// ladder of 2-segment rungs every quad is a trapezoid whose angles are those of the rungs with
// the sides, and only the tip quad has the tip's angle.
#include "mesh/needle_ladder.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mesh/chord.hpp"
#include "mesh/fill_plan.hpp"

namespace quadra::mesh {

namespace {

constexpr double kLadderWidth = 1.5;  // rungs at most this many a long (halves under 0.75 a)
constexpr double kRungSin = 0.5;      // a rung meets both sides at 30° or more

Point2 sub(Point2 p, Point2 q) { return {p.x - q.x, p.y - q.y}; }
double cross(Point2 u, Point2 v) { return u.x * v.y - u.y * v.x; }
double norm(Point2 u) { return std::sqrt(u.x * u.x + u.y * u.y); }

/// Sine of the angle between the rung u and the side through node i (its neighbours' chord).
double rung_sine(const FaceShape& s, std::uint32_t i, Point2 u) {
  const std::uint32_t n = s.size();
  const Point2 side = sub(s.points[(i + 1) % n], s.points[(i + n - 1) % n]);
  return std::abs(cross(u, side)) / (norm(u) * norm(side));
}

/// The ks of the rungs (k-th node after the tip to the k-th before it), 2, 3, … while each fits.
std::vector<std::uint32_t> ladder_rungs(const FaceShape& s, std::size_t tip_corner, double a) {
  const std::uint32_t n = s.size(), nc = std::uint32_t(s.corners.size());
  const std::uint32_t t = s.corners[tip_corner];
  const std::uint32_t ahead = nc == 1 ? n : (s.corners[(tip_corner + 1) % nc] + n - t) % n;
  const std::uint32_t behind = nc == 1 ? n : (t + n - s.corners[(tip_corner + nc - 1) % nc]) % n;
  std::vector<std::uint32_t> ks;
  for (std::uint32_t k = 2; k < ahead && k < behind && 2 * k + 2 < n; ++k) {
    const std::uint32_t p = (t + k) % n, q = (t + n - k) % n;
    const Point2 u = sub(s.points[q], s.points[p]);
    if (norm(u) > kLadderWidth * a) break;
    if (rung_sine(s, p, u) < kRungSin || rung_sine(s, q, u) < kRungSin) break;
    if (!chord_is_interior(s, p, q) || !chord_is_conditioned(s, p, q, a)) break;
    ks.push_back(k);
  }
  return ks;
}

/// The kite's centre X: from the middle of p1-q1 towards c2 by half of p1-q1 (at most half way),
/// so the angles at X are near 90° however thin the needle.
Point2 kite_centre(Point2 p1, Point2 q1, Point2 c2) {
  const Point2 mid{0.5 * (p1.x + q1.x), 0.5 * (p1.y + q1.y)};
  const Point2 d = sub(c2, mid);
  const double len = norm(d);
  const double t = len > 0.0 ? std::min(0.5, 0.5 * norm(sub(q1, p1)) / len) : 0.5;
  return {mid.x + t * d.x, mid.y + t * d.y};
}

}  // namespace

std::optional<std::size_t> needle_tip(const FaceShape& s) {
  std::optional<std::size_t> tip;
  for (std::size_t c = 0; c < s.corners.size(); ++c)
    if (s.angle[s.corners[c]] < kNeedleDeg &&
        (!tip || s.angle[s.corners[c]] < s.angle[s.corners[*tip]]))
      tip = c;
  return tip;
}

bool cut_needle(Dcel& dcel, FaceId f, const FaceShape& s, double a) {
  const auto tip = needle_tip(s);
  if (!tip) return false;
  const std::vector<std::uint32_t> ks = ladder_rungs(s, *tip, a);
  if (ks.empty()) return false;
  const std::uint32_t n = s.size(), t = s.corners[*tip];
  auto after = [&](std::uint32_t k) { return (t + k) % n; };
  auto before = [&](std::uint32_t k) { return (t + n - k) % n; };
  // The kite, decided on the points the rung will have (chord_point: as add_chord places it).
  const Point2 tp = s.points[t], p1 = s.points[after(1)], q1 = s.points[before(1)];
  const Point2 p2 = s.points[after(2)], q2 = s.points[before(2)];
  const Point2 c2 = chord_point(p2, q2, 1, 2), x = kite_centre(p1, q1, c2);
  const bool kite = strictly_convex_quad(tp, p1, x, q1) && strictly_convex_quad(p1, p2, c2, x) &&
                    strictly_convex_quad(x, c2, q2, q1);
  HalfedgeId c2_to_q2;
  FaceId tip_hexagon;
  for (std::uint32_t k : ks) {
    const FaceId g = add_chord(dcel, f, s.halfedges[after(k)], s.halfedges[before(k)], 2);
    if (k == 2) tip_hexagon = g, c2_to_q2 = dcel.prev(s.halfedges[before(2)]);
  }
  if (!kite) return true;  // the templates fill the tip hexagon
  // Chord p1 -> q1 cutting off the tip, bent at X, then X -> c2.
  dcel.split_face(tip_hexagon, s.halfedges[after(1)], s.halfedges[before(1)]);
  dcel.split_edge(dcel.prev(s.halfedges[before(1)]), x);
  dcel.split_face(tip_hexagon, dcel.prev(s.halfedges[after(1)]), c2_to_q2);
  return true;
}

}  // namespace quadra::mesh
