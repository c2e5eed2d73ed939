// Validity-guarded smoothing of interior nodes (DESIGN §7, docs/algorithms-fill.md).
//
// Per interior node P (every incident face a quad, no boundary edge at P), O(valence):
//  * target T_a: angle-based (Zhou–Shimada): for each vertex V of P's link polygon (edge and
//    diagonal neighbours, CCW), rotate P about V onto the bisector of the link angle at V; T_a is
//    the mean of these rotated positions;
//  * target T_l: the mean of the edge neighbours (plain Laplacian).
//  * an ascent step on the incident quads' score, along its exact gradient, where the node has
//    a quad below kAscentBelow.
// Each is tried at twice the step, then the full step, then backtracking (1/2, 1/4, 1/8), in that
// order; the first is accepted if every incident quad stays strictly convex (exact orientation
// of all corners) and either their summed score rises while their worst scaled Jacobian stays at
// least min(old worst, kGood), or, when the old worst is below kGood, that worst rises. The score
// of a quad is its scaled Jacobian s less 4 (kGood - s)^2 below kGood: one sum that weighs the bad
// quads more, so that (but for the rare worst-raising move) every accepted move raises one global
// sum and the sweeps converge. Stops early when nothing is due, and after `iterations` sweeps in
// any case.
//
// Order and threads. The interior nodes are coloured once, greedily in node id order, from the
// topology only, so that no two nodes of one colour share a quad; a sweep visits colour after
// colour, and the nodes of one colour on several threads (LoopPool). A visit reads only the
// positions of the nodes of the node's quads and writes only the node's own, so the nodes of one
// colour are independent: whatever the thread count or schedule, each computes what it would
// one by one, and the mesh is bit for bit the same for 1, 2 or 16 threads.
//
// Speed and memory (docs/benchmarks.md). The link ring of an interior node (edge and diagonal
// neighbours, counter-clockwise: 2 ids per incident quad) is built before the colouring (on all
// threads for meshes of kMinParallelSetup nodes or more), into one flat array of exactly the
// rings' size; the coordinates are copied into a flat array, written back at the end. A node is
// re-visited only if it or a node of one of its incident quads moved by more than kSettledPoor (the
// moving node had a quad below kGood) or kSettledGood (it had none), in score or worst scaled
// Jacobian, since its last visit; a smaller move is kept but makes no node due. (The outcome of
// smooth_node is a deterministic function of exactly those positions, so the due set, and the mesh,
// do not depend on the thread count.) Without a threshold the sweeps would chase gains of 1e-6 for
// ever: at 1e5 quads on norway, 86% of the nodes still moved in the 20th sweep; with it (3e-4,
// plain steps), 10% were visited in the 40th and 2% moved in the 55th. A candidate is rejected at
// its first invalid corner or first quad below the old minimum (the acceptance test needs both to
// fail), which is again the same decision as computing everything. The angle target needs no
// trigonometry and the scaled Jacobians use inverse edge lengths, each edge P-A inverted once per
// candidate. Candidates are evaluated two at a time in SSE2 lanes (local_quality_pair), each lane
// doing local_quality's operations in its order: the same decisions, a fifth less time.
#include "mesh/smoothing.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "mesh/deadline.hpp"
#include "mesh/fill_plan.hpp"
#include "mesh/loop_pool.hpp"

