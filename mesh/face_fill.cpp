// Stage 5: fill one convex face with strictly convex quads (docs/algorithms-fill.md).
// Order: strictly convex quad → itself; structured patch → transfinite grid; 6/8/10 nodes →
// best template; anything left (or any invalid plan) → the provable ring-and-ladder fallback.
// Every plan is computed and checked exactly before the DCEL is modified.
#include "mesh/face_fill.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "geometry/input_error.hpp"
#include "geometry/precision.hpp"
#include "mesh/chord.hpp"
#include "mesh/fill_plan.hpp"
#include "mesh/quad_templates.hpp"
#include "mesh/ring_fan_fill.hpp"
#include "mesh/structured_fill.hpp"

namespace quadra::mesh {

namespace {

[[noreturn]] void fail(FaceId f, const std::vector<Point2>& ring, const std::string& why) {
  std::ostringstream msg;
  msg.precision(17);
  msg << "fill_face: face " << f.idx() << " cannot be filled (" << why << "); nodes:";
  for (const Point2& p : ring) msg << " (" << p.x << ", " << p.y << ")";
  throw std::logic_error(msg.str());
}

/// Nodes of f that are flat by construction: both half-edges on one construction line
/// (kLineAttribute), so a clockwise turn there is a rounding error of the Steiner node's place.
std::vector<bool> flat_by_construction(const Dcel& dcel, FaceId f,
                                       const Attribute<HalfedgeId, std::uint32_t>& line) {
  const std::vector<HalfedgeId> hs = dcel.face_halfedges(f);
  std::vector<bool> flat(hs.size());
  for (std::size_t i = 0; i < hs.size(); ++i) {
    const std::uint32_t in = line[hs[(i + hs.size() - 1) % hs.size()]], out = line[hs[i]];
    flat[i] = in != kNoTag && in == out;
  }
  return flat;
}

/// Throws unless the ring is even, >= 4 nodes, without zero-angle spikes, turns once around,
/// and is convex or at least star-shaped about a point found strictly inside every edge's left
/// half-plane (slightly reflex nodes come from rounded chord sub-nodes upstream; every plan is
/// checked exactly anyway, and the fallback's proof needs only such a point).
/// Reflex nodes flat by construction (flat[i]) are tolerated even without such a point: the
/// exact checks of every plan still decide (and the fallback then throws if it has no point).
void check_fillable(FaceId f, const std::vector<Point2>& ring, const std::vector<bool>& flat) {
  const std::size_t n = ring.size();
  if (n < 4 || n % 2 != 0) fail(f, ring, std::to_string(n) + " nodes, need an even number >= 4");
  double turning = 0.0;
  std::size_t reflex = n;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &a = ring[(i + n - 1) % n], &b = ring[i], &c = ring[(i + 1) % n];
    const int o = exact_orientation(a, b, c);
    if (o < 0 && reflex == n && !(i < flat.size() && flat[i])) reflex = i;
    if (o == 0 && !strictly_between(a, b, c)) fail(f, ring, "degenerate node " + std::to_string(i));
    const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
    turning += std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  }
  if (turning > 3.0 * std::numbers::pi) fail(f, ring, "boundary winds more than once");
  if (reflex < n && !strict_interior_point(ring))
    fail(f, ring, "reflex node " + std::to_string(reflex) + ", face not star-shaped");
}

/// A face that no method fills and that is thinner than this many ulps of its coordinates
/// (twice its area over its perimeter) is refused as beyond the coordinates' precision rather
/// than reported as a bug: every fill needs interior points strictly inside it, and at a few
/// dozen ulps across the doubles there leave no room (thin-strip stress, docs/robustness.md).
constexpr double kMinUlpsAcross = 1024.0;

/// Throws geometry::InputError, naming the face's place, if ring is thinner than kMinUlpsAcross
/// ulps across; returns otherwise.
void refuse_if_beyond_precision(FaceId f, const std::vector<Point2>& ring) {
  double area2 = 0.0, perimeter = 0.0, largest = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 &p = ring[i], &q = ring[(i + 1) % ring.size()];
    area2 += (p.x - ring[0].x) * (q.y - ring[0].y) - (q.x - ring[0].x) * (p.y - ring[0].y);
    perimeter += std::hypot(q.x - p.x, q.y - p.y);
    largest = std::max({largest, std::abs(p.x), std::abs(p.y)});
    cx += p.x / double(ring.size()), cy += p.y / double(ring.size());
  }
  if (!(perimeter > 0.0)) return;
  const double ulp = geometry::ulp(largest), across = std::abs(area2) / perimeter;
  if (!(across < kMinUlpsAcross * ulp)) return;
  std::ostringstream msg;
  msg.precision(17);
  msg << "the polygon is too thin near (" << cx << ", " << cy
      << ") for the precision of its coordinates: ";
  msg.precision(3);
  msg << "a face of " << ring.size() << " nodes there is " << across / ulp << " ulps (" << ulp
      << ") across, and no strictly convex quads of doubles fill it (face " << f.idx()
      << "); move the polygon nearer the origin or use another size";
  throw geometry::InputError(msg.str());
}

