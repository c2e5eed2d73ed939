// Stage 4: convex faces split by diagonal and Y splitters under the weighted cost (DESIGN §6).
//
// A face is left alone when it is small (<= 10 nodes, templates take it) or a structured patch
// (4 corners, matching opposite counts: a grid fills it). A triangle-like face whose side counts
// satisfy the triangle inequality gets a Y splitter (three structured patches around a centre);
// otherwise the cheapest diagonal splitter among rays from corners and sampled nodes is applied.
// First the facing boundary walls of four-corner faces get matching counts (wall_counts.hpp).
// The pieces are split again, wave by wave; a face's plan depends on its own shape only (every
// split works inside the face), so a wave is planned in parallel and applied in a fixed order.
#include "mesh/split_faces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "geometry/predicates.hpp"
#include "mesh/chord.hpp"
#include "mesh/deadline.hpp"
#include "mesh/face_fill.hpp"
#include "mesh/face_shape.hpp"
#include "mesh/loop_pool.hpp"
#include "mesh/needle_ladder.hpp"
#include "mesh/splitting_cost.hpp"
#include "mesh/wall_counts.hpp"

namespace quadra::mesh {

namespace {

constexpr std::uint32_t kTemplateLimit = 10;  // faces this small go to the templates
constexpr std::uint32_t kSampleCount = 24;    // sampled chord starts besides the corners
constexpr double kStructuredBonus = 0.5;      // cost credit per structured piece a split yields
constexpr double kCentreMargin = 0.05;  // Y centre: min distance to the feet's sides / their length
constexpr std::uint32_t kLargeYFace = 150;  // Y splitter: faces this large judged at that centre
constexpr double kLargeYMinRatio = 0.65;  // ... and their spokes at least this fraction of count·a
constexpr double kPeelSkewDeg = 30.0;  // peel chords: patch angles at its ends within 90° ± this
constexpr double kPeelRatio = 1.2;     // peel chords: m·a and the chord length within this factor
constexpr double kSkewDeg = 75.0;      // a patch with two opposite corners below this is split
/// Peels of at least this many segments take σ = |chord length − side D's length| / a: the
/// count n_D is side D's, so the misfit |len/a − n_D| it brings is D's own, 1/n_D per segment,
/// and what the patch must absorb is the length difference. With the plain σ, degenerate at 1e5
/// quads paid 2.1 for the horizontal peels (215 bottom sub-edges for 212.9 a) and took peels
/// parallel to its slanted top instead, shearing a third of the mesh by 6° (mean SJ 0.9973,
/// with this 0.9994). Below 32 (16: spiral's mean at 1e5 −0.0001; 8: spiral's irregular share
/// at 1e4 above Blossom's) the plain σ, which also keeps short peels near the size a
/// (docs/algorithms.md §3, "Long peels").
constexpr std::uint32_t kLongPeel = 32;

/// A diagonal splitter: chord from node i to node j with m segments, and its cost.
struct Candidate {
  std::uint32_t i = 0, j = 0, m = 1;
  double cost = 0.0;
};

double dot(Point2 u, Point2 v) { return u.x * v.x + u.y * v.y; }
double norm(Point2 u) { return std::sqrt(u.x * u.x + u.y * u.y); }  // hypot is slow here
Point2 sub(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }

/// Unsigned angle between vectors u and v, degrees in [0, 180].
double angle_between(Point2 u, Point2 v) {
  const double c = dot(u, v) / (norm(u) * norm(v));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

/// Prefix sums of the shoelace terms along the cycle, for O(1) piece areas.
std::vector<double> shoelace_prefix(const FaceShape& s) {
  std::vector<double> p(s.size() + 1, 0.0);
  for (std::uint32_t k = 0; k < s.size(); ++k) {
    const Point2 a = s.points[k], b = s.points[(k + 1) % s.size()];
    p[k + 1] = p[k] + (a.x * b.y - b.x * a.y);
  }
  return p;
}

/// Prefix sums of the sub-edge lengths along the cycle.
std::vector<double> length_prefix(const FaceShape& s) {
  std::vector<double> p(s.size() + 1, 0.0);
  for (std::uint32_t k = 0; k < s.size(); ++k) {
    const Point2 a = s.points[k], b = s.points[(k + 1) % s.size()];
    p[k + 1] = p[k] + std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
  }
  return p;
}

/// Length along the cycle from node i to node j (forwards).
double side_length(const FaceShape& s, const std::vector<double>& prefix, std::uint32_t i,
                   std::uint32_t j) {
  return j >= i ? prefix[j] - prefix[i] : prefix[s.size()] - prefix[i] + prefix[j];
}

/// Area of the piece i -> ... -> j closed by the chord j -> i.
double piece_area(const FaceShape& s, const std::vector<double>& prefix, std::uint32_t i,
                  std::uint32_t j) {
  const double along = j >= i ? prefix[j] - prefix[i] : prefix[s.size()] - prefix[i] + prefix[j];
  const Point2 a = s.points[j], b = s.points[i];
  return 0.5 * (along + (a.x * b.y - b.x * a.y));
}

/// The corner of the face at node u, for the shared cost terms.
Corner corner_at(const FaceShape& s, std::uint32_t u) {
  const std::uint32_t n = s.size();
  return {s.points[wrap(u + n - 1, n)], s.points[u], s.points[wrap(u + 1, n)]};
}

/// Whether the angle between vectors u and v is under kCornerAngleDeg: the same test as
/// angle_between(u, v) < kCornerAngleDeg, on the cosine (no acos: this runs for every chord).
bool sharper_than_corner(Point2 u, Point2 v) {
  static const double kCosCorner = std::cos(kCornerAngleDeg * std::numbers::pi / 180.0);
  return dot(u, v) > kCosCorner * (norm(u) * norm(v));
}

/// angle_term for a chord inside a convex face, the same φ up to rounding: there each angle
/// between the chord and an incident edge is the unsigned angle of the two vectors, and the
/// smallest has the largest cosine, so one acos per chord replaces angle_term's six atan2.
double convex_angle_term(const Corner& ci, const Corner& cj) {
  const Point2 w = sub(cj.at, ci.at), back{-w.x, -w.y};
  const double lw = norm(w);
  auto cosine = [&](Point2 at, Point2 dir, Point2 end) {
    const Point2 u = sub(end, at);
    return dot(u, dir) / (norm(u) * lw);
  };
  const double c = std::max({cosine(ci.at, w, ci.next), cosine(ci.at, w, ci.prev),
                             cosine(cj.at, back, cj.next), cosine(cj.at, back, cj.prev)});
  return angle_term_of_smallest(std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi);
}

/// Angle at node u of the piece that continues from u along the cycle towards u+1 and is
/// closed by the chord u -> w (the piece lies left of w -> u -> u+1).
double piece_angle(const FaceShape& s, std::uint32_t u, std::uint32_t w) {
  const Point2 next = s.points[(u + 1) % s.size()];
  return angle_between(sub(s.points[w], s.points[u]), sub(next, s.points[u]));
}

/// Up to six corner positions without a heap allocation (this runs for every candidate).
struct CornerList {
  std::array<std::uint32_t, 6> at{};
  std::size_t count = 0;
  void push_back(std::uint32_t v) { at[count++] = v; }
  [[nodiscard]] std::size_t size() const { return count; }
  std::uint32_t operator[](std::size_t k) const { return at[k]; }
};

/// Corner positions (in sub-edges from i, 0..len) of the piece i .. j along the cycle closed by
/// the chord j -> i; len = number of sub-edges from i to j. Exact when there are at most four;
/// a list of five or more means "more than four" (callers only use four-corner lists).
CornerList piece_corners(const FaceShape& s, std::uint32_t i, std::uint32_t j) {
  const std::uint32_t n = s.size();
  CornerList pos;
  const std::uint32_t len = wrap(j + n - i, n);
  // Angle at i inside this piece: between the chord (i -> j) and the edge i -> i+1.
  if (sharper_than_corner(sub(s.points[j], s.points[i]),
                          sub(s.points[wrap(i + 1, n)], s.points[i])))
    pos.push_back(0);
  // Interior corners from the sorted corner list (the same test as face_shape's), O(log n + 5):
  // a piece with more than four corners is not structured, so the walk stops at five.
  const auto& corners = s.corners;
  auto it = std::upper_bound(corners.begin(), corners.end(), i);
  for (std::size_t seen = 0; seen < corners.size() && pos.size() < 5; ++seen, ++it) {
    if (it == corners.end()) it = corners.begin();
    const std::uint32_t off = wrap(*it + n - i, n);
    if (off == 0 || off >= len) break;
    pos.push_back(off);
  }
  if (pos.size() >= 5) return pos;  // not four corners whatever the ends are
  // Angle at j inside this piece: between the edge j -> j-1 and the chord j -> i.
  const Point2 back = s.points[wrap(j + n - 1, n)];
  if (sharper_than_corner(sub(back, s.points[j]), sub(s.points[i], s.points[j])))
    pos.push_back(len);
  return pos;
}

/// True if a piece with these corner positions (piece_corners), len sub-edges along the cycle
/// and closed by a chord of m segments is a structured patch: exactly four corners and equal
/// opposite sub-edge counts.
bool corners_structured(const CornerList& pos, std::uint32_t len, std::uint32_t m) {
  if (pos.size() != 4) return false;
  const std::uint32_t total = len + m;
  std::array<std::uint32_t, 4> side{};
  for (int q = 0; q < 4; ++q) side[q] = (q < 3 ? pos[q + 1] : total + pos[0]) - pos[q];
  return side[0] == side[2] && side[1] == side[3];
}

/// Interval assignment for one chord: the segment count m that makes the piece (corner
/// positions pos, len sub-edges along the cycle) a structured patch (four corners, side 0
/// matching side 2 already, and the side through the chord, len − pos3 + pos0 + m, matching
/// side 1), if any; 0 if none.
std::uint32_t structuring_count(const CornerList& pos, std::uint32_t len) {
  if (pos.size() != 4) return 0;
  if (pos[1] - pos[0] != pos[3] - pos[2]) return 0;
  const long rest = long(len) - pos[3] + pos[0];
  const long m = long(pos[2] - pos[1]) - rest;
  return m >= 1 ? std::uint32_t(m) : 0;
}

/// The ray's hit among the `count` edges (k, k+1) from k = first on (cycle indices, in order):
/// the node nearer the hit point on the edge with the nearest hit (doubles: a construction).
std::optional<std::uint32_t> nearest_hit(const FaceShape& s, std::uint32_t i, Point2 d,
                                         std::uint32_t first, std::uint32_t count) {
  const std::uint32_t n = s.size();
  const Point2 o = s.points[i];
  double best_t = INFINITY;
  std::optional<std::uint32_t> best;
  for (std::uint32_t step = 0; step < count; ++step) {
    const std::uint32_t k = wrap(first + step, n), k1 = wrap(k + 1, n);
    if (k == i || k1 == i) continue;
    const Point2 a = s.points[k], b = s.points[k1];
    const Point2 e = sub(b, a);
    const double den = d.x * e.y - d.y * e.x;
    if (den == 0.0) continue;
    const Point2 ao = sub(a, o);
    const double t = (ao.x * e.y - ao.y * e.x) / den;  // along the ray
    const double u = (ao.x * d.y - ao.y * d.x) / den;  // along the edge
    if (t <= 0.0 || u < 0.0 || u > 1.0 || t >= best_t) continue;
    best_t = t;
    best = u < 0.5 ? k : k1;
  }
  return best;
}

/// First boundary node hit by the ray from node i in direction d (doubles: a construction).
/// The face is convex and d points inside, so along the cycle from i + 1 to i − 1 the nodes go
/// from the ray's right to its left once: a binary search finds where, in O(log n), and the
/// edges next to it are tested as all of them would be (this runs for every cast ray: O(n)
/// each made the splitter O(n²) per large face). Any doubt (a side test not as expected, no hit
/// there) falls back to testing every edge. Every chord it proposes is checked exactly anyway.
std::optional<std::uint32_t> ray_target(const FaceShape& s, std::uint32_t i, Point2 d) {
  const std::uint32_t n = s.size();
  const Point2 o = s.points[i];
  auto left_of_ray = [&](std::uint32_t m) {  // node i + m on the ray's left (or on it)
    const Point2 v = sub(s.points[wrap(i + m, n)], o);
    return d.x * v.y - d.y * v.x >= 0.0;
  };
  constexpr std::uint32_t kLinear = 16;  // small faces: every edge
  if (n > kLinear && !left_of_ray(1) && left_of_ray(n - 1)) {
    std::uint32_t lo = 1, hi = n - 1;  // right at lo, left at hi
    while (hi - lo > 1) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      (left_of_ray(mid) ? hi : lo) = mid;
    }
    // The crossing edge is (i + lo, i + hi); its neighbours too, for rounding near a node.
    const std::uint32_t first = (i + lo + n - 2) % n;
    if (const auto hit = nearest_hit(s, i, d, first, 5)) return hit;
  }
  return nearest_hit(s, i, d, 0, n);
}

/// Inward directions worth casting from node i: the bisector at a corner and the normals of
/// its incident sides.
std::vector<Point2> cast_directions(const FaceShape& s, std::uint32_t i) {
  const std::uint32_t n = s.size();
  const Point2 p = s.points[i];
  const Point2 to_next = sub(s.points[(i + 1) % n], p), to_prev = sub(s.points[(i + n - 1) % n], p);
  const Point2 un = {to_next.x / norm(to_next), to_next.y / norm(to_next)};
  const Point2 up = {to_prev.x / norm(to_prev), to_prev.y / norm(to_prev)};
  std::vector<Point2> dirs{{-un.y, un.x}, {up.y, -up.x}};  // left normals of both sides
  if (s.turn[i] > 0) dirs.push_back({un.x + up.x, un.y + up.y});
  return dirs;
}

/// Everything about the chord i -> j that does not depend on its segment count m: computed
/// once per node pair, then scored for each m (the same arithmetic, in the same order, as
/// scoring each (i, j, m) from scratch).
struct ChordTerms {
  std::uint32_t i = 0, j = 0;
  std::uint32_t n1 = 0;               ///< sub-edges of the piece i .. j along the cycle
  double len = 0.0;                   ///< chord length
  double angle_length = 0.0;          ///< c1·φ + c2·ℓ
  double beta = 0.0;                  ///< balance term
  CornerList corners_ij, corners_ji;  ///< corner positions of both pieces