namespace quadra::mesh {

namespace {

/// The quads around an interior node P as its link ring A_0, B_0, A_1, B_1, …: quad j is
/// (P, A_j, B_j, A_{j+1}), counter-clockwise (A edge neighbours, B diagonal ones).
struct Fan {
  const std::uint32_t* link = nullptr;
  std::size_t quads = 0;
  [[nodiscard]] std::size_t size() const { return quads; }
  [[nodiscard]] std::uint32_t a(std::size_t j) const { return link[2 * j]; }
  [[nodiscard]] std::uint32_t b(std::size_t j) const { return link[2 * j + 1]; }
  [[nodiscard]] std::uint32_t c(std::size_t j) const {
    return link[j + 1 == quads ? 0 : 2 * j + 2];
  }
};

/// The number of quads around n if n is interior (every incident face a quad, no boundary
/// half-edge at n) with >= 3 of them, else 0; with out given, also writes n's link ring there
/// (2 ids per quad). The outgoing half-edges come counter-clockwise, so quad j's last node C is
/// quad j+1's first node A.
std::uint32_t interior_ring(const Dcel& dcel, NodeId n, std::uint32_t* out) {
  if (dcel.is_removed(n) || !dcel.node(n).halfedge.valid()) return 0;
  // The rotation of Dcel::for_each_outgoing, written out: no std::function call per half-edge
  // (this loop runs twice per node of a 1e6-quad mesh).
  const HalfedgeId first = dcel.node(n).halfedge;
  HalfedgeId h = first;
  std::uint32_t quads = 0;
  do {
    const HalfedgeId h1 = dcel.next(h), h2 = dcel.next(h1), h3 = dcel.next(h2);
    if (dcel.face_of(h) == kOuter || dcel.face_of(dcel.twin(h)) == kOuter || dcel.next(h3) != h)
      return 0;
    if (out != nullptr) {
      out[2 * quads] = dcel.origin(h1).idx();
      out[2 * quads + 1] = dcel.origin(h2).idx();
    }
    ++quads;
    h = dcel.twin(dcel.prev(h));
  } while (h != first);
  return quads >= 3 ? quads : 0;
}

/// Quads at or above this scaled Jacobian are good: a move may lower the worst incident one if
/// it stays this good (among good quads the mean is what is left to gain), and the score
/// penalises only what is below it (docs/algorithms-fill.md, "Smoothing").
constexpr double kGood = 0.8;

/// A move gaining at most this much, in score and in worst scaled Jacobian, is kept but makes no
/// neighbour due again: kSettledPoor where the node's worst quad was below kGood (the worst
/// quads, what the 1st percentile and the minimum measure), kSettledGood elsewhere (the bulk,
/// where the mean is what is left to gain). One threshold of 1e-3 for both spent a quarter of
/// smoothing's time at 1e6 quads on gains among good quads worth 0.0004–0.0015 of mean SJ at
/// 1e4–1e5 (docs/algorithms-fill.md, "Smoothing").
constexpr double kSettledGood = 2e-3, kSettledPoor = 5e-4;

/// Steps towards a target, tried in this order: twice the way first (over-relaxation: a sweep
/// moves a node about as far as the next sweeps would have, so fewer sweeps are needed; measured
/// on the 9 non-orthogonal shared polygons at 1e4 and 1e5 quads with one threshold of 1e-3: 36%
/// fewer quality evaluations than 3e-4 without it, the means within −0.0002 … +0.0006, p01 within
/// 0.01), then the target itself, then backtracking.
constexpr std::array<double, 5> kSteps{2.0, 1.0, 0.5, 0.25, 0.125};

/// A node whose quads all have at least this scaled Jacobian is not due in the first sweep (it
/// is visited once a neighbour moves): at most 0.001 per quad is left to gain there, and at 1e6
/// quads on norway such nodes were 9% of smoothing's evaluations for no mean SJ at 1e4–1e6
/// (docs/algorithms-fill.md, "Smoothing").
constexpr double kDueBelow = 0.999;

/// The ascent step is tried only for nodes with a quad below this scaled Jacobian (and all
/// quads valid): above it the angle and Laplacian targets leave at most 0.05 per quad to gain,
/// and at 1e6 quads on norway the ascent there (its step evaluations and the visits its small
/// moves made due) was 9% of smoothing's quality evaluations, with the exact gradient, for mean
/// SJ 0.0000–0.0006 at 1e4–1e5 (docs/algorithms-fill.md, "The ascent step").
constexpr double kAscentBelow = 0.95;

/// Score of a quad of scaled Jacobian s: s, less 4 (kGood - s)^2 below kGood (its slope 1 at
/// kGood and 7.4 at 0: raising a bad quad counts up to 7 times more than a good one).
inline double quad_score(double s) {
  const double d = kGood - s;
  return d > 0.0 ? s - 4.0 * d * d : s;
}

struct LocalQuality {
  bool valid = true;
  double min_sj = 1.0;
  double sum_sj = 0.0;
  double score = 0.0;  // sum of quad_score over the quads
};

/// The parts of the quads around the node being smoothed that do not depend on its position:
/// scaled Jacobian of the far corner B, inverse lengths of the edges A-B and B-C.
struct FixedPart {
  double sj_b;
  double inv_ab, inv_bc;
  Point2 ab, cb;  // B − A and B − C
};

/// Scratch vectors of one thread's node visits (prepare / local_quality, angle_target).
struct Scratch {
  std::vector<FixedPart> fixed;  // per incident quad: the parts not depending on the node
  std::vector<Point2> link;      // link ring coordinates (gathered by prepare, once per visit)
  std::vector<Point2> edge;      // link edges: edge[k] = link[k + 1] − link[k]
  std::vector<double> inv_edge;  // their inverse lengths
  std::vector<Point2> unit;      // unit link edges
};

/// Exact sign of the corner cross product det = left - right (Shewchuk's stage-A filter on
/// these very products, else CGAL's exact orientation of (prev, corner, next)).
bool left_turn(double left, double right, const Point2& prev, const Point2& corner,
               const Point2& next) {
  constexpr double kEps = 0x1p-53, kBound = (3.0 + 16.0 * kEps) * kEps;
  const double det = left - right, sum = std::abs(left) + std::abs(right);
  if (sum < 1e300 && sum > 1e-280 && std::abs(det) >= kBound * sum) return det > 0;
  return detail::exact_orientation_cgal(prev, corner, next) > 0;
}

#if defined(__SSE2__)
/// left_turn's filter in two lanes (SSE2: the same IEEE operations, so the same decisions):
/// `sure` where the filter decides, `turn` where it finds a strict left turn.
struct TurnMasks {
  __m128d sure, turn;
};
inline TurnMasks filtered_turns(__m128d left, __m128d right) {
  constexpr double kEps = 0x1p-53, kBound = (3.0 + 16.0 * kEps) * kEps;
  const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL));
  const __m128d det = _mm_sub_pd(left, right);
  const __m128d sum = _mm_add_pd(_mm_and_pd(left, abs_mask), _mm_and_pd(right, abs_mask));
  const __m128d in_range =
      _mm_and_pd(_mm_cmplt_pd(sum, _mm_set1_pd(1e300)), _mm_cmpgt_pd(sum, _mm_set1_pd(1e-280)));
  const __m128d sure = _mm_and_pd(
      in_range, _mm_cmpge_pd(_mm_and_pd(det, abs_mask), _mm_mul_pd(_mm_set1_pd(kBound), sum)));
  return {sure, _mm_cmpgt_pd(det, _mm_setzero_pd())};
}

/// std::min(a, b) in two lanes, to the bit (minpd returns its second operand unless the first
/// is smaller, as std::min(a, b) returns a unless b is smaller).
inline __m128d min2(__m128d a, __m128d b) { return _mm_min_pd(b, a); }
#endif

/// From a ring's coordinates in s.link (2 per quad), fills s.edge, s.inv_edge and s.fixed (what
/// local_quality, angle_target and score_gradient read, contiguous); false if a far corner is
/// not a strict left turn.
bool prepare_ring(Scratch& s) {
  const std::size_t nl = s.link.size(), quads = nl / 2;
  // The link polygon's edges and inverse lengths: the far corners' edges (A-B, B-C) are
  // these, and angle_target's unit edges too (one square root and division each per visit).
  s.edge.resize(nl);
  s.inv_edge.resize(nl);
#if defined(__SSE2__)
  // Two edges at a time (nl is even): a point's (x, y) in one register, the two squared
  // lengths ex·ex + ey·ey in the lanes of another; the same operations as the loop below.
  static_assert(sizeof(Point2) == 2 * sizeof(double));
  const double* xy = reinterpret_cast<const double*>(s.link.data());
  for (std::size_t k = 0; k < nl; k += 2) {
    const __m128d v0 = _mm_loadu_pd(xy + 2 * k), v1 = _mm_loadu_pd(xy + 2 * k + 2);
    const __m128d v2 = _mm_loadu_pd(xy + (k + 2 == nl ? 0 : 2 * k + 4));
    const __m128d e0 = _mm_sub_pd(v1, v0), e1 = _mm_sub_pd(v2, v1);
    _mm_storeu_pd(&s.edge[k].x, e0);
    _mm_storeu_pd(&s.edge[k + 1].x, e1);
    const __m128d q0 = _mm_mul_pd(e0, e0), q1 = _mm_mul_pd(e1, e1);
    const __m128d len2 = _mm_add_pd(_mm_unpacklo_pd(q0, q1), _mm_unpackhi_pd(q0, q1));
    _mm_storeu_pd(&s.inv_edge[k], _mm_div_pd(_mm_set1_pd(1.0), _mm_sqrt_pd(len2)));
  }
#else
  for (std::size_t k = 0; k < nl; ++k) {
    const Point2 &v = s.link[k], &w = s.link[k + 1 == nl ? 0 : k + 1];
    const double ex = w.x - v.x, ey = w.y - v.y;
    s.edge[k] = {ex, ey};
    s.inv_edge[k] = 1.0 / std::sqrt(ex * ex + ey * ey);
  }
#endif
  s.fixed.clear();
  for (std::size_t j = 0; j < quads; ++j) {
    const Point2 &a = s.link[2 * j], &b = s.link[2 * j + 1],
                 &c = s.link[2 * j + 2 == nl ? 0 : 2 * j + 2];
    const Point2 ab = s.edge[2 * j], bc = s.edge[2 * j + 1];
    // The cross product of C − B and A − B (negation is exact: the same values as from the
    // points).
    const double left = bc.x * -ab.y, right = bc.y * -ab.x;
    if (!left_turn(left, right, a, b, c)) return false;  // also: A != B and B != C
    const double inv_ab = s.inv_edge[2 * j], inv_bc = s.inv_edge[2 * j + 1];
    s.fixed.push_back({(left - right) * inv_ab * inv_bc, inv_ab, inv_bc, ab, {-bc.x, -bc.y}});
  }
  return true;
}

