// Ring-and-ladder fallback.
//
// Proof sketch (full text in docs/algorithms-fill.md). Let the face be convex with nodes
// b_0 … b_{N−1} (CCW, flat nodes allowed, N even) and c strictly inside (strictly left of every
// edge line). Put p_i = c + s_i (b_i − c) with 0 < s_i < 1. Seen from c the b_i are in strictly
// increasing angular order with gaps θ_i ∈ (0°, 180°). Ring quad (b_i, b_{i+1}, p_{i+1}, p_i):
//  * at b_i and b_{i+1}: p_i, p_{i+1} lie strictly left of the edge line b_i b_{i+1} (signed
//    distance (1 − s) d_i > 0, d_i that of c);
//  * at p_{i+1}: p_i lies strictly left of the line b_{i+1} -> c, since b_i does (0 < θ_i < 180°);
//  * at p_i: p_{i+1} lies strictly left of the line p_i -> b_i for the same reason.
// So every ring quad is strictly convex, whatever the s_i. With s_i = r / |b_i − c| the p_i lie
// on a circle in strict angular order, so the inner polygon is strictly convex, and any four of
// its vertices in cyclic order form a strictly convex quad: the ladder quads
// (p_{s+j}, p_{s+j+1}, p_{s−2−j}, p_{s−1−j}) tile it. Flat boundary nodes are never quad corners
// of 180°: each b_i is a corner of exactly two ring quads, each with one boundary edge at b_i.
#include "mesh/ring_fan_fill.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "mesh/quad_templates.hpp"

namespace quadra::mesh {

namespace {

bool strictly_inside(const std::vector<Point2>& ring, const Point2& c) {
  for (std::size_t i = 0; i < ring.size(); ++i)
    if (exact_orientation(ring[i], ring[(i + 1) % ring.size()], c) <= 0) return false;
  return true;
}

double dist(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// Inner ring points p_i = c + s_i (b_i − c), s_i = scale(i).
template <class Scale>
std::vector<Point2> inner_ring(const std::vector<Point2>& ring, const Point2& c, Scale scale) {
  std::vector<Point2> out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const double s = scale(i);
    out.push_back({c.x + s * (ring[i].x - c.x), c.y + s * (ring[i].y - c.y)});
  }
  return out;
}

/// Quads of the inner polygon (indices 0..n−1 local): best template if small, else the ladder.
std::optional<FillPlan> inner_plan(const std::vector<Point2>& inner) {
  std::optional<FillPlan> best = best_template_plan(inner);
  FillPlan ladder;
  ladder.points = inner;
  ladder.num_boundary = std::uint32_t(inner.size());
  std::vector<std::uint32_t> v(inner.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::uint32_t(i);
  ladder.quads = ladder_quads(inner, v);  // empty when no rotation has only convex rungs
  if (ladder.quads.empty()) return best;
  if (!best || plan_score(ladder) > plan_score(*best)) best = std::move(ladder);
  return best;
}

/// The whole plan: ring quads, then the inner plan shifted behind the ring nodes.
FillPlan assemble(const std::vector<Point2>& ring, const FillPlan& inner) {
  const auto n = std::uint32_t(ring.size());
  FillPlan plan;
  plan.points = ring;
  plan.num_boundary = n;
  plan.points.insert(plan.points.end(), inner.points.begin(), inner.points.end());
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    plan.quads.push_back({i, j, n + j, n + i});
  }
  for (PlanQuad q : inner.quads) {
    for (auto& v : q) v += n;
    plan.quads.push_back(q);
  }
  return plan;
}

/// Turn (radians) of the ring at node i: the angle between the incoming and outgoing edges.
double turn_at(const std::vector<Point2>& ring, std::size_t i) {
  const std::size_t n = ring.size();
  const Point2 &a = ring[(i + n - 1) % n], &b = ring[i], &c = ring[(i + 1) % n];
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
  return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
}

/// Turns below this are flat nodes (sub-nodes of a side), not corners.
constexpr double kCornerTurn = 10.0 * 3.14159265358979 / 180.0;
/// Share of the gap to its node by which a flat node's inner copy is pushed out (ring_fan_plan).
constexpr double kFlatPush = 0.4;

/// Nodes whose turn is below kCornerTurn.
std::vector<bool> flat_nodes(const std::vector<Point2>& ring) {
  std::vector<bool> flat(ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i) flat[i] = turn_at(ring, i) < kCornerTurn;
  return flat;
}

/// Largest share of its gap to its edges by which a flat node's copy is bulged (bulged_copy).
constexpr double kBulge = 0.6;

/// v moved out along the mean outward normal of the edges p–b and b–q (counter-clockwise) by w
/// times the least of its distances to their lines and cap: for w < 1 it stays strictly inside
/// both lines, and within cap of where it was.
Point2 pushed_out(const Point2& p, const Point2& b, const Point2& q, const Point2& v, double w,
                  double cap) {
  const double l1 = std::hypot(b.x - p.x, b.y - p.y), l2 = std::hypot(q.x - b.x, q.y - b.y);
  if (!(l1 > 0.0) || !(l2 > 0.0)) return v;
  const double n1x = (b.y - p.y) / l1, n1y = (p.x - b.x) / l1;
  const double n2x = (q.y - b.y) / l2, n2y = (b.x - q.x) / l2;
  const double d =
      std::min({(b.x - v.x) * n1x + (b.y - v.y) * n1y, (b.x - v.x) * n2x + (b.y - v.y) * n2y, cap});
  const double nx = n1x + n2x, ny = n1y + n2y, ln = std::hypot(nx, ny);
  if (!(d > 0.0) || !(ln > 0.0)) return v;
  return {v.x + w * d * nx / ln, v.y + w * d * ny / ln};
}

/// The copy of the ring scaled by t about c, with every run of flat nodes bulged out towards its
/// side: the copy of a flat node moves out (pushed_out) by kBulge·sin(π u) of its least distance
/// to its two edges' lines (u its place in the run, by index). A run copied flat would leave
/// 180° corners (or, on a thin face, rungs along one side); bulged, it is a strictly convex
/// chain, and it moves across the side only, so close neighbours keep their order.
std::vector<Point2> bulged_copy(const std::vector<Point2>& ring, const Point2& c, double t,
                                const std::vector<bool>& flat) {
  const std::size_t n = ring.size();
  std::vector<Point2> out = inner_ring(ring, c, [t](std::size_t) { return t; });
  // The copy of a convex face lies (1 − t)·r inside it, r the distance from c to the boundary:
  // a push capped there cannot reach another side (on a star-shaped face it might; every
  // variant is checked exactly anyway).
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &p = ring[i], &q = ring[(i + 1) % n];
    const double l = std::hypot(q.x - p.x, q.y - p.y);
    if (l > 0.0) r = std::min(r, ((q.x - p.x) * (c.y - p.y) - (q.y - p.y) * (c.x - p.x)) / l);
  }
  const double cap = (1.0 - t) * std::max(r, 0.0);  // no push if rounding puts c on an edge
  std::size_t first = n;
  for (std::size_t i = 0; i < n && first == n; ++i)
    if (!flat[i]) first = i;
  if (first == n) return out;
  for (std::size_t k0 = first, steps = 0; steps < n;) {
    std::size_t len = 1;
    while (flat[(k0 + len) % n]) ++len;
    for (std::size_t j = 1; j < len; ++j) {
      const std::size_t i = (k0 + j) % n;
      const double w = kBulge * std::sin(3.14159265358979 * double(j) / double(len));
      out[i] = pushed_out(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n], out[i], w, cap);
    }
    k0 = (k0 + len) % n, steps += len;
  }
  return out;
}