  /// The terms of the chord i -> j; its pieces' corners too unless without_corners (then
  /// find_corners must be called before scoring).
  ChordTerms(const FaceShape& s, const std::vector<double>& prefix, std::uint32_t i_,
             std::uint32_t j_, const CostWeights& w, bool without_corners = false)
      : i(i_), j(j_) {
    const std::uint32_t n = s.size();
    n1 = wrap(j + n - i, n);
    len = norm(sub(s.points[j], s.points[i]));
    const double a1 = piece_area(s, prefix, i, j), a2 = s.area - a1;
    const double phi = convex_angle_term(corner_at(s, i), corner_at(s, j));
    const double ell = len / std::sqrt(std::max(s.area, 1e-300));  // scale-free within a face
    angle_length = w.angle * phi + w.length * ell;
    beta = balance_term(a1, a2);
    if (!without_corners) find_corners(s);
  }

  /// Sets the corner positions of both pieces.
  void find_corners(const FaceShape& s) {
    corners_ij = piece_corners(s, i, j);
    corners_ji = piece_corners(s, j, i);
  }

  /// A bound no score of this chord goes below, whatever its count m among the parity-correct
  /// ones: σ is least at m0 (the right-parity count nearest len / a, and σ = |len / a − m|
  /// grows away from it), and at most two structured pieces are credited.
  [[nodiscard]] double cost_floor(std::uint32_t m0, double a, const CostWeights& w) const {
    return angle_length + w.factor * factor_term(len, a, m0) + w.balance * beta -
           2.0 * kStructuredBonus;
  }

