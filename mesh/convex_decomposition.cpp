// Stage 3: holes joined and reflex vertices resolved by chords (DESIGN §5).
//
// Candidates for a reflex corner: corners of the same face at the k nearest nodes (rtree), plus
// one Steiner target where the bisector ray of the reflex angle first hits an edge (that
// sub-edge is then split into three, so both faces beside it gain 2 half-edges and stay even).
// Every candidate is validated by exact predicates (wedges at both ends, no edge touched);
// the cheapest under c1·φ + c2·ℓ + c3·σ + c4·β wins. Parity needs n1 mod 2, read in O(1)
// from a per-half-edge label (position along its face cycle mod 2) that chords never force to
// renumber: a cycle is even, so labels alternate consistently around every face.
#include "mesh/convex_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "geometry/predicates.hpp"
#include "mesh/chord.hpp"
#include "mesh/deadline.hpp"
#include "mesh/splitting_cost.hpp"
#include "mesh/visibility.hpp"

namespace quadra::mesh {
namespace {

/// Nodes asked from the rtree per reflex corner at first (doubled when none is valid).
constexpr std::uint32_t kNearest = 24;
/// Cost bonus of a chord that also resolves a reflex corner at its other end (one chord for two).
constexpr double kReflexPairBonus = 0.5;
/// Cost penalty of the ray candidate: it adds two Steiner nodes on the boundary of two faces.
constexpr double kSteinerPenalty = 0.1;
/// The β walk gives up after this many half-edges per side; β is then taken as 0 (both pieces
/// are large), which keeps each candidate O(1).
constexpr std::uint32_t kAreaWalkCap = 64;
/// The ray target is kept in [kRayClamp, 1 − kRayClamp] of the hit sub-edge, so the three new
/// pieces are not slivers.
constexpr double kRayClamp = 0.25;
/// Grid mode (orthogonal boundary on stations, see plan_boundary): cost penalty of a chord that
/// is not axis-parallel, so one is taken only where no axis-parallel chord is valid.
constexpr double kOffAxisPenalty = 4.0;
/// A reflex corner whose shorter edge is under this share of a is dense: its chord is graded
/// (graded_points), so that the next reflex corner of the run finds a sub-node near it.
constexpr double kDenseShare = 0.25;
/// Growth of a graded chord's pieces from its dense end (1.5 did better on fractal coasts at
/// 1e3 quads, but cost norway's mean at 1e4 0.002 more: docs/algorithms.md §2).
constexpr double kGradeRatio = 2.0;
/// Least angle (degrees) a graded chord makes with the edges at its dense corner.
constexpr double kGradeMinAngle = 1.0;

double cross(Point2 p, Point2 q) { return p.x * q.y - p.y * q.x; }

/// The chord from c.at towards q passes either neighbour of the corner nearer than clearance.
bool passes_near(const Corner& c, Point2 q, double clearance) {
  return mesh::passes_near(c.at, c.prev, q, clearance) ||
         mesh::passes_near(c.at, c.next, q, clearance);
}
double dist(Point2 p, Point2 q) { return std::hypot(q.x - p.x, q.y - p.y); }
Point2 lerp(Point2 p, Point2 q, double t) { return {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)}; }

/// One candidate chord end for a reflex corner.
struct Candidate {
  double cost = std::numeric_limits<double>::infinity();
  HalfedgeId target;    ///< corner at the other end, or (ray) the hit half-edge in the face
  bool ray = false;     ///< target is a Steiner point on `target`'s sub-edge
  double s = 0.0;       ///< ray: parameter of the Steiner point along the hit half-edge
  std::uint32_t m = 1;  ///< parity-correct segment count
  [[nodiscard]] bool found() const { return target.valid(); }
};

/// The post-split geometry of a ray candidate: the Steiner point, the extra node, the corner.
struct RaySplit {
  Point2 at, extra;     ///< Steiner target and the second new node
  Corner corner;        ///< corner at `at` in the face after the split
  Point2 far_a, far_b;  ///< the new piece not incident to `at`
  bool extra_before;    ///< the extra node lies between origin and `at`
};

class Decomposer {
 public:
  Decomposer(Dcel& d, const MeshOptions& o)
      : d_(d),
        opt_(o),
        a_(o.size),
        line_(d.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag)),
        edges_(d),
        nodes_(d) {
    if (!(a_ > 0.0)) throw std::invalid_argument("decompose_convex: options.size must be > 0");
    double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
    for (std::uint32_t v = 0; v < d.node_capacity(); ++v) {
      const Point2 p = d.point(NodeId{v});
      lo_x = std::min(lo_x, p.x), lo_y = std::min(lo_y, p.y);
      hi_x = std::max(hi_x, p.x), hi_y = std::max(hi_y, p.y);
    }
    diag_ = 2.0 * std::hypot(hi_x - lo_x, hi_y - lo_y) + 1.0;
    // Strict mode: chords keep this distance from edges they do not end on (chord.hpp).
    clearance_ = chord_clearance(
        a_, std::max({std::abs(lo_x), std::abs(lo_y), std::abs(hi_x), std::abs(hi_y)}));
    detect_grid();
  }