/// Gradient of the summed quad score at p, every quad valid there (prepare_ring(s) done):
/// per quad, quad_score's slope at its scaled Jacobian times the gradient of its smallest
/// corner term (none if that is the far corner B, which does not move with p). The corner terms
/// are local_quality's, to the bit, so the smallest is the same corner.
Point2 score_gradient(const Point2& p, const Scratch& s) {
  const std::size_t nw = s.fixed.size();
  const Point2* link = s.link.data();
  double gx = 0.0, gy = 0.0;
  for (std::size_t j = 0; j < nw; ++j) {
    const Point2& a = link[2 * j];
    const Point2& c = link[j + 1 == nw ? 0 : 2 * j + 2];
    const FixedPart& fx = s.fixed[j];
    // u = A − P, v = C − P; |u|⁻¹ and |v|⁻¹ have gradients u·ru³ and v·rv³.
    const double ux = a.x - p.x, uy = a.y - p.y, vx = c.x - p.x, vy = c.y - p.y;
    const double ru = 1.0 / std::sqrt(ux * ux + uy * uy);
    const double rv = 1.0 / std::sqrt(vx * vx + vy * vy);
    const double cross_p = ux * vy - uy * vx;              // u × v
    const double cross_a = fx.ab.x * -uy - fx.ab.y * -ux;  // (B − A) × (P − A)
    const double cross_c = -vx * fx.cb.y - -vy * fx.cb.x;  // (P − C) × (B − C)
    const double sj_p = cross_p * ru * rv, sj_a = cross_a * fx.inv_ab * ru;
    const double sj_c = cross_c * rv * fx.inv_bc;
    const double sj = std::min(std::min(sj_p, sj_a), std::min(fx.sj_b, sj_c));
    const double slope = sj < kGood ? 1.0 + 8.0 * (kGood - sj) : 1.0;  // of quad_score
    double dx = 0.0, dy = 0.0;
    if (sj == sj_p) {  // ∇(u × v) = (uy − vy, vx − ux)
      dx = ru * rv * ((uy - vy) + cross_p * (ux * ru * ru + vx * rv * rv));
      dy = ru * rv * ((vx - ux) + cross_p * (uy * ru * ru + vy * rv * rv));
    } else if (sj == sj_a) {  // ∇((B − A) × (P − A)) = (−ab.y, ab.x)
      const double ru3 = ru * ru * ru;
      dx = fx.inv_ab * (-fx.ab.y * ru + cross_a * ux * ru3);
      dy = fx.inv_ab * (fx.ab.x * ru + cross_a * uy * ru3);
    } else if (sj == sj_c) {  // ∇((P − C) × (B − C)) = (cb.y, −cb.x)
      const double rv3 = rv * rv * rv;
      dx = fx.inv_bc * (fx.cb.y * rv + cross_c * vx * rv3);
      dy = fx.inv_bc * (-fx.cb.x * rv + cross_c * vy * rv3);
    }
    gx += slope * dx;
    gy += slope * dy;
  }
  return {gx, gy};
}

/// Quality of the quads around a node placed at p (prepare_ring(s) done). Each quad must be
/// strictly convex by exact orientation of its corners; its scaled Jacobian is computed
/// from the corner cross products and inverse edge lengths (each edge P-A once). With
/// reject_below set, stops (returning an invalid result) at the first non-convex quad or the
/// first quad whose scaled Jacobian is below that bound: such a candidate fails the
/// acceptance test either way. One pass over the quads, so a rejected candidate skips the
/// corner tests of the quads after the first bad one.
LocalQuality local_quality(const Point2& p, const Scratch& s, double reject_below = -INFINITY) {
  LocalQuality q;
  constexpr LocalQuality kInvalid{false, -2.0, 0.0};
  const std::size_t nw = s.fixed.size();
  const Point2* link = s.link.data();
  // d = A − P for the quad's first edge neighbour A; C_j is A_{j+1}, so each is computed once
  // (P − A is −d exactly: negation is exact).
  const double d0x = link[0].x - p.x, d0y = link[0].y - p.y;
  const double r0 = 1.0 / std::sqrt(d0x * d0x + d0y * d0y);
  double ra = r0, pax = d0x, pay = d0y;
  for (std::size_t j = 0; j < nw; ++j) {
    const Point2 &a = link[2 * j], &b = link[2 * j + 1];
    const Point2& c = link[j + 1 == nw ? 0 : 2 * j + 2];
    const FixedPart& fx = s.fixed[j];
    const double pcx = j + 1 == nw ? d0x : c.x - p.x, pcy = j + 1 == nw ? d0y : c.y - p.y;
    // corner P: next A, prev C
    const double pl = pax * pcy, pr = pay * pcx;
    if (!left_turn(pl, pr, c, p, a)) return kInvalid;
    // corner A: next B, prev P
    const double al = fx.ab.x * -pay, ar = fx.ab.y * -pax;
    if (!left_turn(al, ar, p, a, b)) return kInvalid;
    // corner C: next P, prev B
    const double cl = -pcx * fx.cb.y, cr = -pcy * fx.cb.x;
    if (!left_turn(cl, cr, b, c, p)) return kInvalid;
    const double rc = j + 1 == nw ? r0 : 1.0 / std::sqrt(pcx * pcx + pcy * pcy);
    const double sj_p = (pl - pr) * ra * rc;
    const double sj_a = (al - ar) * fx.inv_ab * ra;
    const double sj_c = (cl - cr) * rc * fx.inv_bc;
    const double sj = std::min(std::min(sj_p, sj_a), std::min(fx.sj_b, sj_c));
    if (sj < reject_below) return kInvalid;
    q.min_sj = std::min(q.min_sj, sj);
    q.sum_sj += sj;
    q.score += quad_score(sj);
    ra = rc;
    pax = pcx, pay = pcy;
  }
  return q;
}