  /// The weighted cost with m segments, minus the credit for each structured piece.
  [[nodiscard]] Candidate score(std::uint32_t m, double a, const CostWeights& w,
                                std::uint32_t n) const {
    return score_with_sigma(m, factor_term(len, a, m), w, n);
  }

  /// The same with the factor term σ given.
  [[nodiscard]] Candidate score_with_sigma(std::uint32_t m, double sigma, const CostWeights& w,
                                           std::uint32_t n) const {
    // weighted_cost's sum, term by term in its order: c1·φ + c2·ℓ + c3·σ + c4·β.
    double cost = angle_length + w.factor * sigma + w.balance * beta;
    if (corners_structured(corners_ij, n1, m)) cost -= kStructuredBonus;
    if (corners_structured(corners_ji, n - n1, m)) cost -= kStructuredBonus;
    return {i, j, m, cost};
  }
};

/// The cheapest valid diagonal splitter of a convex face, if any.
std::optional<Candidate> best_diagonal(const FaceShape& s, double a, const CostWeights& w) {
  const std::uint32_t n = s.size();
  const auto prefix = shoelace_prefix(s);
  std::vector<std::uint32_t> starts = s.corners;
  const std::uint32_t step = std::max<std::uint32_t>(1, n / kSampleCount);
  for (std::uint32_t i = 0; i < n; i += step) starts.push_back(i);
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());

