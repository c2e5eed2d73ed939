#pragma once
// Needle tips: a ladder of two-segment rungs across a sharp corner, and a kite at the tip.
#include <optional>

#include "mesh/dcel.hpp"
#include "mesh/face_shape.hpp"

namespace quadra::mesh {

/// Corners sharper than this (degrees) are needle tips for cut_needle.
inline constexpr double kNeedleDeg = 25.0;

/// The sharpest corner of shape s under kNeedleDeg (lowest index on ties), as an index into
/// s.corners; nullopt if none. cut_needle cuts only at such a tip. O(corners).
std::optional<std::size_t> needle_tip(const FaceShape& s);

/// If the convex face f (its shape s) has a corner sharper than kNeedleDeg, cuts its narrow
/// part off as a ladder (docs/algorithms.md §3, "Needle tips"): rungs of 2 segments from the
/// k-th node after the tip to the k-th node before it, k = 2 … K, while the rung stays under
/// 1.5 a and meets both sides at 60° or more; the hexagons between rungs are left to the
/// templates (two trapezoids each), and the hexagon at the tip is cut into a kite: the quad
/// (tip, p1, X, q1) and two quads (p1, p2, c2, X), (X, c2, q2, q1), X just past the middle of
/// p1-q1. Only the tip quad keeps the sharp angle. Input: dcel, f, s = face_shape(dcel, f), a >
/// 0 (element size). Output: true if it cut (f is then the rest of the face, beyond rung K, to
/// be split further), false if f has no such corner or no rung fits (dcel unchanged).
bool cut_needle(Dcel& dcel, FaceId f, const FaceShape& s, double a);

}  // namespace quadra::mesh