  void run() {
    for (std::uint32_t f = 0; f < d_.face_capacity(); ++f)
      if (!d_.is_removed(FaceId{f}) && !d_.inner_cycles(FaceId{f}).empty()) join_holes(FaceId{f});
    label_faces();
    // Fixed order: node ids; new nodes are appended, so they are visited too. A chord may end
    // at an earlier node on a rounding-level reflex piece, so passes repeat until none is left.
    for (std::uint32_t pass = 0, resolved = 1; resolved > 0; ++pass) {
      if (pass > 8) fail(NodeId{0}, "reflex corners keep reappearing after 8 passes");
      resolved = 0;
      for (std::uint32_t v = 0; v < d_.node_capacity(); ++v) {
        if ((v & 255) == 0) check_deadline("decompose_convex");
        for (std::uint32_t guard = 0;; ++guard) {
          const HalfedgeId c = reflex_corner_at(NodeId{v});
          if (!c.valid()) break;
          if (guard > 64) fail(NodeId{v}, "reflex corner keeps reappearing");
          resolve(c);
          ++resolved;
        }
      }
    }
  }

 private:
  // ---- grid mode (interval assignment of orthogonal boundaries) -----------------------------
  /// Grid mode holds when every boundary sub-edge is axis-parallel and spans exactly one
  /// interval between consecutive node coordinates (the boundary was subdivided on stations).
  void detect_grid() {
    std::vector<double> xs, ys;
    for (std::uint32_t v = 0; v < d_.node_capacity(); ++v) {
      if (d_.is_removed(NodeId{v})) continue;
      xs.push_back(d_.point(NodeId{v}).x), ys.push_back(d_.point(NodeId{v}).y);
    }
    auto uniq = [](std::vector<double>& v) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    };
    uniq(xs), uniq(ys);
    gx_ = std::move(xs), gy_ = std::move(ys);
    grid_ = false;
    for (std::uint32_t h = 0; h < d_.halfedge_capacity(); ++h) {
      const HalfedgeId he{h};
      if (d_.is_removed(he)) continue;
      const Point2 p = d_.point(d_.origin(he)), q = d_.point(d_.target(he));
      if (!axis_parallel(p, q) || grid_count(p, q) != 1) return;
    }
    grid_ = true;
  }

  [[nodiscard]] static bool axis_parallel(Point2 p, Point2 q) { return p.x == q.x || p.y == q.y; }

  /// Pieces of the axis-parallel segment p q cut at the stations (node coordinates) strictly
  /// between its ends: one more than those stations, whether or not the ends are stations (a
  /// ray's Steiner target is not: counting the stations in (min, max] then gave one piece fewer
  /// than grid_nodes makes, and an odd face, on an L-shaped hall with a column at a = 0.58).
  [[nodiscard]] std::uint32_t grid_count(Point2 p, Point2 q) const {
    const bool vertical = p.x == q.x;
    const std::vector<double>& st = vertical ? gy_ : gx_;
    const double u = vertical ? p.y : p.x, w = vertical ? q.y : q.x;
    return 1 + std::uint32_t(std::lower_bound(st.begin(), st.end(), std::max(u, w)) -
                             std::upper_bound(st.begin(), st.end(), std::min(u, w)));
  }

  /// The stations strictly between p and q (axis-parallel), in order from p, as chord nodes.
  [[nodiscard]] std::vector<Point2> grid_nodes(Point2 p, Point2 q) const {
    const bool vertical = p.x == q.x;
    const std::vector<double>& st = vertical ? gy_ : gx_;
    const double u = vertical ? p.y : p.x, w = vertical ? q.y : q.x;
    std::vector<Point2> out;
    for (auto it = std::upper_bound(st.begin(), st.end(), std::min(u, w));
         it != st.end() && *it < std::max(u, w); ++it)
      out.push_back(vertical ? Point2{p.x, *it} : Point2{*it, p.y});
    if (u > w) std::reverse(out.begin(), out.end());
    return out;
  }

  /// Segment count of the chord p q: in grid mode an axis-parallel chord crosses the stations
  /// (when that count has the right parity), else the parity-correct count nearest len/a.
  [[nodiscard]] std::uint32_t count_for(Point2 p, Point2 q, double len,
                                        std::uint8_t parity_n1) const {
    if (grid_ && axis_parallel(p, q)) {
      const std::uint32_t mg = grid_count(p, q);
      if (mg >= 1 && mg % 2 == parity_n1) return mg;
    }
    return chord_count(len, parity_n1);
  }

  [[nodiscard]] double axis_penalty(Point2 p, Point2 q) const {
    return grid_ && !axis_parallel(p, q) ? kOffAxisPenalty : 0.0;
  }

  /// Subdivides the new chord edge e into m pieces: on the stations in grid mode, else evenly.
  void subdivide_new_chord(HalfedgeId e, std::uint32_t m) {
    const Point2 p = d_.point(d_.origin(e)), q = d_.point(d_.target(e));
    if (grid_ && axis_parallel(p, q) && grid_count(p, q) == m)
      subdivide_chord_edge_through(d_, e, grid_nodes(p, q));
    else
      subdivide_chord_edge(d_, e, m);
  }

  // ---- shared helpers ----------------------------------------------------------------------
  [[nodiscard]] bool reflex(HalfedgeId h) const {
    const std::uint32_t l = line_[h];
    if (l != kNoTag && l == line_[d_.prev(h)]) return false;  // flat by construction
    return corner_is_reflex(corner_of(d_, h));
  }

  /// The reflex corner at v with the lowest half-edge id, or invalid.
  [[nodiscard]] HalfedgeId reflex_corner_at(NodeId v) const {
    HalfedgeId best;
    d_.for_each_outgoing(v, [&](HalfedgeId h) {
      if (d_.face_of(h) != kOuter && (!best.valid() || h < best) && reflex(h)) best = h;
    });
    return best;
  }

  [[noreturn]] void fail(NodeId v, const std::string& why) const {
    std::ostringstream os;
    os.precision(17);
    os << "decompose_convex: " << why << " at node " << v.idx() << " (" << d_.point(v).x << ", "
       << d_.point(v).y << ")";
    throw std::logic_error(os.str());
  }

  void grow() {
    parity_.resize(d_.halfedge_capacity(), 0);
    cycle_.resize(d_.halfedge_capacity(), 0);
    area_.resize(d_.face_capacity(), 0.0);
  }

  /// Indexes the m pieces of a chord starting at `first` (along next) and their new nodes.
  void index_chord(HalfedgeId first, std::uint32_t m) {
    HalfedgeId h = first;
    for (std::uint32_t k = 0; k < m; ++k, h = d_.next(h)) {
      edges_.insert(edge_of(h));
      if (k > 0) nodes_.insert(d_.origin(h), d_.point(d_.origin(h)));
    }
  }

  // ---- holes -------------------------------------------------------------------------------
  void join_holes(FaceId f) {
    grow();
    std::vector<HalfedgeId> holes = d_.inner_cycles(f);
    d_.traverse_face(f, [&](HalfedgeId h) { cycle_[h.idx()] = 0; });
    for (std::size_t i = 0; i < holes.size(); ++i)
      for_cycle(holes[i], [&](HalfedgeId h) { cycle_[h.idx()] = std::uint32_t(i + 1); });
    // Bridges end on the joined cycle only: its nodes get their own index, so that a corner of
    // a hole of many nodes finds joined nodes among its nearest without first passing every
    // node of its own hole (a 1e4-node hole took 13 s of k-nearest queries, quadratic).
    NodeIndex joined;
    d_.traverse_face(f, [&](HalfedgeId h) { joined.insert(d_.origin(h), d_.point(d_.origin(h))); });
    std::vector<std::size_t> pending(holes.size());
    for (std::size_t i = 0; i < holes.size(); ++i) pending[i] = i;
    while (!pending.empty()) {
      std::vector<std::size_t> left;
      for (std::size_t i : pending)
        if (!bridge_hole(f, holes[i], joined)) left.push_back(i);
      if (left.size() == pending.size())
        fail(d_.origin(holes[left.front()]), "no hole can be joined to the outer cycle");
      pending = std::move(left);
    }
  }

  template <class Fn>
  void for_cycle(HalfedgeId start, Fn fn) const {
    HalfedgeId h = start;
    do {
      fn(h);
      h = d_.next(h);
    } while (h != start);
  }

  /// Joins the hole cycle through `hole` to the joined cycle (its nodes indexed in `joined`,
  /// which gains the hole's and the bridge's) by the cheapest valid bridge.
  bool bridge_hole(FaceId f, HalfedgeId hole, NodeIndex& joined) {
    std::vector<HalfedgeId> corners;
    for_cycle(hole, [&](HalfedgeId h) { corners.push_back(h); });
    Candidate best;
    HalfedgeId best_from;
    for (const bool strict : {true, false}) {
      strict_ = strict;
      for (std::uint32_t k = kNearest; !best.found(); k *= 2) {
        for (HalfedgeId c : corners) {
          const Corner cv = corner_of(d_, c);
          for (NodeId u : joined.nearest(cv.at, k)) {
            d_.for_each_outgoing(u, [&](HalfedgeId g) {
              if (d_.face_of(g) != f || cycle_[g.idx()] != 0) return;
              if (evaluate_bridge(c, cv, g, best)) best_from = c;
            });
          }
        }
        if (k >= joined.size()) break;
      }
      if (best.found()) break;
    }
    if (!best.found()) return false;
    HalfedgeId h = best_from;
    std::vector<HalfedgeId> hole_edges;
    for_cycle(hole, [&](HalfedgeId x) { hole_edges.push_back(x); });
    const HalfedgeId e = d_.connect_hole(f, best.target, h);
    subdivide_new_chord(e, best.m);
    grow();
    for (HalfedgeId x : hole_edges) {
      cycle_[x.idx()] = 0;
      joined.insert(d_.origin(x), d_.point(d_.origin(x)));
    }
    HalfedgeId x = e;
    for (std::uint32_t k = 0; k < best.m; ++k, x = d_.next(x)) {
      cycle_[x.idx()] = cycle_[d_.twin(x).idx()] = 0;
      if (k > 0) joined.insert(d_.origin(x), d_.point(d_.origin(x)));
    }
    index_chord(e, best.m);
    return true;
  }

  /// Scores the bridge from hole corner c to joined corner g; updates best if valid and cheaper.
  bool evaluate_bridge(HalfedgeId c, const Corner& cv, HalfedgeId g, Candidate& best) const {
    const Corner cu = corner_of(d_, g);
    if (!in_open_wedge(cv, cu.at) || !in_open_wedge(cu, cv.at)) return false;
    const double len = dist(cv.at, cu.at);
    auto m = std::uint32_t(std::max(1.0, std::round(len / a_)));
    if (grid_ && axis_parallel(cv.at, cu.at))
      m = std::max<std::uint32_t>(1, grid_count(cv.at, cu.at));
    double cost = opt_.weights.angle * angle_term(cv, cu) +
                  opt_.weights.length * length_term(len, a_) +
                  opt_.weights.factor * factor_term(len, a_, m) + axis_penalty(cv.at, cu.at);
    // Prefer hole nodes that are reflex for the domain: the bridge resolves them.
    if (reflex(c) && splits_below_180(cv, cu.at)) cost -= kReflexPairBonus;
    if (reflex(g) && splits_below_180(cu, cv.at)) cost -= kReflexPairBonus;
    if (!(cost < best.cost)) return false;
    if (!edges_.segment_clear(cv.at, cu.at, d_.origin(c), d_.origin(g))) return false;
    if (!pieces_valid(cv, cu, d_.origin(c), d_.origin(g), m, false, nullptr)) return false;
    if (!conditioned(cv, cu, d_.origin(c), d_.origin(g))) return false;
    best = Candidate{cost, g, false, 0.0, m};
    return true;
  }

  // ---- parity labels and areas ---------------------------------------------------------------
  void label_faces() {
    grow();
    for (std::uint32_t fi = 0; fi < d_.face_capacity(); ++fi) {
      const FaceId f{fi};
      if (d_.is_removed(f)) continue;
      std::uint8_t p = 0;
      std::uint32_t n = 0;
      d_.traverse_face(f, [&](HalfedgeId h) { parity_[h.idx()] = p, p ^= 1, ++n; });
      if (n % 2 != 0) {
        std::ostringstream os;
        os << "decompose_convex: face " << fi << " has an odd number (" << n
           << ") of boundary sub-edges";
        throw std::logic_error(os.str());
      }
      area_[fi] = face_area(d_, f);
    }
  }

  /// Twice the signed area of the closed polygon origin(from), …, origin(to) [, tail], walking
  /// at most kAreaWalkCap half-edges; nullopt when the side is longer.
  [[nodiscard]] std::optional<double> side_area2(HalfedgeId from, HalfedgeId to,
                                                 const Point2* tail) const {
    const Point2 first = d_.point(d_.origin(from));
    double sum = 0.0;
    Point2 last = first;
    std::uint32_t steps = 0;
    for (HalfedgeId h = from; h != to; h = d_.next(h)) {
      if (++steps > kAreaWalkCap) return std::nullopt;
      const Point2 q = d_.point(d_.target(h));
      sum += cross(last, q);
      last = q;
    }
    if (tail)
      sum += cross(last, *tail) + cross(*tail, first);
    else
      sum += cross(last, first);
    return sum;
  }

  /// β from whichever side is short enough to walk (the other is the face area minus it).
  [[nodiscard]] double balance(FaceId f, std::optional<double> side1,
                               std::optional<double> side2) const {
    const double total = area_[f.idx()];
    if (side1) return balance_term(0.5 * *side1, total - 0.5 * *side1);
    if (side2) return balance_term(0.5 * *side2, total - 0.5 * *side2);
    return 0.0;
  }

  [[nodiscard]] std::uint32_t chord_count(double len, std::uint8_t parity_n1) const {
    return parity_chord_count(len, a_, parity_n1 ? 1u : 2u);
  }

  // ---- reflex resolution -------------------------------------------------------------------
  void resolve(HalfedgeId c) {
    strict_ = true;
    Candidate best = best_chord(c);
    if (!best.found()) {
      strict_ = false;  // no well-conditioned chord: any exactly valid one
      best = best_chord(c);
    }
    if (!best.found()) {
      const Corner cv = corner_of(d_, c);
      std::ostringstream os;
      os.precision(17);
      os << "no valid chord for a reflex corner (half-edge " << c.idx() << ", prev (" << cv.prev.x
         << ", " << cv.prev.y << "), next (" << cv.next.x << ", " << cv.next.y << "), face size "
         << d_.face_size(d_.face_of(c)) << ")";
      fail(d_.origin(c), os.str());
    }
    const HalfedgeId g = best.ray ? split_for_ray(best) : best.target;
    commit_chord(c, g, best.m, graded_points(c, g, best.m));
  }

  /// Sub-nodes (from origin(c) to origin(g)) of a chord graded from a corner whose edges are
  /// much shorter than a: pieces of the corner's shortest edge growing by kGradeRatio up to a,
  /// the rest even, the count of m's parity; empty where c is not dense or the pieces fail
  /// points_valid (the chord then gets m even pieces).
  [[nodiscard]] std::vector<Point2> graded_points(HalfedgeId c, HalfedgeId g,
                                                  std::uint32_t m) const {
    if (grid_) return {};
    const Corner cv = corner_of(d_, c), cu = corner_of(d_, g);
    const double h = std::min(dist(cv.prev, cv.at), dist(cv.at, cv.next));
    const double len = dist(cv.at, cu.at);
    if (!(h < kDenseShare * a_) || !(len > 4.0 * h)) return {};
    // A sub-node h from the corner lies h·sin(angle) from the corner's edges: a chord leaving
    // it at under 1° (a last resort, kSliverTier) is not graded. (Under 30°, the sharp tier,
    // would cost the fractal coasts of docs/robustness.md a third of their p01 gain at 1e4.)
    const SplitAngles at_c = split_angles_deg(cv, cu.at);
    if (std::min(at_c.to_next, at_c.to_prev) < kGradeMinAngle) return {};
    std::vector<double> pieces;
    double done = 0.0;
    for (double size = h; size < a_ && done + 2.0 * size < len; size *= kGradeRatio)
      pieces.push_back(size), done += size;
    const double rest = len - done;
    std::uint32_t even = std::max<std::uint32_t>(1, std::uint32_t(std::lround(rest / a_)));
    if ((pieces.size() + even) % 2 != m % 2) ++even;
    for (std::uint32_t k = 0; k < even; ++k) pieces.push_back(rest / double(even));
    std::vector<Point2> points;
    double at = 0.0;
    for (std::size_t k = 0; k + 1 < pieces.size(); ++k) {
      at += pieces[k];
      points.push_back(lerp(cv.at, cu.at, at / len));
    }
    if (points.empty()) return {};
    // A ray's hit edge is already split (split_for_ray): the edge index has its pieces.
    const auto m_graded = std::uint32_t(points.size() + 1);
    const auto point = [&](std::uint32_t k) {
      return k == 0 ? cv.at : k == m_graded ? cu.at : points[k - 1];
    };
    if (!points_valid(cv, cu, d_.origin(c), d_.origin(g), m_graded, point, true, nullptr))
      return {};
    return points;
  }

  /// The cheapest chord for reflex corner c under the current conditioning mode.
  [[nodiscard]] Candidate best_chord(HalfedgeId c) const {
    const FaceId f = d_.face_of(c);
    const Corner cv = corner_of(d_, c);
    Candidate best;
    for (std::uint32_t k = kNearest;; k *= 2) {
      for (NodeId u : nodes_.nearest(cv.at, k)) {
        if (u == d_.origin(c)) continue;
        d_.for_each_outgoing(u, [&](HalfedgeId g) {
          if (d_.face_of(g) == f) evaluate_node(c, cv, g, best);
        });
      }
      if (k == kNearest) evaluate_ray(c, cv, best);
      if (best.found() || k >= nodes_.size()) break;
    }
    if (!best.found()) {  // complete fallback: every corner of the face
      d_.traverse_face(f, [&](HalfedgeId g) {
        if (d_.origin(g) != d_.origin(c)) evaluate_node(c, cv, g, best);
      });
    }
    return best;
  }

  /// Strict mode only: the chord passes no neighbour of its ends and no other edge nearer than
  /// the clearance.
  [[nodiscard]] bool conditioned(const Corner& cv, const Corner& cu, NodeId nv, NodeId nu,
                                 std::uint32_t skip_edge = kNoTag) const {
    if (!strict_) return true;
    return !passes_near(cv, cu.at, clearance_) && !passes_near(cu, cv.at, clearance_) &&
           edges_.segment_has_clearance(cv.at, cu.at, nv, nu, clearance_, skip_edge);
  }

  /// Exact checks of the chord as it will be built: its m − 1 sub-nodes are rounded, so the
  /// straight segment's tests do not cover them. The first and last pieces must still leave
  /// both ends inside their wedges (split below 180° at a reflex start when `resolve`), and no
  /// piece may touch an edge (or, for a ray target, the three planned pieces of the hit edge).
  [[nodiscard]] bool pieces_valid(const Corner& cv, const Corner& cu, NodeId nv, NodeId nu,
                                  std::uint32_t m, bool resolve, const RaySplit* ray,
                                  std::uint32_t skip_edge = kNoTag) const {
    if (m == 1) return true;
    return points_valid(
        cv, cu, nv, nu, m, [&](std::uint32_t k) { return chord_point(cv.at, cu.at, k, m); },
        resolve, ray, skip_edge);
  }

  /// pieces_valid for the chord whose k-th node (k = 0 … m, the ends included) is point(k).
  template <class PointOf>
  [[nodiscard]] bool points_valid(const Corner& cv, const Corner& cu, NodeId nv, NodeId nu,
                                  std::uint32_t m, PointOf point, bool resolve, const RaySplit* ray,
                                  std::uint32_t skip_edge = kNoTag) const {
    const Point2 first = point(1), last = point(m - 1);
    if (resolve ? !splits_at_most_180(cv, first) : !in_open_wedge(cv, first)) return false;
    if (!in_open_wedge(cu, last)) return false;
    for (std::uint32_t k = 0; k < m; ++k) {
      const Point2 a = point(k), b = point(k + 1);
      if (!edges_.segment_clear(a, b, k == 0 ? nv : NodeId{}, k + 1 == m ? nu : NodeId{},
                                skip_edge))
        return false;
      if (ray && geometry::segments_intersect(a, b, ray->far_a, ray->far_b)) return false;
      if (ray && k + 1 < m &&
          (geometry::segments_intersect(a, b, ray->corner.prev, ray->at) ||
           geometry::segments_intersect(a, b, ray->at, ray->corner.next)))
        return false;
    }
    return true;
  }

  void evaluate_node(HalfedgeId c, const Corner& cv, HalfedgeId g, Candidate& best) const {
    const Corner cu = corner_of(d_, g);
    if (!splits_at_most_180(cv, cu.at) || !in_open_wedge(cu, cv.at)) return;
    const double len = dist(cv.at, cu.at);
    const std::uint32_t m = count_for(cv.at, cu.at, len, parity_[c.idx()] ^ parity_[g.idx()]);
    double cost = opt_.weights.angle * angle_term(cv, cu) +
                  opt_.weights.length * length_term(len, a_) +
                  opt_.weights.factor * factor_term(len, a_, m) + axis_penalty(cv.at, cu.at);
    if (reflex(g) && splits_below_180(cu, cv.at)) cost -= kReflexPairBonus;
    if (!(cost < best.cost)) return;  // β >= 0 can only add
    const FaceId f = d_.face_of(c);
    cost += opt_.weights.balance * balance(f, side_area2(c, g, nullptr), side_area2(g, c, nullptr));
    if (!(cost < best.cost)) return;
    if (!edges_.segment_clear(cv.at, cu.at, d_.origin(c), d_.origin(g))) return;
    if (!pieces_valid(cv, cu, d_.origin(c), d_.origin(g), m, true, nullptr)) return;
    if (!conditioned(cv, cu, d_.origin(c), d_.origin(g))) return;
    best = Candidate{cost, g, false, 0.0, m};
  }

  /// Where the split for a ray target at parameter s on half-edge e puts its nodes.
  [[nodiscard]] RaySplit ray_split(HalfedgeId e, double s) const {
    const Point2 A = d_.point(d_.origin(e)), B = d_.point(d_.target(e));
    RaySplit r{};
    r.at = lerp(A, B, s);
    r.extra_before = s >= 0.5;  // the extra node goes into the longer remainder
    if (r.extra_before) {
      r.extra = lerp(A, B, 0.5 * s);
      r.corner = Corner{r.extra, r.at, B};
      r.far_a = A, r.far_b = r.extra;
    } else {
      r.extra = lerp(A, B, 0.5 * (1.0 + s));
      r.corner = Corner{A, r.at, r.extra};
      r.far_a = r.extra, r.far_b = B;
    }
    return r;
  }

  void evaluate_ray(HalfedgeId c, const Corner& cv, Candidate& best) const {
    // Bisector: the outgoing direction turned counter-clockwise by half the interior angle.
    const double half = 0.5 * corner_angle_deg(cv) * (3.14159265358979323846 / 180.0);
    const double ox = cv.next.x - cv.at.x, oy = cv.next.y - cv.at.y;
    evaluate_ray_direction(
        c, cv,
        {ox * std::cos(half) - oy * std::sin(half), ox * std::sin(half) + oy * std::cos(half)},
        true, best);
    // Extensions of both incident edges: the cut that makes rectangles of orthogonal shapes.
    evaluate_ray_direction(c, cv, {cv.at.x - cv.prev.x, cv.at.y - cv.prev.y}, false, best);
    evaluate_ray_direction(c, cv, {cv.at.x - cv.next.x, cv.at.y - cv.next.y}, false, best);
  }

  /// Casts a ray from the corner; a hit near a node of the hit sub-edge tries that node, else
  /// a Steiner target (clamped inside the sub-edge when `clamp`).
  void evaluate_ray_direction(HalfedgeId c, const Corner& cv, Point2 dir, bool clamp,
                              Candidate& best) const {
    const FaceId f = d_.face_of(c);
    const auto hit = edges_.cast_ray(cv.at, dir, d_.origin(c), diag_);
    if (!hit) return;
    HalfedgeId e = hit->halfedge;
    double s = hit->s_edge;
    // A bridge to a hole has both sides in f: the side the ray meets has the corner on its left.
    const bool both_in_f = d_.face_of(e) == f && d_.face_of(d_.twin(e)) == f;
    if (d_.face_of(e) != f ||
        (both_in_f &&
         geometry::orientation(d_.point(d_.origin(e)), d_.point(d_.target(e)), cv.at) < 0))
      e = d_.twin(e), s = 1.0 - s;
    if (d_.face_of(e) != f) return;
    // The clamped target makes even pieces; in a narrow valid cone only the hit itself fits.
    if (!clamp) {
      if (s < kRayClamp || s > 1.0 - kRayClamp) {
        const HalfedgeId g = s < kRayClamp ? e : d_.next(e);
        if (d_.origin(g) != d_.origin(c)) evaluate_node(c, cv, g, best);
        return;
      }
      evaluate_ray_target(c, cv, e, s, best);
      return;
    }
    const double clamped = std::clamp(s, kRayClamp, 1.0 - kRayClamp);
    // The clamped target may be invalid, or, where the hit edge starts next to the corner (a
    // narrow slot), so close to its line that the chord leaves an angle under 1°: then the hit
    // itself (tests/data/degenerate/dense_smooth_curve.poly.txt at a = 0.0563).
    const bool valid = evaluate_ray_target(c, cv, e, clamped, best);
    if (clamped != s && (!valid || best.cost >= opt_.weights.angle * kSliverTier))
      evaluate_ray_target(c, cv, e, s, best);
  }

  /// Scores the Steiner target at parameter s on half-edge e (in c's face); true if valid.
  bool evaluate_ray_target(HalfedgeId c, const Corner& cv, HalfedgeId e, double s,
                           Candidate& best) const {
    const FaceId f = d_.face_of(c);
    const RaySplit r = ray_split(e, s);
    const Point2 A = d_.point(d_.origin(e)), B = d_.point(d_.target(e));
    if (r.at == A || r.at == B || r.extra == A || r.extra == B || r.extra == r.at) return false;
    if (!splits_at_most_180(cv, r.at) || !in_open_wedge(r.corner, cv.at)) return false;
    const double len = dist(cv.at, r.at);
    // Corner at the Steiner point: pieces along e carry labels L, L+1, L.
    const std::uint8_t label_at = parity_[e.idx()] ^ (r.extra_before ? 0 : 1);
    const std::uint32_t m = chord_count(len, parity_[c.idx()] ^ label_at);
    const Corner cu = r.corner;
    double cost = opt_.weights.angle * angle_term(cv, cu) +
                  opt_.weights.length * length_term(len, a_) +
                  opt_.weights.factor * factor_term(len, a_, m) + kSteinerPenalty +
                  (grid_ ? kOffAxisPenalty : 0.0);
    if (!(cost < best.cost)) return true;
    cost += opt_.weights.balance *
            balance(f, side_area2(c, e, &r.at), side_area2(d_.next(e), c, &r.at));
    if (!(cost < best.cost)) return true;
    if (!edges_.segment_clear(cv.at, r.at, d_.origin(c), NodeId{}, edge_of(e))) return false;
    if (geometry::segments_intersect(cv.at, r.at, r.far_a, r.far_b)) return false;
    if (!pieces_valid(cv, cu, d_.origin(c), NodeId{}, m, true, &r, edge_of(e))) return false;
    if (!conditioned(cv, cu, d_.origin(c), NodeId{}, edge_of(e))) return false;
    best = Candidate{cost, e, true, s, m};
    return true;
  }

  /// Splits the hit sub-edge into three pieces; returns the corner at the Steiner target.
  HalfedgeId split_for_ray(const Candidate& cand) {
    const HalfedgeId e = cand.target;
    const RaySplit r = ray_split(e, cand.s);
    const std::uint8_t L = parity_[e.idx()], T = parity_[d_.twin(e).idx()];
    HalfedgeId pieces[3];
    HalfedgeId corner;
    const HalfedgeId h1 = d_.split_edge(e, r.at);  // e: A -> at, h1: at -> B
    if (r.extra_before) {
      const HalfedgeId h2 = d_.split_edge(e, r.extra);  // e: A -> extra, h2: extra -> at
      pieces[0] = e, pieces[1] = h2, pieces[2] = h1, corner = h1;
    } else {
      const HalfedgeId h2 = d_.split_edge(h1, r.extra);  // h1: at -> extra, h2: extra -> B
      pieces[0] = e, pieces[1] = h1, pieces[2] = h2, corner = h1;
    }
    grow();
    for (int i = 0; i < 3; ++i) {
      const std::uint8_t odd = i == 1 ? 1 : 0;
      parity_[pieces[i].idx()] = L ^ odd;
      parity_[d_.twin(pieces[i]).idx()] = T ^ odd;
      if (i > 0) {
        edges_.insert(edge_of(pieces[i]));
        nodes_.insert(d_.origin(pieces[i]), d_.point(d_.origin(pieces[i])));
      }
    }
    return corner;
  }

  /// Adds the chord c -> g with m pieces; the smaller side becomes the new face, so the
  /// relabelling inside split_face and the area update cost O(smaller side).
  void commit_chord(HalfedgeId c, HalfedgeId g, std::uint32_t m, std::vector<Point2> graded = {}) {
    if (!graded.empty()) m = std::uint32_t(graded.size() + 1);
    const FaceId f = d_.face_of(c);
    bool side2_smaller = false;  // side 1 = c … prev(g), side 2 = g … prev(c)
    for (HalfedgeId x = c, y = g;;) {
      x = d_.next(x);
      if (x == g) break;
      y = d_.next(y);
      if (y == c) {
        side2_smaller = true;
        break;
      }
    }
    const HalfedgeId ei = side2_smaller ? c : g, ej = side2_smaller ? g : c;
    const std::uint8_t Li = parity_[ei.idx()], Lj = parity_[ej.idx()];
    const Point2 pi = d_.point(d_.origin(ei)), pj = d_.point(d_.origin(ej));
    if (!graded.empty() && ei != c) std::reverse(graded.begin(), graded.end());
    const FaceId nf = !graded.empty() ? add_chord_through(d_, f, ei, ej, graded)
                      : grid_ && axis_parallel(pi, pj) && grid_count(pi, pj) == m
                          ? add_chord_through(d_, f, ei, ej, grid_nodes(pi, pj))
                          : add_chord(d_, f, ei, ej, m);
    grow();
    // Pieces origin(ei) -> origin(ej) end at prev(ej); label piece k from oi as Li + k, its
    // twin (piece m-1-k from oj) as Lj + m-1-k: this keeps both cycles alternating.
    HalfedgeId first = d_.prev(ej);
    for (std::uint32_t k = 1; k < m; ++k) first = d_.prev(first);
    HalfedgeId h = first;
    for (std::uint32_t k = 0; k < m; ++k, h = d_.next(h)) {
      parity_[h.idx()] = std::uint8_t((Li + k) & 1u);
      parity_[d_.twin(h).idx()] = std::uint8_t((Lj + (m - 1 - k)) & 1u);
    }
    index_chord(first, m);
    continue_line(c, first, m);
    area_[nf.idx()] = face_area(d_, nf);
    area_[f.idx()] -= area_[nf.idx()];
  }

  /// A chord that runs exactly along the extension of an edge at its reflex start c leaves
  /// an exactly flat corner there; it gets that edge's line id, so the corner stays flat by
  /// construction when a later Steiner node (placed in doubles) lands on a neighbouring edge.
  void continue_line(HalfedgeId c, HalfedgeId first, std::uint32_t m) {
    const NodeId v = d_.origin(c);
    const Point2 at = d_.point(v);
    HalfedgeId h = first;  // pieces run from origin(first) to the chord's far end
    std::vector<HalfedgeId> pieces;
    for (std::uint32_t k = 0; k < m; ++k, h = d_.next(h)) pieces.push_back(h);
    const Point2 far = d_.point(d_.origin(pieces.front())) == at
                           ? d_.point(d_.target(pieces.back()))
                           : d_.point(d_.origin(pieces.front()));
    std::uint32_t id = kNoTag;
    d_.for_each_outgoing(v, [&](HalfedgeId g) {
      const Point2 other = d_.point(d_.target(g));
      const bool behind = (other.x - at.x) * (far.x - at.x) + (other.y - at.y) * (far.y - at.y) < 0;
      if (id == kNoTag && line_[g] != kNoTag && behind &&
          geometry::orientation(other, at, far) == 0)
        id = line_[g];
    });
    if (id == kNoTag) return;
    for (HalfedgeId p : pieces) line_[p] = line_[d_.twin(p)] = id;
  }

  Dcel& d_;
  MeshOptions opt_;
  double a_;
  Attribute<HalfedgeId, std::uint32_t> line_;
  EdgeIndex edges_;
  NodeIndex nodes_;
  double diag_ = 0.0;
  double clearance_ = 0.0;            ///< strict mode: least distance of a chord from other edges
  bool strict_ = true;                ///< only well-conditioned chords (chord.hpp)
  bool grid_ = false;                 ///< boundary on stations (plan_boundary): see detect_grid
  std::vector<double> gx_, gy_;       ///< grid mode: the stations (sorted node coordinates)
  std::vector<std::uint8_t> parity_;  ///< per half-edge: position along its face cycle mod 2
  std::vector<std::uint32_t> cycle_;  ///< hole phase: 0 joined, i + 1 pending hole i
  std::vector<double> area_;          ///< per face: signed area (scores only)
};

}  // namespace

bool is_reflex_corner(Dcel& dcel, HalfedgeId h) {
  auto line = dcel.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  const std::uint32_t l = line[h];
  if (l != kNoTag && l == line[dcel.prev(h)]) return false;
  return corner_is_reflex(corner_of(dcel, h));
}

void decompose_convex(Dcel& dcel, const MeshOptions& options) { Decomposer(dcel, options).run(); }

}  // namespace quadra::mesh