/// local_quality at two positions at once (SSE2 lanes doing local_quality's operations in its
/// order, so each result is the same to the bit); stops when both are rejected. Without SSE2,
/// two calls.
std::array<LocalQuality, 2> local_quality_pair(const Point2& p0, const Point2& p1, const Scratch& s,
                                               double reject_below) {
#if defined(__SSE2__)
  constexpr LocalQuality kInvalid{false, -2.0, 0.0};
  const std::size_t nw = s.fixed.size();
  const Point2* link = s.link.data();
  const std::array<Point2, 2> p{p0, p1};
  const __m128d px = _mm_set_pd(p1.x, p0.x), py = _mm_set_pd(p1.y, p0.y);
  const __m128d one = _mm_set1_pd(1.0), sign = _mm_set1_pd(-0.0);
  auto neg = [&](__m128d v) { return _mm_xor_pd(v, sign); };  // exact, as unary minus
  const __m128d d0x = _mm_sub_pd(_mm_set1_pd(link[0].x), px);
  const __m128d d0y = _mm_sub_pd(_mm_set1_pd(link[0].y), py);
  const __m128d r0 =
      _mm_div_pd(one, _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(d0x, d0x), _mm_mul_pd(d0y, d0y))));
  __m128d ra = r0, pax = d0x, pay = d0y;
  __m128d min_sj = one, sum_sj = _mm_setzero_pd(), score = _mm_setzero_pd();
  const __m128d good = _mm_set1_pd(kGood), four = _mm_set1_pd(4.0);
  const __m128d floor = _mm_set1_pd(reject_below);
  int live = 3;
  for (std::size_t j = 0; j < nw && live != 0; ++j) {
    const Point2 &a = link[2 * j], &b = link[2 * j + 1];
    const Point2& c = link[j + 1 == nw ? 0 : 2 * j + 2];
    const FixedPart& fx = s.fixed[j];
    const bool last = j + 1 == nw;
    const __m128d pcx = last ? d0x : _mm_sub_pd(_mm_set1_pd(c.x), px);
    const __m128d pcy = last ? d0y : _mm_sub_pd(_mm_set1_pd(c.y), py);
    // Corners P (next A, prev C), A (next B, prev P) and C (next P, prev B): their filters
    // at once, the exact test only for a lane that one of them leaves undecided.
    const __m128d pl = _mm_mul_pd(pax, pcy), pr = _mm_mul_pd(pay, pcx);
    const __m128d al = _mm_mul_pd(_mm_set1_pd(fx.ab.x), neg(pay));
    const __m128d ar = _mm_mul_pd(_mm_set1_pd(fx.ab.y), neg(pax));
    const __m128d cl = _mm_mul_pd(neg(pcx), _mm_set1_pd(fx.cb.y));
    const __m128d cr = _mm_mul_pd(neg(pcy), _mm_set1_pd(fx.cb.x));
    const TurnMasks tp = filtered_turns(pl, pr), ta = filtered_turns(al, ar),
                    tc = filtered_turns(cl, cr);
    const int sure = _mm_movemask_pd(_mm_and_pd(_mm_and_pd(tp.sure, ta.sure), tc.sure));
    const int turns = _mm_movemask_pd(_mm_and_pd(_mm_and_pd(tp.turn, ta.turn), tc.turn));
    int unsure = live & ~sure;
    live &= turns | ~sure;
    for (int k = 0; unsure != 0; ++k, unsure >>= 1) {
      if ((unsure & 1) == 0) continue;
      // The scalar order: each corner by its filter if it decides, else exactly.
      auto corner = [&](const TurnMasks& t, const Point2& prev, const Point2& at,
                        const Point2& next) {
        const int bit = 1 << k;
        if ((_mm_movemask_pd(t.sure) & bit) != 0) return (_mm_movemask_pd(t.turn) & bit) != 0;
        return detail::exact_orientation_cgal(prev, at, next) > 0;
      };
      if (!(corner(tp, c, p[k], a) && corner(ta, p[k], a, b) && corner(tc, b, c, p[k])))
        live &= ~(1 << k);
    }
    const __m128d rc =
        last ? r0
             : _mm_div_pd(one, _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(pcx, pcx), _mm_mul_pd(pcy, pcy))));
    const __m128d sj_p = _mm_mul_pd(_mm_mul_pd(_mm_sub_pd(pl, pr), ra), rc);
    const __m128d sj_a = _mm_mul_pd(_mm_mul_pd(_mm_sub_pd(al, ar), _mm_set1_pd(fx.inv_ab)), ra);
    const __m128d sj_c = _mm_mul_pd(_mm_mul_pd(_mm_sub_pd(cl, cr), rc), _mm_set1_pd(fx.inv_bc));
    const __m128d sj = min2(min2(sj_p, sj_a), min2(_mm_set1_pd(fx.sj_b), sj_c));
    live &= ~_mm_movemask_pd(_mm_cmplt_pd(sj, floor));
    min_sj = min2(min_sj, sj);
    sum_sj = _mm_add_pd(sum_sj, sj);
    // quad_score: d = kGood − s; s − 4 d d where d > 0, else s.
    const __m128d d = _mm_sub_pd(good, sj);
    const __m128d penalised = _mm_sub_pd(sj, _mm_mul_pd(_mm_mul_pd(four, d), d));
    const __m128d below = _mm_cmpgt_pd(d, _mm_setzero_pd());
    score = _mm_add_pd(score, _mm_or_pd(_mm_and_pd(below, penalised), _mm_andnot_pd(below, sj)));
    ra = rc;
    pax = pcx, pay = pcy;
  }
  std::array<double, 2> mn, sm, sc;
  _mm_storeu_pd(mn.data(), min_sj);
  _mm_storeu_pd(sm.data(), sum_sj);
  _mm_storeu_pd(sc.data(), score);
  std::array<LocalQuality, 2> out{kInvalid, kInvalid};
  for (int k = 0; k < 2; ++k)
    if ((live >> k & 1) != 0) out[k] = {true, mn[k], sm[k], sc[k]};
  return out;
#else
  return {local_quality(p0, s, reject_below), local_quality(p1, s, reject_below)};
#endif
}

/// s.unit: the link edges s.edge scaled by their inverse lengths (prepare_ring done).
void unit_edges(Scratch& s) {
  const std::size_t n = s.link.size();
  s.unit.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    s.unit[i] = {s.edge[i].x * s.inv_edge[i], s.edge[i].y * s.inv_edge[i]};
}

