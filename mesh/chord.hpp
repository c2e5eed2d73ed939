#pragma once
// Chords: the edges that the decomposition and the splitters add, subdivided with parity.
#include <cstdint>

#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// Parity-correct segment count of a chord of the given length: the count m >= 1 nearest
/// length / a with m ≡ n1 (mod 2), where n1 is the number of sub-edges the chord leaves on
/// one side of the face (DESIGN §4). Inputs: length, a > 0 in polygon units; n1 >= 1.
std::uint32_t parity_chord_count(double length, double a, std::uint32_t n1);

/// Splits face f by a straight chord from origin(ei) to origin(ej) made of m equal segments
/// (m − 1 new interior nodes). Returns the new face (see Dcel::split_face for which side).
FaceId add_chord(Dcel& dcel, FaceId f, HalfedgeId ei, HalfedgeId ej, std::uint32_t m);

/// Number of half-edges from ei (inclusive) to ej (exclusive) along their common cycle.
std::uint32_t cycle_distance(const Dcel& dcel, HalfedgeId ei, HalfedgeId ej);

}  // namespace quadra::mesh