  std::optional<Candidate> best;
  auto offer = [&](const Candidate& c) {
    const bool better = !best || c.cost < best->cost ||
                        (c.cost == best->cost && std::pair{c.i, c.j} < std::pair{best->i, best->j});
    if (better) best = c;
  };
  // The rays from one start often end at the same node: a pair is scored once (scoring it
  // again would offer identical candidates, which never win a tie against themselves).
  std::vector<std::uint32_t> seen;  // ends already tried from the current start
  auto consider = [&](std::uint32_t i, std::uint32_t j) {
    if (std::find(seen.begin(), seen.end(), j) != seen.end()) return;
    seen.push_back(j);
    if (!chord_is_interior(s, i, j)) return;
    ChordTerms t(s, prefix, i, j, w, true);
    const std::uint32_t n1 = t.n1;
    const double len = t.len;
    const std::uint32_t m0 = parity_chord_count(len, a, n1);
    // A chord whose every score would be above the best so far (by more than their rounding)
    // can neither win nor tie: its conditioning and corners are not worked out.
    if (best && w.factor >= 0.0) {
      const double floor = t.cost_floor(m0, a, w);
      if (floor - best->cost > 1e-9 * (1.0 + std::abs(floor) + std::abs(best->cost))) return;
    }
    if (!chord_is_conditioned(s, i, j, a)) return;
    t.find_corners(s);
    // Counts that make either piece a structured patch, when of the right parity and not far
    // off the chord's length (a factor 2 either way).
    std::array<std::uint32_t, 2> ms{structuring_count(t.corners_ij, n1),
                                    structuring_count(t.corners_ji, n - n1)};
    for (std::uint32_t& m : ms)
      if (m % 2 != n1 % 2 || !(m * a <= 2.0 * len && len <= 2.0 * m * a)) m = m0;
    for (std::uint32_t m : {m0, m0 + 2, m0 > 2 ? m0 - 2 : m0, ms[0], ms[1]}) {
      // Both pieces must be strictly smaller than the face, so the recursion ends.
      if (m >= n1 || m >= n - n1) continue;
      offer(t.score(m, a, w, n));
    }
  };
  // Peel splitters of a 4-corner face whose opposite counts differ: a chord from side A at k
  // sub-edges from its first corner to the opposite side C at k sub-edges before its end, with
  // m = the count of side D between them, cuts off the structured patch (k, m, k, nD).
  if (s.corners.size() == 4) {
    const auto nside = side_counts(s);
    const auto lengths = length_prefix(s);
    for (std::uint32_t q = 0; q < 4; ++q) {
      const std::uint32_t nA = nside[q], nC = nside[(q + 2) % 4], nD = nside[(q + 3) % 4];
      const std::uint32_t lo = std::min(nA, nC);
      if (lo < 2) continue;
      for (std::uint32_t k : {lo - 1, lo > 2 ? lo - 2 : lo - 1, (2 * lo) / 3, lo / 2, lo / 3}) {
        if (k < 1 || k >= lo) continue;
        const std::uint32_t i = (s.corners[q] + k) % n;  // on side A
        const std::uint32_t j =
            (s.corners[(q + 3) % 4] + n - k) % n;  // on side C, k before its end
        if (!chord_is_interior(s, i, j) || !chord_is_conditioned(s, i, j, a)) continue;
        const double len = norm(sub(s.points[j], s.points[i]));
        const std::uint32_t n1 = wrap(j + n - i, n);
        if (nD % 2 != n1 % 2 || nD >= n1 || nD >= n - n1) continue;
        if (!(nD * a <= kPeelRatio * len && len <= kPeelRatio * nD * a)) continue;
        // The patch's angles at the chord's ends: near-right, or the grid is skewed.
        const double at_j = piece_angle(s, j, i);
        const double at_i = angle_between(sub(s.points[(i + n - 1) % n], s.points[i]),
                                          sub(s.points[j], s.points[i]));
        if (std::abs(at_i - 90.0) > kPeelSkewDeg || std::abs(at_j - 90.0) > kPeelSkewDeg) continue;
        const ChordTerms terms(s, prefix, i, j, w);
        if (nD < kLongPeel) {
          offer(terms.score(nD, a, w, n));
        } else {
          const double len_d = side_length(s, lengths, s.corners[(q + 3) % 4], s.corners[q]);
          offer(terms.score_with_sigma(nD, std::abs(len - len_d) / a, w, n));
        }
      }
    }
  }
  for (std::uint32_t i : starts) {
    seen.clear();
    for (Point2 d : cast_directions(s, i)) {
      const auto hit = ray_target(s, i, d);
      if (!hit) continue;
      for (std::uint32_t dj : {0u, 1u, n - 1}) consider(i, wrap(*hit + dj, n));
    }
  }
  return best;
}

/// Centre node and spoke targets of a Y splitter for a triangle-like face, if its side counts
/// allow three structured patches (x_j >= 1 for the split of every side).
struct YSplit {
  std::array<std::uint32_t, 3> foot{};   ///< node index on side j where spoke j ends
  std::array<std::uint32_t, 3> spoke{};  ///< segment count of spoke j
  Point2 centre;                         ///< the interior node
};

/// The point nearest (least squares) to the three lines through the feet perpendicular to
/// their sides, so the spokes meet the sides at near-right angles (the incenter when the feet
/// are the incircle's touch points); nullopt if the system is degenerate or the point is not
/// well inside the feet's triangle (doubles; the caller checks the result exactly).
std::optional<Point2> perpendicular_centre(const FaceShape& s,
                                           const std::array<std::uint32_t, 3>& foot) {
  const std::uint32_t n = s.size();
  double a00 = 0, a01 = 0, a11 = 0, b0 = 0, b1 = 0;
  std::array<Point2, 3> f;
  for (int j = 0; j < 3; ++j) {
    f[j] = s.points[foot[j]];
    Point2 t = sub(s.points[(foot[j] + 1) % n], s.points[(foot[j] + n - 1) % n]);
    const double l = norm(t);
    if (!(l > 0.0)) return std::nullopt;
    t = {t.x / l, t.y / l};
    // (c - f)·t = 0  ->  t tᵀ c = t tᵀ f
    a00 += t.x * t.x, a01 += t.x * t.y, a11 += t.y * t.y;
    const double tf = t.x * f[j].x + t.y * f[j].y;
    b0 += t.x * tf, b1 += t.y * tf;
  }
  const double det = a00 * a11 - a01 * a01;
  if (!(det > 1e-6)) return std::nullopt;
  const Point2 c{(a11 * b0 - a01 * b1) / det, (a00 * b1 - a01 * b0) / det};
  for (int j = 0; j < 3; ++j) {
    const Point2 p = f[j], q = f[(j + 1) % 3];
    const double cr = (q.x - p.x) * (c.y - p.y) - (q.y - p.y) * (c.x - p.x);
    const double e = norm(sub(q, p));
    if (!(cr > kCentreMargin * e * e)) return std::nullopt;
  }
  return c;
}

std::optional<YSplit> y_splitter(const FaceShape& s, double a) {
  if (s.corners.size() != 3) return std::nullopt;
  const auto n = side_counts(s);
  const long sum = long(n[0]) + n[1] + n[2];
  if (sum % 2 != 0) return std::nullopt;
  std::array<long, 3> x{(long(n[0]) + n[1] - n[2]) / 2, (long(n[1]) + n[2] - n[0]) / 2,
                        (long(n[2]) + n[0] - n[1]) / 2};
  if (*std::min_element(x.begin(), x.end()) < 1) return std::nullopt;
  YSplit y;
  const std::uint32_t size = s.size();
  for (int j = 0; j < 3; ++j) y.foot[j] = (s.corners[j] + std::uint32_t(x[j])) % size;
  for (int j = 0; j < 3; ++j) y.spoke[j] = std::uint32_t(x[(j + 1) % 3]);
  const Point2 m0 = s.points[y.foot[0]], m1 = s.points[y.foot[1]], m2 = s.points[y.foot[2]];
  using geometry::orientation;
  // The patches are convex only if the centre is strictly inside the feet's triangle; spoke
  // counts far from the spokes' lengths would give badly stretched grids (on a large face,
  // spokes shorter than 0.65 of count·a already do: smoothing cannot undo it there).
  auto acceptable = [&](Point2 c) {
    if (orientation(m0, m1, c) <= 0 || orientation(m1, m2, c) <= 0 || orientation(m2, m0, c) <= 0)
      return false;
    for (int j = 0; j < 3; ++j) {
      const double ratio = norm(sub(s.points[y.foot[j]], c)) / (a * y.spoke[j]);
      if (ratio < (s.size() >= kLargeYFace ? kLargeYMinRatio : 0.5) || ratio > 2.0) return false;
    }
    return true;
  };
  // The centre goes where the spokes meet the sides at near-right angles, if that point is
  // well inside the feet's triangle and passes the checks; else to the feet's centroid. On a
  // large face a Y whose spokes misfit their counts at that natural centre is refused (the
  // centroid could pass the length check only by a skewed Y: star5's sharp tips), and the
  // diagonal splitter takes the face.
  const Point2 centroid{(m0.x + m1.x + m2.x) / 3.0, (m0.y + m1.y + m2.y) / 3.0};
  const auto perpendicular = perpendicular_centre(s, y.foot);
  if (perpendicular && acceptable(*perpendicular)) {
    y.centre = *perpendicular;
  } else if (perpendicular && s.size() >= kLargeYFace) {
    return std::nullopt;
  } else if (acceptable(centroid)) {
    y.centre = centroid;
  } else {
    return std::nullopt;
  }
  return y;
}

/// Applies a Y splitter: chord foot0 -> foot1 bent through the centre, then the third spoke.
/// Returns the three faces.
std::array<FaceId, 3> apply_y(Dcel& dcel, FaceId f, const FaceShape& s, const YSplit& y) {
  const HalfedgeId h0 = s.halfedges[y.foot[0]], h1 = s.halfedges[y.foot[1]];
  const HalfedgeId h2 = s.halfedges[y.foot[2]];
  // Chord from foot0 to foot1 (one segment), then bend it at the centre.
  const FaceId g = dcel.split_face(f, h0, h1);  // g: foot0 -> foot1, h1 ... prev(h0)
  const HalfedgeId chord = dcel.prev(h1);
  const HalfedgeId second = dcel.split_edge(chord, y.centre);  // centre -> foot1
  // g holds foot0 -> centre -> foot1, h1 ... prev(h0), so foot2 (on side 2) is in g too.
  const FaceId g2 = dcel.split_face(g, second, h2);
  // Subdivide the three spokes (centre -> foot j) on their own construction lines.
  const NodeId centre = dcel.origin(second);
  std::array<HalfedgeId, 3> to_foot;
  dcel.for_each_outgoing(centre, [&](HalfedgeId h) {
    for (int j = 0; j < 3; ++j)
      if (dcel.target(h) == dcel.origin(s.halfedges[y.foot[j]])) to_foot[j] = h;
  });
  for (int j = 0; j < 3; ++j) subdivide_chord_edge(dcel, to_foot[j], y.spoke[j]);
  return {f, g, g2};
}

}  // namespace

