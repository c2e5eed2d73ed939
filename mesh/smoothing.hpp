#pragma once
// Stage 7: validity-guarded smoothing of interior nodes (DESIGN §7).
#include <array>
#include <vector>

#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// Moves interior nodes only (nodes with no boundary half-edge), each move accepted only if
/// every incident quad stays strictly convex and its worst scaled Jacobian does not drop below
/// the old value's (or stays at least 0.8 while their sum rises); `iterations` sweeps, each colour
/// after colour of a fixed colouring of the nodes (no two of one colour share a quad), one colour's
/// nodes on `threads` threads (0: the hardware's). The result is the same for every thread count
/// (deterministic). Input/Output: an all-quad dcel; node coordinates change, topology does not.
void smooth(Dcel& dcel, int iterations, int threads = 0);

namespace detail {
/// Gradient (per unit length) of the score smoothing's ascent step climbs, at a node placed at p
/// whose link ring is `link` (A_0, B_0, A_1, B_1, …, counter-clockwise: quad j is
/// (p, A_j, B_j, A_{j+1})): the sum over the quads of s − 4 (0.8 − s)² below 0.8, s else, s
/// the quad's scaled Jacobian. Every quad strictly convex at p; NaN if the ring is not 3 or more
/// quads or a far corner B_j is not a strict left turn. For tests.
Point2 smoothing_score_gradient(const Point2& p, const std::vector<Point2>& link);

/// What smoothing knows of the quads around a node at one position: all strictly convex (and
/// none below the rejection bound), their least and summed scaled Jacobian and summed score.
struct SmoothingQuality {
  bool valid = false;
  double min_sj = 0.0, sum_sj = 0.0, score = 0.0;
};

/// Smoothing's quality of a node's quads at p (link ring as smoothing_score_gradient), invalid
/// if one is not strictly convex or, with reject_below, below it. The ring must be valid (3 or
/// more quads, every far corner a strict left turn). For tests.
SmoothingQuality smoothing_local_quality(const Point2& p, const std::vector<Point2>& link,
                                         double reject_below);

/// Smoothing's angle-based target for a node at p with this link ring (as
/// smoothing_score_gradient): the mean over the link vertices V of p rotated about V onto the
/// bisector of the link polygon's angle at V. The ring must be valid. For tests.
Point2 smoothing_angle_target(const Point2& p, const std::vector<Point2>& link);

/// The same computed one link vertex at a time (the reference the sweeps' two-at-a-time loop
/// must equal to the bit). For tests.
Point2 smoothing_angle_target_one_by_one(const Point2& p, const std::vector<Point2>& link);

/// The same at p0 and p1 at once (the two-lane evaluation the sweeps use): equal, to the bit, to
/// two calls of smoothing_local_quality. For tests.
std::array<SmoothingQuality, 2> smoothing_local_quality_pair(const Point2& p0, const Point2& p1,
                                                             const std::vector<Point2>& link,
                                                             double reject_below);
}  // namespace detail

}  // namespace quadra::mesh
