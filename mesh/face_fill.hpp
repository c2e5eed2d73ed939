#pragma once
// Stage 5: templates, structured fill and the guaranteed fallback (DESIGN §6).
#include <cstddef>
#include <cstdint>

#include "mesh/dcel.hpp"
#include "mesh/fill_plan.hpp"

namespace quadra::mesh {

/// Turns one face (convex or star-shaped about its centroid region, flat 180° nodes allowed,
/// an even number of boundary half-edges) into strictly convex quads, adding interior nodes
/// only (boundary nodes are shared with neighbours). Uses: the face itself when it is a
/// strictly convex quad; templates for 6, 8, 10 nodes; a structured grid (transfinite
/// interpolation) for quad-like faces with matching opposite side counts; otherwise the
/// provable ring-and-fan fallback. Throws std::logic_error if the face cannot be filled (a bug).
void fill_face(Dcel& dcel, FaceId f, double a);

/// What fill_face inserts into one face: nothing (it is a strictly convex quad already), a
/// structured grid of n × m quads, or a general plan; kDeferred is a structured patch whose grid
/// is not computed yet (plan_face_fill with defer_grid).
struct FaceFill {
  enum class Kind { kNone, kStructured, kPlan, kDeferred } kind = Kind::kNone;  ///< which one
  FillPlan plan;             ///< the quads to insert
  std::size_t n = 0, m = 0;  ///< structured or deferred: sub-edges of the first and second side
};

/// The records apply_face_fill adds for fill; for kDeferred, those of its grid (n × m quads),
/// which is what its plan adds unless the grid fails its exact check at the coordinates'
/// precision and the face gets a general plan instead.
FillGrowth fill_growth(const FaceFill& fill);

/// fill_face's plan for face f, computed without changing the dcel: several threads may plan
/// faces of one dcel at once. line = the dcel's kLineAttribute half-edge attribute (fetched
/// once, on the calling thread, since fetching may create it). With defer_grid, a structured
/// patch gets kind kDeferred and its n, m only (its grid is made later, by plan_deferred_grid
/// from the face's ring, or by a call without defer_grid).
/// Throws as fill_face does.
FaceFill plan_face_fill(const Dcel& dcel, FaceId f,
                        const Attribute<HalfedgeId, std::uint32_t>& line, bool defer_grid = false);

/// The plan of a face that plan_face_fill deferred (its checks passed then), from its ring
/// (face_points) alone: the n × m grid, or where that fails its exact check, a general plan.
/// The first pass's checks of the face are not repeated. Throws as fill_face does.
FaceFill plan_deferred_grid(FaceId f, const std::vector<Point2>& ring);

/// Inserts a plan made by plan_face_fill for f (no other change to f since). Adds interior nodes
/// only, so the plans of other faces stay valid.
void apply_face_fill(Dcel& dcel, FaceId f, const FaceFill& fill);

/// True if f has 4 corners (nodes whose interior angle is clearly below 180°), all others flat,
/// and opposite sides have equal sub-edge counts: the case for a structured grid.
bool is_structured_patch(const Dcel& dcel, FaceId f);

}  // namespace quadra::mesh