/// Below this scaled Jacobian a strictly convex quad is "numerically flat": a float check (a
/// reader, meshcheck) may see a 180° corner, so the next method is tried (the fallback splits
/// such a corner by a ray to the centre). A quality choice, validity stays exact.
constexpr double kRobustJacobian = 1e-9;

/// A template whose worst quad is below this is compared with the fallback, which may do
/// better where the face has a nearly flat node the templates can only use as a corner (a
/// lake's 179.4° vertex between two boundary sub-nodes: template 0.011).
constexpr double kPoorTemplate = 0.05;
/// ... and replaced by it only if the fallback's worst quad reaches this: where the template is
/// poor because of a sharp input corner, the fallback's ring only adds middling quads
/// (randsimple1000 at 1e4 quads: p01 0.349 → 0.329 when any better fallback was taken).
constexpr double kFallbackGain = 0.15;

bool is_strictly_convex_quad(const std::vector<Point2>& r) {
  return r.size() == 4 && strictly_convex_quad(r[0], r[1], r[2], r[3]) &&
         scaled_jacobian(r[0], r[1], r[2], r[3]) >= kRobustJacobian;
}

bool robust(const FillPlan& plan) {
  return plan_is_valid(plan) && plan_min_scaled_jacobian(plan) >= kRobustJacobian;
}

/// The plan for a fillable ring: structured grid, template or fallback, first valid wins, but
/// that a poor template gives way to a fallback that is good enough (kPoorTemplate).
FillPlan choose_plan(const std::vector<Point2>& ring) {
  if (auto corners = structured_corners(ring)) {
    FillPlan plan = structured_plan(ring, *corners);
    if (robust(plan)) return plan;
  }
  auto plan = best_template_plan(ring);
  const bool usable = plan && robust(*plan);
  if (usable && plan_min_scaled_jacobian(*plan) >= kPoorTemplate) return *plan;
  // A fallback that cannot reach kFallbackGain would not replace a usable template (below):
  // its variants' outer layers tell, without their inner plans' template searches. (A dense
  // annulus, rings of 2e4 vertices 12 a apart: all 6 667 poor templates.)
  if (usable && !ring_fan_may_reach(ring, kFallbackGain)) return *plan;
  FillPlan ring_plan = ring_fan_plan(ring);
  const bool fallback_good =
      robust(ring_plan) && plan_min_scaled_jacobian(ring_plan) >= kFallbackGain;
  if (usable && !fallback_good) return *plan;
  if (plan && plan_score(*plan) > plan_score(ring_plan)) return *plan;
  return ring_plan;
}

}  // namespace