/// Mean of the nodes turning by more than 10° (clearly corners, not rounded flat nodes).
std::optional<Point2> sharp_corner_mean(const std::vector<Point2>& ring) {
  const std::size_t n = ring.size();
  Point2 sum{};
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (turn_at(ring, i) > kCornerTurn) sum.x += ring[i].x, sum.y += ring[i].y, ++k;
  if (k < 3) return std::nullopt;
  return Point2{sum.x / double(k), sum.y / double(k)};
}

/// Points tried as the fan's centre, in order: the mean of the strictly convex nodes, of the
/// sharp corners, the area centroid, the vertex mean (none is checked to be inside).
std::vector<Point2> centre_candidates(const std::vector<Point2>& ring) {
  const std::size_t n = ring.size();
  Point2 corners{}, all{};
  std::size_t k = 0;
  double a2 = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &p = ring[i], &q = ring[(i + 1) % n];
    all.x += p.x / double(n), all.y += p.y / double(n);
    if (exact_orientation(ring[(i + n - 1) % n], p, q) > 0) corners.x += p.x, corners.y += p.y, ++k;
    const double w = p.x * q.y - q.x * p.y;
    a2 += w, cx += (p.x + q.x) * w, cy += (p.y + q.y) * w;
  }
  std::vector<Point2> tries;
  if (k > 0) tries.push_back({corners.x / double(k), corners.y / double(k)});
  if (auto sharp = sharp_corner_mean(ring)) tries.push_back(*sharp);
  if (a2 > 0.0) tries.push_back({cx / (3.0 * a2), cy / (3.0 * a2)});
  tries.push_back(all);
  return tries;
}

/// Distance from c to the nearest node of ring.
double nearest_node(const std::vector<Point2>& ring, const Point2& c) {
  double d = dist(ring[0], c);
  for (const Point2& b : ring) d = std::min(d, dist(b, c));
  return d;
}