/// The angle-based target, one link vertex at a time: mean over the link vertices V of P
/// rotated about V onto the bisector of the link angle at V. Without trigonometry: the rotated
/// point is V + |P − V|·w, w the unit bisector of the angle from V's next link neighbour
/// counter-clockwise to its previous one (flipped if P lies outside that angle, as the rotation by
/// half the angle difference would put it). Reads s.link, s.edge, s.inv_edge (prepare). The
/// reference of angle_target (two at a time, the same value to the bit), and angle_target itself
/// without SSE2.
Point2 angle_target_one_by_one(const Point2& p, Scratch& s) {
  unit_edges(s);
  const std::vector<Point2>& link = s.link;
  const std::vector<Point2>& unit = s.unit;
  const std::size_t n = link.size();
  // Square roots and divisions are most of this loop's cost: the bisector w is left
  // unnormalised and |P − V|·w/|w| taken as sqrt(|P − V|² / |w|²)·w (one of each per vertex).
  Point2 t{0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& v = link[i];
    const Point2 ep = unit[i], em_in = unit[i == 0 ? n - 1 : i - 1];
    const Point2 em{-em_in.x, -em_in.y};  // towards the previous link vertex
    const double ux = p.x - v.x, uy = p.y - v.y;
    const double cr = ep.x * em.y - ep.y * em.x, dt = ep.x * em.x + ep.y * em.y;
    Point2 w;
    if (dt < 0.0) {
      // Obtuse to reflex: the left normal of ep − em (well conditioned near 180°, where
      // ep + em cancels); it is on the left of ep since ep·(ep − em) = 1 − dt > 0.
      w = {em.y - ep.y, ep.x - em.x};
    } else {
      const double bx = ep.x + em.x, by = ep.y + em.y;
      w = cr >= 0.0 ? Point2{bx, by} : Point2{-bx, -by};
    }
    // P inside the angle from ep counter-clockwise to em: a_plus <= alpha.
    const double cu = ep.x * uy - ep.y * ux;  // ep x u
    const double ue = ux * em.y - uy * em.x;  // u x em
    const bool inside = cr >= 0.0 ? (cu >= 0.0 && ue >= 0.0) : (cu >= 0.0 || ue >= 0.0);
    if (!inside) w = {-w.x, -w.y};
    const double k = std::sqrt((ux * ux + uy * uy) / (w.x * w.x + w.y * w.y));
    t.x += v.x + k * w.x;
    t.y += v.y + k * w.y;
  }
  return {t.x / double(n), t.y / double(n)};
}

/// The angle-based target (angle_target_one_by_one's value) two link vertices at a time in
/// SSE2 lanes.
Point2 angle_target(const Point2& p, Scratch& s) {
#if defined(__SSE2__)
  unit_edges(s);
  const std::vector<Point2>& link = s.link;
  const std::vector<Point2>& unit = s.unit;
  const std::size_t n = link.size();
  Point2 t{0.0, 0.0};
  // Two link vertices at a time (n is even), each lane doing angle_target_one_by_one's operations,
  // its branches as selections of the values they choose; the contributions summed in order.
  const __m128d px = _mm_set1_pd(p.x), py = _mm_set1_pd(p.y), zero = _mm_setzero_pd();
  const __m128d sign = _mm_set1_pd(-0.0);
  auto select = [](__m128d m, __m128d a, __m128d b) {
    return _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b));
  };
  for (std::size_t i = 0; i < n; i += 2) {
    const __m128d u0 = _mm_loadu_pd(&unit[i].x), u1 = _mm_loadu_pd(&unit[i + 1].x);
    const __m128d um = _mm_loadu_pd(&unit[i == 0 ? n - 1 : i - 1].x);
    const __m128d l0 = _mm_loadu_pd(&link[i].x), l1 = _mm_loadu_pd(&link[i + 1].x);
    const __m128d epx = _mm_unpacklo_pd(u0, u1), epy = _mm_unpackhi_pd(u0, u1);
    const __m128d emx = _mm_xor_pd(_mm_unpacklo_pd(um, u0), sign);
    const __m128d emy = _mm_xor_pd(_mm_unpackhi_pd(um, u0), sign);
    const __m128d vx = _mm_unpacklo_pd(l0, l1), vy = _mm_unpackhi_pd(l0, l1);
    const __m128d ux = _mm_sub_pd(px, vx), uy = _mm_sub_pd(py, vy);
    const __m128d cr = _mm_sub_pd(_mm_mul_pd(epx, emy), _mm_mul_pd(epy, emx));
    const __m128d dt = _mm_add_pd(_mm_mul_pd(epx, emx), _mm_mul_pd(epy, emy));
    const __m128d cr_pos = _mm_cmpge_pd(cr, zero), obtuse = _mm_cmplt_pd(dt, zero);
    const __m128d bx = _mm_add_pd(epx, emx), by = _mm_add_pd(epy, emy);
    __m128d wx = select(obtuse, _mm_sub_pd(emy, epy), select(cr_pos, bx, _mm_xor_pd(bx, sign)));
    __m128d wy = select(obtuse, _mm_sub_pd(epx, emx), select(cr_pos, by, _mm_xor_pd(by, sign)));
    const __m128d cu = _mm_sub_pd(_mm_mul_pd(epx, uy), _mm_mul_pd(epy, ux));
    const __m128d ue = _mm_sub_pd(_mm_mul_pd(ux, emy), _mm_mul_pd(uy, emx));
    const __m128d cu_pos = _mm_cmpge_pd(cu, zero), ue_pos = _mm_cmpge_pd(ue, zero);
    const __m128d inside = select(cr_pos, _mm_and_pd(cu_pos, ue_pos), _mm_or_pd(cu_pos, ue_pos));
    wx = select(inside, wx, _mm_xor_pd(wx, sign));
    wy = select(inside, wy, _mm_xor_pd(wy, sign));
    const __m128d k = _mm_sqrt_pd(_mm_div_pd(_mm_add_pd(_mm_mul_pd(ux, ux), _mm_mul_pd(uy, uy)),
                                             _mm_add_pd(_mm_mul_pd(wx, wx), _mm_mul_pd(wy, wy))));
    std::array<double, 2> cx, cy;
    _mm_storeu_pd(cx.data(), _mm_add_pd(vx, _mm_mul_pd(k, wx)));
    _mm_storeu_pd(cy.data(), _mm_add_pd(vy, _mm_mul_pd(k, wy)));
    t.x += cx[0];
    t.y += cy[0];
    t.x += cx[1];
    t.y += cy[1];
  }
  return {t.x / double(n), t.y / double(n)};
#else
  return angle_target_one_by_one(p, s);
#endif
}

class Smoother {
 public:
  Smoother(Dcel& dcel, int threads) : dcel_(dcel), threads_(resolve_threads(threads)) {
    const std::uint32_t cap = dcel.node_capacity();
    pos_.resize(cap);
    for (std::uint32_t i = 0; i < cap; ++i) pos_[i] = dcel.point(NodeId{i});
    first_due_.assign(cap, 0);
    if (threads_ > 1 && cap >= kMinParallel) pool_.emplace(threads_);
    scratch_.resize(pool_ ? pool_->size() : 1);
    build_rings();
    colour_nodes();
  }