FillGrowth fill_growth(const FaceFill& fill) {
  using Kind = FaceFill::Kind;
  if (fill.kind == Kind::kStructured || fill.kind == Kind::kDeferred)
    return structured_growth(fill.n, fill.m);
  if (fill.kind == Kind::kNone || fill.plan.quads.empty()) return {};
  // Euler: I interior nodes and Q quads in one face add I + Q − 1 edges.
  const std::size_t nodes = fill.plan.points.size() - fill.plan.num_boundary,
                    quads = fill.plan.quads.size();
  return {nodes, 2 * (nodes + quads - 1), quads - 1};
}

namespace {

/// choose_plan for face f's ring, its errors raised at f (as a refusal where the coordinates'
/// precision is the cause).
FillPlan general_plan(FaceId f, const std::vector<Point2>& ring) {
  try {
    return choose_plan(ring);
  } catch (const std::logic_error& e) {
    refuse_if_beyond_precision(f, ring);
    fail(f, ring, e.what());
  }
}

/// A fill with n and m set to the sub-edges of the first and second side from these corners.
FaceFill grid_sides(const std::vector<Point2>& ring, const std::array<std::size_t, 4>& corners) {
  FaceFill fill;
  const std::size_t nr = ring.size();
  fill.n = (corners[1] + nr - corners[0]) % nr;
  fill.m = (corners[2] + nr - corners[1]) % nr;
  return fill;
}

/// The structured grid of a ring with these corners, or, where the grid fails its exact check
/// at the coordinates' precision, the general plan.
FaceFill grid_fill(FaceId f, const std::vector<Point2>& ring,
                   const std::array<std::size_t, 4>& corners) {
  FaceFill fill = grid_sides(ring, corners);
  // The structured grid goes in row by row: the general peeler's bookkeeping is not needed.
  FillPlan grid = structured_plan(ring, corners);
  if (robust(grid)) {
    fill.kind = FaceFill::Kind::kStructured;
    fill.plan = std::move(grid);
    return fill;
  }
  fill.plan = general_plan(f, ring);
  fill.kind = FaceFill::Kind::kPlan;
  return fill;
}

}  // namespace

FaceFill plan_face_fill(const Dcel& dcel, FaceId f,
                        const Attribute<HalfedgeId, std::uint32_t>& line, bool defer_grid) {
  FaceFill fill;
  const std::vector<Point2> ring = face_points(dcel, f);
  check_fillable(f, ring, flat_by_construction(dcel, f, line));
  if (is_strictly_convex_quad(ring)) return fill;
  if (const auto corners = structured_corners(ring)) {
    if (!defer_grid) return grid_fill(f, ring, *corners);
    fill = grid_sides(ring, *corners);
    fill.kind = FaceFill::Kind::kDeferred;
    return fill;
  }
  fill.plan = general_plan(f, ring);
  fill.kind = FaceFill::Kind::kPlan;
  return fill;
}

FaceFill plan_deferred_grid(FaceId f, const std::vector<Point2>& ring) {
  const auto corners = structured_corners(ring);
  if (!corners)
    throw std::logic_error("plan_deferred_grid: face " + std::to_string(f.idx()) +
                           " is not a structured patch");
  return grid_fill(f, ring, *corners);
}

void apply_face_fill(Dcel& dcel, FaceId f, const FaceFill& fill) {
  if (fill.kind == FaceFill::Kind::kDeferred)
    throw std::logic_error("apply_face_fill: face " + std::to_string(f.idx()) +
                           " has a deferred grid; plan it first");
  if (fill.kind == FaceFill::Kind::kStructured)
    insert_structured_plan(dcel, f, fill.plan, fill.n, fill.m);
  else if (fill.kind == FaceFill::Kind::kPlan)
    apply_fill_plan(dcel, f, fill.plan);
}

void fill_face(Dcel& dcel, FaceId f, double /*a*/) {
  const auto line = dcel.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  apply_face_fill(dcel, f, plan_face_fill(dcel, f, line));
}

bool is_structured_patch(const Dcel& dcel, FaceId f) {
  return structured_corners(face_points(dcel, f)).has_value();
}

}  // namespace quadra::mesh