/// Whether face f is a structured patch to leave to the grid fill: four corners and matching
/// counts (as is_structured_patch), and not skewed, i.e. not two opposite corners both sharper
/// than kSkewDeg. A skewed patch's grid would be rhombi of that angle throughout (an acute tip
/// filled by one patch: star5's tips were 36° rhombi from the tip to the centre), so it is
/// split further, which confines the sharp angle to the quads at the tip.
bool unskewed_structured_patch(const Dcel& dcel, FaceId f) {
  const std::vector<Point2> ring = face_points(dcel, f);
  const auto c = structured_corners(ring);
  if (!c) return false;
  const std::size_t n = ring.size();
  std::array<double, 4> ang{};
  for (int k = 0; k < 4; ++k) {
    const std::size_t i = (*c)[k];
    ang[k] = angle_between(sub(ring[(i + 1) % n], ring[i]), sub(ring[(i + n - 1) % n], ring[i]));
  }
  return !((ang[0] < kSkewDeg && ang[2] < kSkewDeg) || (ang[1] < kSkewDeg && ang[3] < kSkewDeg));
}

namespace {

/// What split_faces does with one face, decided from the face alone (so faces are planned in
/// parallel): leave it (small, or an unskewed structured patch), try a needle cut first (applied
/// in order, the rest decided then), a Y splitter, a diagonal one, or nothing (no valid chord:
/// the fill's fallback takes the face).
struct FacePlan {
  enum class Kind { kLeave, kNeedle, kY, kDiagonal, kNone } kind = Kind::kLeave;
  FaceShape shape;
  YSplit y;
  Candidate diagonal;
};

/// The Y or diagonal part of a plan (after any needle cut was tried).
void plan_splitter(FacePlan& plan, const MeshOptions& options) {
  if (const auto y = y_splitter(plan.shape, options.size)) {
    plan.kind = FacePlan::Kind::kY, plan.y = *y;
  } else if (const auto c = best_diagonal(plan.shape, options.size, options.weights)) {
    plan.kind = FacePlan::Kind::kDiagonal, plan.diagonal = *c;
  } else {
    plan.kind = FacePlan::Kind::kNone;
  }
}

/// The plan of face f; reads the dcel only.
FacePlan plan_face(Dcel& dcel, FaceId f, const MeshOptions& options) {
  FacePlan plan;
  if (dcel.face_size(f) <= kTemplateLimit || unskewed_structured_patch(dcel, f)) return plan;
  plan.shape = face_shape(dcel, f);
  if (needle_tip(plan.shape)) {  // cut_needle changes the face: applied in order
    plan.kind = FacePlan::Kind::kNeedle;
    return plan;
  }
  plan_splitter(plan, options);
  return plan;
}

/// Carries out the plan of face f, appending the faces to split further to next.
void apply_plan(Dcel& dcel, FaceId f, FacePlan& plan, const MeshOptions& options,
                std::vector<FaceId>& next) {
  if (plan.kind == FacePlan::Kind::kNeedle) {
    if (cut_needle(dcel, f, plan.shape, options.size)) {
      next.push_back(f);  // the rest of the face, beyond the ladder
      return;
    }
    plan_splitter(plan, options);
  }
  if (plan.kind == FacePlan::Kind::kY) {
    for (FaceId g : apply_y(dcel, f, plan.shape, plan.y)) next.push_back(g);
  } else if (plan.kind == FacePlan::Kind::kDiagonal) {
    const FaceShape& s = plan.shape;
    const Candidate& c = plan.diagonal;
    next.push_back(f);
    next.push_back(add_chord(dcel, f, s.halfedges[c.i], s.halfedges[c.j], c.m));
  }
}

}  // namespace

