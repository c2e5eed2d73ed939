// Edge rotations of an all-quad mesh (docs/algorithms-fill.md, "Edge rotations").
//
// Two quads sharing an edge u-v form a hexagon v, a, b, u, c, d (counter-clockwise); the edge
// is one of its three long diagonals, and either of the other two (a-c or b-d) cuts it into two
// quads as well. Rotating moves one quad from each of u and v to each of the new diagonal's ends.
// Where the fill left a fan (a node with many quads, each thin, next to a densely subdivided
// side), rotations spread its quads over the neighbours, which smoothing then opens up.
#include "mesh/edge_rotation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geometry/predicates.hpp"
#include "mesh/fill_plan.hpp"
#include "mesh/splitting_cost.hpp"

namespace quadra::mesh {
namespace {

/// A node whose ideal count is unknown (it touches the boundary more than once, or has no quad):
/// its edges are not rotated.
constexpr int kFrozen = -1;

/// Quads at each node, their ideal number (kFrozen: leave the node alone) and whether the node
/// is on the boundary.
struct Valences {
  std::vector<int> quads, ideal;
  std::vector<std::uint8_t> boundary;
};

/// One pass over the half-edges: a quad has one half-edge leaving each of its corners; a
/// boundary node has one domain-side boundary half-edge leaving it and one entering it (more
/// where the boundary touches itself there: frozen), whose far ends give its interior angle.
Valences valences(const Dcel& d) {
  const std::uint32_t cap = d.node_capacity();
  Valences v{std::vector<int>(cap, 0), std::vector<int>(cap, 4), std::vector<std::uint8_t>(cap, 0)};
  std::vector<NodeId> next(cap), prev(cap);
  std::vector<std::uint8_t> outs(cap, 0), ins(cap, 0);
  for (std::uint32_t k = 0; k < d.halfedge_capacity(); ++k) {
    const HalfedgeId h{k};
    if (d.is_removed(h) || d.face_of(h) == kOuter) continue;
    const std::uint32_t o = d.origin(h).idx();
    ++v.quads[o];
    if (d.face_of(d.twin(h)) != kOuter) continue;
    // A domain-side boundary half-edge o -> t.
    const std::uint32_t t = d.target(h).idx();
    next[o] = d.target(h), prev[t] = d.origin(h);
    outs[o] = std::uint8_t(std::min(2, outs[o] + 1));
    ins[t] = std::uint8_t(std::min(2, ins[t] + 1));
    v.boundary[o] = v.boundary[t] = 1;
  }
  for (std::uint32_t k = 0; k < cap; ++k) {
    if (v.quads[k] == 0) v.ideal[k] = kFrozen;  // isolated or removed
    if (!v.boundary[k] || v.ideal[k] == kFrozen) continue;
    if (outs[k] != 1 || ins[k] != 1) {
      v.ideal[k] = kFrozen;
      continue;
    }
    const double deg = corner_angle_deg({d.point(prev[k]), d.point(NodeId{k}), d.point(next[k])});
    v.ideal[k] = std::max(1, int(std::lround(deg / 90.0)));
  }
  return v;
}

/// Whether the quad (p0, p1, p2, p3) turns strictly left at every corner (exact).
bool strictly_convex(const std::array<Point2, 4>& q) {
  for (int k = 0; k < 4; ++k)
    if (geometry::orientation(q[(k + 3) % 4], q[k], q[(k + 1) % 4]) <= 0) return false;
  return true;
}

double sj(const std::array<Point2, 4>& q) { return scaled_jacobian(q[0], q[1], q[2], q[3]); }

/// Whether h's face is a quad.
bool is_quad(const Dcel& d, HalfedgeId h) { return d.next(d.next(d.next(d.next(h)))) == h; }

class Rotator {
 public:
  explicit Rotator(Dcel& d) : d_(d), val_(valences(d)) {}

  RotationStats run() {
    RotationStats stats;
    stats.cost_before = stats.cost_after = total_cost();
    if (stats.cost_before == 0) return stats;   // every node has its ideal count (a grid)
    queued_.assign(d_.halfedge_capacity(), 0);  // rotate_edge adds no half-edge
    // A rotation lowers the cost only if one of the six nodes of its hexagon is off its ideal
    // count (each term of the change is then negative): only the edges of quads with such a
    // corner are queued, face by face (at 1e6 quads, reading every edge's hexagon cost more
    // than all the rotations).
    for (std::uint32_t k = 0; k < d_.face_capacity(); ++k) {
      const FaceId f{k};
      if (f == kOuter || d_.is_removed(f)) continue;
      bool off = false;
      d_.traverse_face(f, [&](HalfedgeId h) { off = off || irregular(d_.origin(h)); });
      if (off) d_.traverse_face(f, [&](HalfedgeId h) { push(h); });
    }
    for (std::size_t i = 0; i < queue_.size(); ++i) {
      const HalfedgeId h = queue_[i];
      queued_[h.idx()] = 0;
      if (try_rotate(h)) ++stats.rotations;
    }
    stats.cost_after = total_cost();
    return stats;
  }

