#pragma once
// The splitting cost c1·φ + c2·ℓ + c3·σ + c4·β of a chord (DESIGN §5), as reusable terms.
// These are scores, computed in doubles; they never take a geometric decision.
#include <cstdint>

#include "mesh/dcel.hpp"
#include "mesh/mesh_options.hpp"

namespace quadra::mesh {

/// A face corner: a node and its neighbours along the face cycle (the face on the left of
/// prev -> at -> next, so its interior angle is swept counter-clockwise from next to prev).
struct Corner {
  Point2 prev;  ///< node before `at` on the face cycle
  Point2 at;    ///< the corner's node
  Point2 next;  ///< node after `at` on the face cycle
};

/// The corner of the face of h at origin(h): (origin(prev h), origin(h), target(h)).
[[nodiscard]] Corner corner_of(const Dcel& dcel, HalfedgeId h);

/// Interior angle of a corner in degrees, in (0, 360) (floating point; a score, not a decision).
[[nodiscard]] double corner_angle_deg(const Corner& c);

/// The two angles (degrees) into which a chord from c.at towards q cuts the corner c: first the
/// piece from the edge to next, then the piece up to the edge to prev. Floating point.
struct SplitAngles {
  double to_next;  ///< angle between the edge at -> next and the chord
  double to_prev;  ///< angle between the chord and the edge at -> prev
};
[[nodiscard]] SplitAngles split_angles_deg(const Corner& c, Point2 q);

/// φ's tier for a chord leaving an angle under 1° (kSliverAngle): a cost at least this is a last
/// resort, as thin as a sliver.
inline constexpr double kSliverTier = 1e6;

/// φ: (90° − smallest of the four angles the chord ci.at–cj.at makes with the edges incident at
/// both ends)₊ / 90° ∈ [0, 1], plus 1000 when that angle is under 30° (such a chord loses to
/// every chord without one) and kSliverTier more under 1°. Inputs: the corners at both chord
/// ends.
[[nodiscard]] double angle_term(const Corner& ci, const Corner& cj);

/// φ from the smallest of those four angles (degrees): what angle_term returns for it.
[[nodiscard]] double angle_term_of_smallest(double smallest_deg);

/// ℓ = chord length / a.
[[nodiscard]] double length_term(double length, double a);

/// σ = |length / a − m|, m the chord's parity-correct segment count.
[[nodiscard]] double factor_term(double length, double a, std::uint32_t m);

/// β = |A1 − A2| / (A1 + A2) ∈ [0, 1] for the areas of the two pieces (0 if both are 0).
[[nodiscard]] double balance_term(double area1, double area2);

/// The four cost terms of one candidate chord.
struct CostTerms {
  double phi = 0.0;    ///< angle term
  double ell = 0.0;    ///< length term
  double sigma = 0.0;  ///< factor term
  double beta = 0.0;   ///< balance term
};

/// c1·φ + c2·ℓ + c3·σ + c4·β with the given weights.
[[nodiscard]] double weighted_cost(const CostTerms& t, const CostWeights& w);

/// Signed area (shoelace) of the outer cycle of face f; O(size f).
[[nodiscard]] double face_area(const Dcel& dcel, FaceId f);

/// All four terms, exactly, for a straight chord between the origins of ci and cj on the same
/// face cycle with m segments: φ, ℓ, σ from the corners, β from the two pieces' shoelace areas.
/// O(size of the face); meant for small faces (the splitters). Input: a > 0.
[[nodiscard]] CostTerms chord_cost_terms(const Dcel& dcel, HalfedgeId ci, HalfedgeId cj, double a,
                                         std::uint32_t m);

}  // namespace quadra::mesh