/// The fan's centre is crowded when it is nearer a node than this share of the face's extent:
/// the circles' inner ring (radius a share of that distance) then bunches to a point.
constexpr double kCrowdedCentre = 1e-3;

/// Largest extent (width or height) of the ring's bounding box.
double extent(const std::vector<Point2>& ring) {
  double x0 = ring[0].x, x1 = x0, y0 = ring[0].y, y1 = y0;
  for (const Point2& b : ring)
    x0 = std::min(x0, b.x), x1 = std::max(x1, b.x), y0 = std::min(y0, b.y), y1 = std::max(y1, b.y);
  return std::max(x1 - x0, y1 - y0);
}

/// The fan's centre: first (the first strictly interior candidate) unless it is crowded
/// (kCrowdedCentre); then the strictly interior candidate farthest from every node (a thin
/// face's mean of convex nodes was 3e-7 from a node across a face 5e-3 long: its circles put 40
/// nodes within 1e-9, which a float checker reads as one).
Point2 roomy_centre(const std::vector<Point2>& ring, const Point2& first) {
  double best_d = nearest_node(ring, first);
  if (best_d >= kCrowdedCentre * extent(ring)) return first;
  Point2 best = first;
  for (const Point2& c : centre_candidates(ring)) {
    if (!strictly_inside(ring, c)) continue;
    if (const double d = nearest_node(ring, c); d > best_d) best = c, best_d = d;
  }
  return best;
}

/// An inner ring is crowded when two consecutive points are nearer than this share of the
/// ring's shortest edge: its quads would have edges far below any of the face's (and below a
/// float checker's tolerance where the face's edges are near it).
constexpr double kCrowdedInner = 1e-3;

/// Length of ring's shortest edge.
double shortest_edge(const std::vector<Point2>& ring) {
  double shortest = dist(ring[0], ring.back());
  for (std::size_t i = 0; i + 1 < ring.size(); ++i)
    shortest = std::min(shortest, dist(ring[i], ring[i + 1]));
  return shortest;
}

/// Whether two consecutive points of inner are nearer than kCrowdedInner times `shortest`, the
/// face's shortest edge.
bool crowded(const std::vector<Point2>& inner, double shortest) {
  for (std::size_t i = 0; i < inner.size(); ++i)
    if (dist(inner[i], inner[(i + 1) % inner.size()]) < kCrowdedInner * shortest) return true;
  return false;
}

/// Bound on plan_score's mean term (1e-3 times a mean of scaled Jacobians, each at most 1 up
/// to rounding): a plan whose worst quad is lo scores at most lo plus this.
constexpr double kMeanTermBound = 2e-3;

/// The least scaled Jacobian of the ring quads (b_i, b_i+1, p_i+1, p_i) between ring and inner,
/// or nullopt if one is not strictly convex (exact).
std::optional<double> ring_quads_min_jacobian(const std::vector<Point2>& ring,
                                              const std::vector<Point2>& inner) {
  const std::size_t n = ring.size();
  double lo = 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (!strictly_convex_quad(ring[i], ring[j], inner[j], inner[i])) return std::nullopt;
    lo = std::min(lo, scaled_jacobian(ring[i], ring[j], inner[j], inner[i]));
  }
  return lo;
}

}  // namespace

std::optional<Point2> strict_interior_point(const std::vector<Point2>& ring) {
  for (const Point2& c : centre_candidates(ring))
    if (strictly_inside(ring, c)) return c;
  return std::nullopt;
}

std::vector<PlanQuad> ladder_quads(const std::vector<Point2>& pts,
                                   const std::vector<std::uint32_t>& v) {
  const std::size_t n = v.size();
  const std::size_t step = n > 32 ? n / 16 : 1;
  std::vector<std::size_t> starts;
  for (std::size_t s = 0; s < n / 2; s += step) starts.push_back(s);
  // Starts at the corners too: on a needle with flat sides the ladder must begin at the tip
  // (or the pairs slide onto one side); s and s + n/2 give the same ladder.
  std::vector<Point2> ring(n);
  for (std::size_t i = 0; i < n; ++i) ring[i] = pts[v[i]];
  for (std::size_t i = 0; i < n; ++i)
    if (turn_at(ring, i) >= kCornerTurn) {
      starts.push_back(i % (n / 2));
      starts.push_back((i + 1) % n % (n / 2));
    }
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  std::vector<PlanQuad> best;
  double best_score = -3.0;
  for (std::size_t s : starts) {
    std::vector<PlanQuad> quads;
    double lo = 1.0;
    for (std::size_t j = 0; j + 2 <= n / 2; ++j) {
      const PlanQuad q{v[(s + j) % n], v[(s + j + 1) % n], v[(s + 2 * n - 2 - j) % n],
                       v[(s + 2 * n - 1 - j) % n]};
      const Point2 &a = pts[q[0]], &b = pts[q[1]], &c = pts[q[2]], &d = pts[q[3]];
      // Exact: a polygon with flat runs can give degenerate rungs (both pairs on one side).
      if (!strictly_convex_quad(a, b, c, d)) {
        lo = -3.0;
        break;
      }
      lo = std::min(lo, scaled_jacobian(a, b, c, d));
      quads.push_back(q);
    }
    if (lo > best_score) best_score = lo, best = std::move(quads);
  }
  return best;
}

