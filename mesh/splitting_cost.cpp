// The splitting cost terms (DESIGN §5).
#include "mesh/splitting_cost.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace quadra::mesh {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

/// A chord that leaves a corner under kSharpAngle degrees adds kSharpTier to φ: it is taken only
/// when no candidate without such a corner is valid. A bounded penalty does not do: ℓ = len/a
/// grows as a shrinks, so at fine sizes a short chord at 10° beat the long one across a corridor
/// (spiral at 1e5 quads: min scaled Jacobian 0.08, with the tier 0.72; docs/algorithms.md §2).
constexpr double kSharpAngle = 30.0;
constexpr double kSharpTier = 1000.0;
/// A chord that leaves a corner under kSliverAngle degrees adds kSliverTier more: among chords
/// that all leave sharp corners, one under 1° is the last resort. A ray that met a chord at
/// 0.0066° cut off a needle 4.5e-7 wide, which no fill can give quads a float checker reads as
/// distinct (tests/data/degenerate/dense_smooth_curve.poly.txt at a = 0.0563).
constexpr double kSliverAngle = 1.0;

/// Counter-clockwise angle from direction u to direction w, in degrees, in [0, 360).
double ccw_angle_deg(double ux, double uy, double wx, double wy) {
  double ang = std::atan2(ux * wy - uy * wx, ux * wx + uy * wy) * kDeg;
  if (ang < 0.0) ang += 360.0;
  return ang;
}

double cross(Point2 p, Point2 q) { return p.x * q.y - p.y * q.x; }

}  // namespace

Corner corner_of(const Dcel& dcel, HalfedgeId h) {
  return Corner{dcel.point(dcel.origin(dcel.prev(h))), dcel.point(dcel.origin(h)),
                dcel.point(dcel.target(h))};
}

double corner_angle_deg(const Corner& c) {
  return ccw_angle_deg(c.next.x - c.at.x, c.next.y - c.at.y, c.prev.x - c.at.x, c.prev.y - c.at.y);
}

SplitAngles split_angles_deg(const Corner& c, Point2 q) {
  const double wx = q.x - c.at.x, wy = q.y - c.at.y;
  const double first = ccw_angle_deg(c.next.x - c.at.x, c.next.y - c.at.y, wx, wy);
  return SplitAngles{first, corner_angle_deg(c) - first};
}

double angle_term(const Corner& ci, const Corner& cj) {
  const SplitAngles si = split_angles_deg(ci, cj.at);
  const SplitAngles sj = split_angles_deg(cj, ci.at);
  return angle_term_of_smallest(std::min({si.to_next, si.to_prev, sj.to_next, sj.to_prev}));
}

double angle_term_of_smallest(double smallest_deg) {
  const double tier = smallest_deg < kSliverAngle  ? kSharpTier + kSliverTier
                      : smallest_deg < kSharpAngle ? kSharpTier
                                                   : 0.0;
  return std::clamp((90.0 - smallest_deg) / 90.0, 0.0, 1.0) + tier;
}

double length_term(double length, double a) { return length / a; }

double factor_term(double length, double a, std::uint32_t m) {
  return std::abs(length / a - double(m));
}

double balance_term(double area1, double area2) {
  const double sum = std::abs(area1) + std::abs(area2);
  return sum > 0.0 ? std::abs(std::abs(area1) - std::abs(area2)) / sum : 0.0;
}

double weighted_cost(const CostTerms& t, const CostWeights& w) {
  return w.angle * t.phi + w.length * t.ell + w.factor * t.sigma + w.balance * t.beta;
}

double face_area(const Dcel& dcel, FaceId f) {
  double twice = 0.0;
  dcel.traverse_face(f, [&](HalfedgeId h) {
    twice += cross(dcel.point(dcel.origin(h)), dcel.point(dcel.target(h)));
  });
  return 0.5 * twice;
}

CostTerms chord_cost_terms(const Dcel& dcel, HalfedgeId ci, HalfedgeId cj, double a,
                           std::uint32_t m) {
  const Corner a_corner = corner_of(dcel, ci), b_corner = corner_of(dcel, cj);
  const double len = std::hypot(b_corner.at.x - a_corner.at.x, b_corner.at.y - a_corner.at.y);
  // Piece 1 runs ci ... prev(cj) and closes along the chord cj.at -> ci.at.
  double twice1 = cross(b_corner.at, a_corner.at);
  for (HalfedgeId h = ci; h != cj; h = dcel.next(h))
    twice1 += cross(dcel.point(dcel.origin(h)), dcel.point(dcel.target(h)));
  const double area1 = 0.5 * twice1;
  const double area2 = face_area(dcel, dcel.face_of(ci)) - area1;
  return CostTerms{angle_term(a_corner, b_corner), length_term(len, a), factor_term(len, a, m),
                   balance_term(area1, area2)};
}

}  // namespace quadra::mesh