 private:
  [[nodiscard]] long long total_cost() const {
    long long c = 0;
    for (std::size_t k = 0; k < val_.quads.size(); ++k)
      if (val_.ideal[k] != kFrozen) c += square(val_.quads[k] - val_.ideal[k]);
    return c;
  }
  static long long square(int x) { return (long long)x * x; }

  /// The cost change of node n gaining delta quads.
  [[nodiscard]] long long change(NodeId n, int delta) const {
    const int q = val_.quads[n.idx()], i = val_.ideal[n.idx()];
    return square(q + delta - i) - square(q - i);
  }

  [[nodiscard]] bool frozen(NodeId n) const { return val_.ideal[n.idx()] == kFrozen; }
  [[nodiscard]] bool interior(NodeId n) const { return val_.boundary[n.idx()] == 0; }
  /// Whether n has other than its ideal number of quads (frozen nodes: no).
  [[nodiscard]] bool irregular(NodeId n) const {
    return !frozen(n) && val_.quads[n.idx()] != val_.ideal[n.idx()];
  }

  void push(HalfedgeId h) {
    if (d_.is_removed(h) || d_.is_boundary(h)) return;
    const HalfedgeId t = d_.twin(h);
    const HalfedgeId key = h.idx() < t.idx() ? h : t;  // one entry per edge
    if (queued_[key.idx()]) return;
    queued_[key.idx()] = 1;
    queue_.push_back(key);
  }

  void push_around(NodeId n) {
    d_.for_each_outgoing(n, [&](HalfedgeId h) { push(h); });
  }

  /// Rotates h's edge if that lowers the cost and keeps both quads strictly convex and no worse.
  bool try_rotate(HalfedgeId h) {
    if (d_.is_removed(h) || d_.is_boundary(h)) return false;
    const HalfedgeId t = d_.twin(h);
    if (!is_quad(d_, h) || !is_quad(d_, t)) return false;
    const HalfedgeId h1 = d_.next(h), h2 = d_.next(h1), h3 = d_.next(h2);
    const HalfedgeId t1 = d_.next(t), t2 = d_.next(t1), t3 = d_.next(t2);
    const NodeId u = d_.origin(h), v = d_.origin(h1), a = d_.origin(h2), b = d_.origin(h3);
    const NodeId c = d_.origin(t2), dd = d_.origin(t3);
    for (NodeId n : {u, v, a, b, c, dd})
      if (frozen(n)) return false;
    // Most edges gain nothing either way: decided on the counts alone.
    const long long lose = change(u, -1) + change(v, -1);
    if (lose + std::min(change(a, +1) + change(c, +1), change(b, +1) + change(dd, +1)) >= 0)
      return false;
    // Interior nodes keep three quads at least, boundary ones one.
    if (val_.quads[u.idx()] - 1 < (interior(u) ? 3 : 1)) return false;
    if (val_.quads[v.idx()] - 1 < (interior(v) ? 3 : 1)) return false;
    const Point2 pu = d_.point(u), pv = d_.point(v), pa = d_.point(a), pb = d_.point(b);
    const Point2 pc = d_.point(c), pd = d_.point(dd);
    const double old_min = std::min(sj({pu, pv, pa, pb}), sj({pv, pu, pc, pd}));
    struct Option {
      NodeId x, y;
      HalfedgeId ex, ey;
      std::array<Point2, 4> q1, q2;
    };
    const std::array<Option, 2> options{Option{a, c, h2, t2, {pa, pb, pu, pc}, {pc, pd, pv, pa}},
                                        Option{b, dd, h3, t3, {pb, pu, pc, pd}, {pd, pv, pa, pb}}};
    int best = -1;
    long long best_gain = 0;
    for (int k = 0; k < 2; ++k) {
      const Option& o = options[k];
      if (o.x == o.y || d_.find_halfedge(o.x, o.y).valid()) continue;
      const long long delta = lose + change(o.x, +1) + change(o.y, +1);
      if (delta >= best_gain) continue;
      if (!strictly_convex(o.q1) || !strictly_convex(o.q2)) continue;
      if (std::min(sj(o.q1), sj(o.q2)) < old_min) continue;
      best = k, best_gain = delta;
    }
    if (best < 0) return false;
    const Option& o = options[best];
    d_.rotate_edge(h, o.ex, o.ey);  // in place: the DCEL, reserved to its size, does not grow
    --val_.quads[u.idx()], --val_.quads[v.idx()];
    ++val_.quads[o.x.idx()], ++val_.quads[o.y.idx()];
    for (NodeId n : {u, v, o.x, o.y}) push_around(n);
    return true;
  }

  Dcel& d_;
  Valences val_;
  std::vector<HalfedgeId> queue_;
  std::vector<std::uint8_t> queued_;
};

}  // namespace

RotationStats rotate_edges(Dcel& dcel) { return Rotator(dcel).run(); }

}  // namespace quadra::mesh