void split_faces(Dcel& dcel, const MeshOptions& options) {
  // Wave by wave: every face of a wave is planned (in parallel: a plan reads the dcel only),
  // then the plans are applied in wave order, whose pieces make the next wave. The order of
  // the dcel's changes, hence the mesh, does not depend on the thread count.
  (void)dcel.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);  // exists before reads
  match_wall_counts(dcel, options.size);  // before any face is planned: walls are boundary
  const int threads = resolve_threads(options.threads);
  std::optional<LoopPool> pool;
  if (threads > 1) pool.emplace(threads);
  std::vector<FaceId> wave, next;
  for (std::uint32_t k = 0; k < dcel.face_capacity(); ++k)
    if (!dcel.is_removed(FaceId(k))) wave.push_back(FaceId(k));
  std::vector<FacePlan> plans;
  while (!wave.empty()) {
    check_deadline("split_faces");
    plans.assign(wave.size(), FacePlan{});
    const LoopPool::Body plan_all = [&](std::size_t begin, std::size_t end, std::size_t) {
      for (std::size_t i = begin; i < end; ++i) plans[i] = plan_face(dcel, wave[i], options);
    };
    if (pool && wave.size() > 1)
      pool->run(wave.size(), 1, plan_all);
    else
      plan_all(0, wave.size(), 0);
    next.clear();
    for (std::size_t i = 0; i < wave.size(); ++i) {
      if ((i & 255) == 255) check_deadline("split_faces");
      apply_plan(dcel, wave[i], plans[i], options, next);
    }
    wave.swap(next);
  }
}

}  // namespace quadra::mesh