  void run(int iterations) {
    const std::uint32_t cap = std::uint32_t(pos_.size());
    // Workers only if some colour is big enough to be shared (see kMinParallel).
    std::size_t largest = 0;
    for (std::size_t c = 0; c + 1 < colour_begin_.size(); ++c)
      largest = std::max<std::size_t>(largest, colour_begin_[c + 1] - colour_begin_[c]);
    LoopPool* pool = pool_ && largest >= kMinParallel ? &*pool_ : nullptr;
    for (int it = 0; it < iterations; ++it) {
      check_deadline("smooth");
      bool moved = false;
      for (std::size_t c = 0; c + 1 < colour_begin_.size(); ++c) {
        // Sequential part: who is due (a pass over the colour's flags, eight at a time where
        // none is set: late sweeps have few due nodes).
        work_.clear();
        const std::uint32_t end = colour_begin_[c + 1];
        for (std::uint32_t k = colour_begin_[c]; k < end; ++k) {
          while (k + 8 <= end && none_of_eight(k)) k += 8;
          if (k == end) break;
          if (!due_[k]) continue;
          due_[k] = 0;
          work_.push_back(order_[k]);
        }
        const bool last = c + 2 == colour_begin_.size();
        if (visit(work_, last && serial_tail_ ? nullptr : pool)) moved = true;
      }
      if (!moved) break;
    }
    for (std::uint32_t n = 0; n < cap; ++n)
      if (link_start_[n] != kNotInterior) dcel_.set_point(NodeId{n}, pos_[n]);
  }

 private:
  /// link_start_ of a node that is not interior (no ring).
  static constexpr std::uint32_t kNotInterior = 0xffffffffu;
  /// Colours are bytes; a node whose neighbours already use all of 0..kMaxColour-1 (valence
  /// >= 127, never seen) goes to the class kMaxColour, whose nodes are smoothed one by one.
  static constexpr std::uint8_t kMaxColour = 254, kNoColour = 255;
  /// Fewer due nodes than this are smoothed on the calling thread: waking the others would cost
  /// more than the visits (the result is the same either way).
  static constexpr std::size_t kMinParallel = 256;
  /// Meshes of fewer nodes than this are set up (rings, first qualities) on the calling thread.
  static constexpr std::uint32_t kMinParallelSetup = 1024;
  /// Nodes per claim of the parallel set-up.
  static constexpr std::size_t kSetupChunk = 1024;

  /// Builds every interior node's link ring into links_ (in node id order: its quad count, then
  /// its 2 ids per quad) and marks due the nodes with a quad below kDueBelow (not those whose
  /// quads are all rectangles: their visit would leave them where they are). Three passes, the
  /// first and last on the pool's threads: the ring sizes, their starts (a prefix sum), then
  /// the rings themselves and the nodes' first qualities; the same arrays for any thread count.
  void build_rings() {
    const std::uint32_t cap = std::uint32_t(pos_.size());
    link_start_.assign(cap, 0);
    run_setup(cap, [&](std::uint32_t n, Scratch&) {
      link_start_[n] = interior_ring(dcel_, NodeId{n}, nullptr);
    });
    std::size_t total = 0;
    for (std::uint32_t n = 0; n < cap; ++n) {
      const std::uint32_t quads = link_start_[n];
      link_start_[n] = quads == 0 ? kNotInterior : std::uint32_t(total);
      if (quads != 0) total += 1 + 2 * std::size_t(quads);
    }
    // Not value-initialized: every entry is written below, so its pages are first touched (and
    // faulted in) by the pass on all threads, not by a zeroing pass on this one.
    links_ = std::make_unique_for_overwrite<std::uint32_t[]>(total);
    run_setup(cap, [&](std::uint32_t n, Scratch& s) {
      if (link_start_[n] == kNotInterior) return;
      std::uint32_t* ring = links_.get() + link_start_[n];
      ring[0] = interior_ring(dcel_, NodeId{n}, ring + 1);
      const LocalQuality q = initial_quality(n, fan(n), s);
      if (!all_one(q)) first_due_[n] = !q.valid || q.min_sj < kDueBelow;
    });
  }

  /// f(n, scratch) for every node id n < cap, on the pool's threads if there is a pool; f writes
  /// only what belongs to n.
  template <class F>
  void run_setup(std::uint32_t cap, const F& f) {
    const LoopPool::Body body = [&](std::size_t begin, std::size_t end, std::size_t slot) {
      for (std::size_t n = begin; n < end; ++n) f(std::uint32_t(n), scratch_[slot]);
    };
    if (pool_ && cap >= kMinParallelSetup)
      pool_->run(cap, kSetupChunk, body);
    else
      body(0, cap, 0);
  }
  /// Nodes per claim of a parallel visit: claims stay rare, and the end of a colour waits for
  /// at most one chunk per thread.
  static constexpr std::size_t kChunk = 64;

  /// Greedy colouring in node id order of the interior nodes, from the topology only: a node
  /// takes the smallest colour no node of its incident quads has. The nodes of one colour then
  /// share no quad, and a node's visit reads only the positions of the nodes of its quads and
  /// writes only its own, so they can be smoothed in any order, or at once, with one result.
  /// Reads the rings of build_rings.
  void colour_nodes() {
    const std::uint32_t cap = std::uint32_t(pos_.size());
    std::vector<std::uint8_t> colour(cap, kNoColour);
    std::vector<std::uint32_t> count(kMaxColour + 1, 0);
    std::vector<std::uint8_t> taken;
    for (std::uint32_t n = 0; n < cap; ++n) {
      if (link_start_[n] == kNotInterior) continue;
      const Fan ws = fan(n);
      taken.assign(std::min<std::size_t>(2 * ws.size() + 1, kMaxColour), 0);
      for (std::size_t k = 0; k < 2 * ws.size(); ++k) {
        const std::uint8_t c = colour[ws.link[k]];
        if (c < taken.size()) taken[c] = 1;
      }
      const auto free = std::find(taken.begin(), taken.end(), std::uint8_t{0});
      colour[n] = std::uint8_t(free - taken.begin());  // kMaxColour if all taken
      ++count[colour[n]];
    }
    while (!count.empty() && count.back() == 0) count.pop_back();
    colour_begin_.assign(count.size() + 1, 0);
    for (std::size_t c = 0; c < count.size(); ++c)
      colour_begin_[c + 1] = colour_begin_[c] + count[c];
    serial_tail_ = count.size() == std::size_t(kMaxColour) + 1;
    order_.resize(colour_begin_.back());
    std::vector<std::uint32_t> next(colour_begin_.begin(), colour_begin_.end() - 1);
    for (std::uint32_t n = 0; n < cap; ++n)
      if (colour[n] != kNoColour) order_[next[colour[n]]++] = n;
    // The due flags by place in order_ (one more: where nodes that are not interior point).
    rank_.assign(cap, std::uint32_t(order_.size()));
    due_.assign(order_.size() + 1, 0);
    for (std::uint32_t k = 0; k < order_.size(); ++k) {
      rank_[order_[k]] = k;
      due_[k] = first_due_[order_[k]];
    }
    first_due_ = {};
  }