namespace {

/// The inner rings tried about the centre (strictly inside), in the order they are tried.
std::vector<std::vector<Point2>> inner_variants(const std::vector<Point2>& ring,
                                                const Point2& centre) {
  const double dmin = nearest_node(ring, centre);
  std::vector<std::vector<Point2>> variants;
  for (double rho : {0.5, 0.35, 0.7})  // circles first: valid by construction
    variants.push_back(inner_ring(
        ring, centre, [&](std::size_t i) { return rho * dmin / dist(ring[i], centre); }));
  for (double t : {0.5, 0.65})  // scaled copies: better shaped, checked exactly
    variants.push_back(inner_ring(ring, centre, [&](std::size_t) { return t; }));
  // Scaled copies with the flat nodes pushed out: a copy of a flat node is flat in the copy
  // (the inner quad would have a 180° corner); nearer its node it is a strict corner. This
  // fills thin faces where the circles, sized by the nearest node, leave the face.
  const std::vector<bool> flat = flat_nodes(ring);
  for (double t : {0.5, 0.65})
    variants.push_back(inner_ring(
        ring, centre, [&](std::size_t i) { return flat[i] ? t + kFlatPush * (1.0 - t) : t; }));
  for (double t : {0.5, 0.65}) variants.push_back(bulged_copy(ring, centre, t, flat));
  return variants;
}

/// The best valid ring-and-ladder plan about the centre c (strictly inside), if any.
std::optional<FillPlan> plan_about(const std::vector<Point2>& ring, const Point2& centre) {
  const std::vector<std::vector<Point2>> variants = inner_variants(ring, centre);
  // The best valid plan of the variants that are (or are not) crowded; a crowded one is taken
  // only when no other is valid.
  const double shortest = shortest_edge(ring);
  std::vector<bool> is_crowded;
  for (const auto& inner : variants) is_crowded.push_back(crowded(inner, shortest));
  auto best_of = [&](bool take_crowded) {
    std::optional<FillPlan> best;
    double best_score = -3.0;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      if (is_crowded[v] != take_crowded) continue;
      const std::vector<Point2>& inner = variants[v];
      // The ring quads first: the inner plan's template search is most of a variant's cost,
      // and a variant with an invalid ring quad, or one whose worst ring quad leaves its score
      // no way above the best so far, cannot win (the same choice as assembling every variant).
      const std::optional<double> ring_min = ring_quads_min_jacobian(ring, inner);
      if (!ring_min || *ring_min + kMeanTermBound <= best_score) continue;
      const std::optional<FillPlan> ip = inner_plan(inner);
      if (!ip) continue;
      FillPlan plan = assemble(ring, *ip);
      if (!plan_is_valid(plan)) continue;
      const double score = plan_score(plan);
      if (score > best_score) best_score = score, best = std::move(plan);
    }
    return best;
  };
  std::optional<FillPlan> best = best_of(false);
  if (!best) best = best_of(true);
  return best;
}

}  // namespace

bool ring_fan_may_reach(const std::vector<Point2>& ring, double min_jacobian) {
  const std::optional<Point2> first = strict_interior_point(ring);
  if (!first) return true;  // ring_fan_plan says why it cannot fill the ring
  const Point2 c = roomy_centre(ring, *first);
  // The centres ring_fan_plan may use: c, and the first point where c gives no valid plan.
  for (const Point2& centre : {c, *first})
    for (const std::vector<Point2>& inner : inner_variants(ring, centre)) {
      const std::optional<double> ring_min = ring_quads_min_jacobian(ring, inner);
      if (ring_min && *ring_min >= min_jacobian) return true;
    }
  return false;
}

FillPlan ring_fan_plan(const std::vector<Point2>& ring) {
  const std::optional<Point2> first = strict_interior_point(ring);
  if (!first) throw std::logic_error("ring fallback: no strictly interior point found");
  const Point2 c = roomy_centre(ring, *first);
  std::optional<FillPlan> best = plan_about(ring, c);
  // A face a few ulps across may fill about the first point only (MeshFuzzRegression).
  if (!best && c != *first) best = plan_about(ring, *first);
  if (!best) throw std::logic_error("ring fallback: no variant passed the exact convexity check");
  return *best;
}

}  // namespace quadra::mesh
