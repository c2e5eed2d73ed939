#pragma once
// Stage 4: templates, structured fill and the guaranteed fallback (DESIGN §6).
#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// Turns one face (convex or star-shaped about its centroid region, flat 180° nodes allowed,
/// an even number of boundary half-edges) into strictly convex quads, adding interior nodes
/// only (boundary nodes are shared with neighbours). Uses: the face itself when it is a
/// strictly convex quad; templates for 6, 8, 10 nodes; a structured grid (transfinite
/// interpolation) for quad-like faces with matching opposite side counts; otherwise the
/// provable ring-and-fan fallback. Throws std::logic_error if the face cannot be filled (a bug).
void fill_face(Dcel& dcel, FaceId f, double a);

/// True if f has 4 corners (nodes whose interior angle is clearly below 180°), all others flat,
/// and opposite sides have equal sub-edge counts: the case for a structured grid.
bool is_structured_patch(const Dcel& dcel, FaceId f);

}  // namespace quadra::mesh