  /// Whether none of the eight due flags from place k is set.
  [[nodiscard]] bool none_of_eight(std::uint32_t k) const {
    std::uint64_t word;
    std::memcpy(&word, due_.data() + k, sizeof word);
    return word == 0;
  }

  /// Visits the due nodes of one colour (on the pool's threads if given and worth it); true
  /// if one moved. Due flags set here concern nodes of other colours (and the visited node
  /// itself), so they are read only after this returns; several threads may set one flag, hence
  /// the atomic stores.
  bool visit(const std::vector<std::uint32_t>& work, LoopPool* pool) {
    std::atomic<bool> moved{false};
    const LoopPool::Body body = [&](std::size_t begin, std::size_t end, std::size_t slot) {
      bool any = false;
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t n = work[i];
        if (i + kLookAhead < end) prefetch_ring(work[i + kLookAhead]);
        if (i + kHeaderAhead < end) prefetch_header(work[i + kHeaderAhead]);
        if (smooth_node(n, scratch_[slot]) != Visit::kMoved) continue;
        any = true;
        mark_due(n);
        const Fan ws = fan(n);
        for (std::size_t k = 0; k < 2 * ws.size(); ++k) mark_due(ws.link[k]);
      }
      if (any) moved.store(true, std::memory_order_relaxed);
    };
    if (pool && work.size() >= kMinParallel)
      pool->run(work.size(), kChunk, body);
    else
      body(0, work.size(), 0);
    return moved.load(std::memory_order_relaxed);
  }

  /// Visits ahead whose ring coordinates are fetched into the cache while this one runs.
  /// (Reading a ring needs its start in links_, itself a cache miss at 1e6 quads, so the start
  /// is asked for further ahead; at 1e6 on norway, one thread: smoothing −5 to −10% against
  /// rings two ahead alone, two threads −3%; rings five and starts twelve ahead: no better.)
  static constexpr std::size_t kLookAhead = 3;
  /// Visits ahead whose ring start (quad count and first ids) is fetched.
  static constexpr std::size_t kHeaderAhead = 8;

  /// Asks for the start of node n's ring in links_.
  void prefetch_header(std::uint32_t n) const { __builtin_prefetch(links_.get() + link_start_[n]); }

  /// Asks for node n's position and its ring's coordinates (the due nodes of a colour are far
  /// apart: gathering a ring waited on memory for most of prepare's time at 1e6 quads).
  void prefetch_ring(std::uint32_t n) const {
    const Fan ws = fan(n);
    __builtin_prefetch(&pos_[n]);
    for (std::size_t k = 0; k < 2 * ws.size(); ++k) __builtin_prefetch(&pos_[ws.link[k]]);
  }

  void mark_due(std::uint32_t n) {
    std::atomic_ref<std::uint8_t>(due_[rank_[n]]).store(1, std::memory_order_relaxed);
  }

  /// Node n's ring (n interior).
  [[nodiscard]] Fan fan(std::uint32_t n) const {
    const std::uint32_t* ring = links_.get() + link_start_[n];
    return {ring + 1, ring[0]};
  }

  /// Gathers the ring's coordinates into s.link and prepares the rest (prepare_ring); false if
  /// a far corner is not a strict left turn (then no position of the node makes its quads valid).
  bool prepare(const Fan& ws, Scratch& s) const {
    s.link.resize(2 * ws.size());
    for (std::size_t k = 0; k < s.link.size(); ++k) s.link[k] = pos_[ws.link[k]];
    return prepare_ring(s);
  }

  Point2 laplacian_target(const Fan& ws) const {
    Point2 t{0.0, 0.0};
    for (std::size_t j = 0; j < ws.size(); ++j) t.x += pos_[ws.a(j)].x, t.y += pos_[ws.a(j)].y;
    return {t.x / double(ws.size()), t.y / double(ws.size())};
  }

  static Point2 towards(const Point2& a, const Point2& b, double t) {
    return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
  }

  /// Acceptance of a candidate: valid, and a higher score with the worst incident scaled
  /// Jacobian at least min(old worst, kGood), or a higher worst where the old one is below kGood.
  static bool better(const LocalQuality& now, const LocalQuality& old) {
    if (!now.valid) return false;
    if (old.min_sj < kGood && now.min_sj > old.min_sj) return true;
    return now.min_sj >= std::min(old.min_sj, kGood) && now.score > old.score;
  }

  /// Whether an accepted move gained so little (in score and in worst scaled Jacobian) that the
  /// neighbours need not be visited again for it.
  static bool settled(const LocalQuality& now, const LocalQuality& old) {
    const double settled = old.min_sj < kGood ? kSettledPoor : kSettledGood;
    return now.score - old.score <= settled && now.min_sj - old.min_sj <= settled;
  }

  /// A step of 0.2 mean edge lengths up the score's gradient (p itself where it vanishes). The
  /// exact gradient replaced central differences (four evaluations, 12% of smoothing's at 1e6
  /// quads on norway) with the same accepted moves to within 0.1% (docs/algorithms-fill.md).
  Point2 ascent_target(const Point2& p, const Fan& ws, const Scratch& s) const {
    double len = 0.0;
    for (std::size_t j = 0; j < ws.size(); ++j) {
      const double dx = pos_[ws.a(j)].x - p.x, dy = pos_[ws.a(j)].y - p.y;
      len += std::sqrt(dx * dx + dy * dy);
    }
    len /= double(ws.size());
    const Point2 grad = score_gradient(p, s);
    const double g = std::hypot(grad.x, grad.y);
    if (!(g > 0.0) || !std::isfinite(g)) return p;
    return {p.x + 0.2 * len * grad.x / g, p.y + 0.2 * len * grad.y / g};
  }

  /// Outcome of a visit: moved (its neighbours are due again), moved by a settled gain (they are
  /// not), stayed, or found only rectangles.
  enum class Visit { kMoved, kNudged, kStayed, kRectangles };

  /// Every incident quad already has scaled Jacobian 1 (a rectangle): nothing can improve, so
  /// the candidates are skipped (structured grids of orthogonal polygons cost nothing here).
  /// (To the rounding of the products of inverse lengths: 1 − 1e-14.)
  static bool all_one(const LocalQuality& q) { return q.valid && q.min_sj >= 1.0 - 1e-14; }

  /// The quality of node n's quads at its current position (invalid if a far corner is not a
  /// strict left turn).
  LocalQuality initial_quality(std::uint32_t n, const Fan& ws, Scratch& s) const {
    return prepare(ws, s) ? local_quality(pos_[n], s) : LocalQuality{false};
  }

  /// Tries the candidates for one node and says whether it moved. Candidates: the angle-based
  /// and Laplacian targets, then (all quads valid, one below kAscentBelow) an ascent step, each
  /// with over-relaxation and backtracking (kSteps); the first acceptable one is taken.
  /// Visits node n: reads the positions of the nodes of its quads, writes only pos_[n].
  Visit smooth_node(std::uint32_t n, Scratch& s) {
    const Fan ws = fan(n);
    const Point2 p = pos_[n];
    if (!prepare(ws, s)) return Visit::kStayed;  // every candidate would be invalid
    // The candidates in the order they are tried: each target's steps (kSteps), the angle
    // target's, the Laplacian's, then the ascent's (made only when they are reached).
    std::array<Point2, 3 * kSteps.size()> cand;
    std::size_t count = 0;
    auto add_target = [&](const Point2& target) {
      for (double t : kSteps) {
        const Point2 c = towards(p, target, t);
        if (std::isfinite(c.x) && std::isfinite(c.y) && c != p) cand[count++] = c;
      }
    };
    add_target(angle_target(p, s));
    // They are evaluated two at a time (local_quality_pair: the same qualities as one by one,
    // for about 1.2 times the cost of one), the node's own quality with the first candidate.
    // That candidate is evaluated in full, not rejected at the floor: one below the floor fails
    // `better` either way, so the decisions are those of trying them one by one.
    LocalQuality old, first;
    if (count > 0) {
      const auto q = local_quality_pair(p, cand[0], s, -INFINITY);
      old = q[0], first = q[1];
    } else {
      old = local_quality(p, s);
    }
    if (all_one(old)) return Visit::kRectangles;
    const double floor = old.valid ? std::min(old.min_sj, kGood) : -INFINITY;
    Visit outcome = Visit::kStayed;
    auto accept = [&](const Point2& c, const LocalQuality& now) {
      if (!better(now, old)) return false;
      pos_[n] = c;
      outcome = settled(now, old) ? Visit::kNudged : Visit::kMoved;
      return true;
    };
    if (count > 0 && accept(cand[0], first)) return outcome;
    std::size_t k = count > 0 ? 1 : 0;
    add_target(laplacian_target(ws));
    bool ascent_pending = old.valid && old.min_sj < kAscentBelow;
    for (;;) {
      if (ascent_pending && k + 1 >= count) {  // the ascent's turn, or the partner of the last
        add_target(ascent_target(p, ws, s));
        ascent_pending = false;
      }
      if (k >= count) return outcome;
      if (k + 1 == count) {
        accept(cand[k], local_quality(cand[k], s, floor));
        return outcome;
      }
      const auto q = local_quality_pair(cand[k], cand[k + 1], s, floor);
      if (accept(cand[k], q[0]) || accept(cand[k + 1], q[1])) return outcome;
      k += 2;
    }
  }

  Dcel& dcel_;
  std::vector<Point2> pos_;                 // coordinates of every node, by node id
  std::vector<std::uint32_t> link_start_;   // node n's ring in links_, or kNotInterior
  std::unique_ptr<std::uint32_t[]> links_;  // rings in node id order: quad count, then the ids
  std::vector<std::uint8_t> first_due_;     // due for the first sweep, by node id (until coloured)
  std::vector<std::uint32_t> rank_;   // node n's place in order_ (order_.size(): not interior)
  std::vector<std::uint8_t> due_;     // by place in order_: its neighbourhood moved since its visit
  std::vector<std::uint32_t> order_;  // interior nodes by colour, in id order within one
  std::vector<std::uint32_t> colour_begin_;  // colour c's nodes: order_[colour_begin_[c], [c+1])
  bool serial_tail_ = false;                 // the last colour is kMaxColour (visited serially)
  std::vector<std::uint32_t> work_;          // the due nodes of the colour being visited
  std::vector<Scratch> scratch_;             // per thread slot of the pool (0: the caller)
  int threads_;                              // threads of a parallel visit
  std::optional<LoopPool> pool_;  // threads_ − 1 workers (none for one thread or a tiny mesh)
};

}  // namespace

/// Whether every face is a quad whose scaled Jacobian is 1 to within 1e-15. Then no node would
/// move: each visit would find its quads rectangles to within 1e-14 (Smoother's all_one, on the
/// same corners; the tighter bound covers the two formulas' rounding), so smoothing can stop
/// before building any node's ring. One pass over the quads: the square's grid at 1e6 quads
/// took 0.16 s of colouring and ring building to move nothing.
bool all_rectangles(const Dcel& dcel) {
  for (std::uint32_t k = 0; k < dcel.face_capacity(); ++k) {
    const FaceId f{k};
    if (dcel.is_removed(f)) continue;
    const HalfedgeId h0 = dcel.face(f).halfedge, h1 = dcel.next(h0), h2 = dcel.next(h1),
                     h3 = dcel.next(h2);
    if (dcel.next(h3) != h0) return false;
    const double sj = scaled_jacobian(dcel.point(dcel.origin(h0)), dcel.point(dcel.origin(h1)),
                                      dcel.point(dcel.origin(h2)), dcel.point(dcel.origin(h3)));
    if (!(sj >= 1.0 - 1e-15)) return false;
  }
  return true;
}

namespace detail {

Point2 smoothing_score_gradient(const Point2& p, const std::vector<Point2>& link) {
  Scratch s;
  s.link = link;
  if (link.size() < 6 || link.size() % 2 != 0 || !prepare_ring(s)) return {NAN, NAN};
  return score_gradient(p, s);
}

namespace {

/// A scratch prepared from a test's ring (which must be valid).
Scratch prepared(const std::vector<Point2>& link) {
  Scratch s;
  s.link = link;
  if (link.size() < 6 || link.size() % 2 != 0 || !prepare_ring(s))
    throw std::invalid_argument("smoothing test ring: not 3 or more quads with convex far corners");
  return s;
}

SmoothingQuality as_test_quality(const LocalQuality& q) {
  return {q.valid, q.min_sj, q.sum_sj, q.score};
}

}  // namespace

Point2 smoothing_angle_target(const Point2& p, const std::vector<Point2>& link) {
  Scratch s = prepared(link);
  return angle_target(p, s);
}

Point2 smoothing_angle_target_one_by_one(const Point2& p, const std::vector<Point2>& link) {
  Scratch s = prepared(link);
  return angle_target_one_by_one(p, s);
}

SmoothingQuality smoothing_local_quality(const Point2& p, const std::vector<Point2>& link,
                                         double reject_below) {
  return as_test_quality(local_quality(p, prepared(link), reject_below));
}

std::array<SmoothingQuality, 2> smoothing_local_quality_pair(const Point2& p0, const Point2& p1,
                                                             const std::vector<Point2>& link,
                                                             double reject_below) {
  const auto q = local_quality_pair(p0, p1, prepared(link), reject_below);
  return {as_test_quality(q[0]), as_test_quality(q[1])};
}

}  // namespace detail

void smooth(Dcel& dcel, int iterations, int threads) {
  if (iterations <= 0 || all_rectangles(dcel)) return;
  Smoother(dcel, threads).run(iterations);
}

}  // namespace quadra::mesh
