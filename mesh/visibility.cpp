// Exact wedge / visibility tests and the rtrees behind the candidate search.
#include "mesh/visibility.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>
#include <iterator>
#include <limits>
#include <utility>

#include "geometry/predicates.hpp"

namespace quadra::mesh {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using geometry::orientation;

/// Box of two points; coordinate comparisons only, so it contains the segment exactly.
BBox box_of(Point2 p, Point2 q) {
  return BBox(BPoint(std::min(p.x, q.x), std::min(p.y, q.y)),
              BPoint(std::max(p.x, q.x), std::max(p.y, q.y)));
}

/// The corner's turn is exactly flat and continuing (180°).
bool is_flat(const Corner& c) {
  return orientation(c.prev, c.at, c.next) == 0 &&
         geometry::collinear_are_ordered_along_line(c.prev, c.at, c.next);
}

}  // namespace

bool corner_is_reflex(const Corner& c) {
  const int o = orientation(c.prev, c.at, c.next);
  return o < 0 || (o == 0 && !geometry::collinear_are_ordered_along_line(c.prev, c.at, c.next));
}

bool splits_below_180(const Corner& c, Point2 q) {
  // Left of at -> next (piece from next < 180°) and right of at -> prev (piece to prev < 180°).
  return orientation(c.at, c.next, q) > 0 && orientation(c.at, c.prev, q) < 0;
}

bool splits_at_most_180(const Corner& c, Point2 q) {
  const int o_next = orientation(c.at, c.next, q), o_prev = orientation(c.at, c.prev, q);
  if (o_next < 0 || o_prev > 0) return false;
  // On an edge's line: only its extension behind c.at (opposite side of the edge) will do.
  auto behind = [&](Point2 e) {
    return (e.x - c.at.x) * (q.x - c.at.x) + (e.y - c.at.y) * (q.y - c.at.y) < 0.0;
  };
  if (o_next == 0 && !behind(c.next)) return false;
  if (o_prev == 0 && !behind(c.prev)) return false;
  return true;
}

bool in_open_wedge(const Corner& c, Point2 q) {
  if (!corner_is_reflex(c) || is_flat(c)) return splits_below_180(c, q);
  // Reflex: inside unless in the closed convex complement sector.
  return orientation(c.at, c.next, q) > 0 || orientation(c.at, c.prev, q) < 0;
}

// ---- EdgeIndex ------------------------------------------------------------------------------

/// Mean edge lengths per piece of a long diagonal segment's query (EdgeIndex::Impl::piece).
constexpr double kPieceEdges = 16.0;

/// Calls f(box) for boxes whose union holds every point within grow of the segment [p, q],
/// until f returns true (then returns true). One box, the segment's grown by `grow`, unless the
/// segment runs diagonally over more than `piece` in both directions: then the boxes of up to
/// 64 equal pieces (a power of two of them, so the cuts k / K are exact), each grown by grow and
/// by 16 ulps of the coordinates (more than the rounding of a cut point), because a square as
/// wide as a long diagonal chord holds every edge of a dense boundary crossing it.
template <class F>
bool any_cover_box(Point2 p, Point2 q, double grow, double piece, const F& f) {
  const double dx = q.x - p.x, dy = q.y - p.y;
  const double across = std::min(std::abs(dx), std::abs(dy));
  int pieces = 1;
  while (pieces < 64 && across > 2.0 * piece * pieces) pieces *= 2;
  if (pieces == 1) {
    return f(BBox(BPoint(std::min(p.x, q.x) - grow, std::min(p.y, q.y) - grow),
                  BPoint(std::max(p.x, q.x) + grow, std::max(p.y, q.y) + grow)));
  }
  const double scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(q.x), std::abs(q.y)});
  const double pad = grow + 16.0 * std::numeric_limits<double>::epsilon() * scale;
  Point2 from = p;
  for (int k = 1; k <= pieces; ++k) {
    const double t = double(k) / double(pieces);
    const Point2 to = k == pieces ? q : Point2{p.x + t * dx, p.y + t * dy};
    if (f(BBox(BPoint(std::min(from.x, to.x) - pad, std::min(from.y, to.y) - pad),
               BPoint(std::max(from.x, to.x) + pad, std::max(from.y, to.y) + pad))))
      return true;
    from = to;
  }
  return false;
}

struct EdgeIndex::Impl {
  const Dcel* dcel;
  bgi::rtree<std::pair<BBox, std::uint32_t>, bgi::quadratic<16>> tree;
  double piece = INFINITY;  ///< longest side of a segment's query box: 16 mean edge lengths

  [[nodiscard]] std::pair<HalfedgeId, HalfedgeId> halves(std::uint32_t e) const {
    return {HalfedgeId{2 * e}, HalfedgeId{2 * e + 1}};
  }
  [[nodiscard]] BBox box(std::uint32_t e) const {
    const auto [h, t] = halves(e);
    return box_of(dcel->point(dcel->origin(h)), dcel->point(dcel->origin(t)));
  }
  /// Whether test(a, b) holds for an indexed edge a–b within grow of the segment [p, q] (its box
  /// meets any_cover_box's boxes), other than skip_edge and the edges at node np or nq.
  template <class Test>
  [[nodiscard]] bool any_edge(Point2 p, Point2 q, NodeId np, NodeId nq, std::uint32_t skip_edge,
                              double grow, const Test& test) const {
    return any_cover_box(p, q, grow, piece, [&](const BBox& query) {
      for (auto it = tree.qbegin(bgi::intersects(query)); it != tree.qend(); ++it) {
        const std::uint32_t e = it->second;
        if (e == skip_edge) continue;
        const auto [h, t] = halves(e);
        const NodeId a = dcel->origin(h), b = dcel->origin(t);
        if (a == np || b == np || a == nq || b == nq) continue;
        if (test(dcel->point(a), dcel->point(b))) return true;
      }
      return false;
    });
  }
};

EdgeIndex::EdgeIndex(const Dcel& dcel) : impl_(std::make_unique<Impl>()) {
  impl_->dcel = &dcel;
  std::vector<std::pair<BBox, std::uint32_t>> values;
  for (std::uint32_t e = 0; 2 * e < dcel.halfedge_capacity(); ++e)
    if (!dcel.is_removed(HalfedgeId{2 * e})) values.emplace_back(impl_->box(e), e);
  double total = 0.0;
  for (const auto& [box, e] : values)
    total += std::hypot(box.max_corner().get<0>() - box.min_corner().get<0>(),
                        box.max_corner().get<1>() - box.min_corner().get<1>());
  if (!values.empty() && total > 0.0) impl_->piece = kPieceEdges * total / double(values.size());
  impl_->tree = decltype(impl_->tree)(values.begin(), values.end());  // bulk load (packing)
}

EdgeIndex::~EdgeIndex() = default;

void EdgeIndex::insert(std::uint32_t edge) { impl_->tree.insert({impl_->box(edge), edge}); }

bool EdgeIndex::segment_clear(Point2 p, Point2 q, NodeId np, NodeId nq,
                              std::uint32_t skip_edge) const {
  // Edges at the chord's own end nodes meet it there only: the callers' strict wedge tests
  // already exclude a collinear overlap.
  return !impl_->any_edge(p, q, np, nq, skip_edge, 0.0, [&](Point2 a, Point2 b) {
    return geometry::segments_intersect(p, q, a, b);
  });
}

namespace {

/// Whether the distance from point p to the segment [a, b] (floating point: the hypot of the
/// offset to the nearest point) is under clearance. The sum of the squares decides where it is
/// clearly above or below clearance², far beyond both computations' rounding; only near the bar
/// is hypot (several times slower; 15% of meshing a 2e5-vertex blob) asked, so the answer is
/// hypot's. clearance2 = clearance², or 0 where that is not a normal double.
bool point_segment_within(Point2 p, Point2 a, Point2 b, double clearance, double clearance2) {
  const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
  double t = len2 > 0.0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = p.x - (a.x + t * ex), dy = p.y - (a.y + t * ey);
  if (clearance2 > 0.0) {
    constexpr double kMargin = 1e-9;  // relative; the rounding of either side is ~1e-16
    const double d2 = dx * dx + dy * dy;
    if (d2 < 1e290) {
      if (d2 < clearance2 * (1.0 - kMargin)) return true;
      if (d2 > clearance2 * (1.0 + kMargin)) return false;
    }
  }
  return std::hypot(dx, dy) < clearance;
}

/// Whether two segments that do not cross (floating point) come closer than clearance: the
/// nearest pair always has an endpoint of one of them.
bool segments_within(Point2 p, Point2 q, Point2 a, Point2 b, double clearance) {
  const double c2 = clearance * clearance;
  const double clearance2 = c2 > 1e-290 && c2 < 1e290 ? c2 : 0.0;
  return point_segment_within(a, p, q, clearance, clearance2) ||
         point_segment_within(b, p, q, clearance, clearance2) ||
         point_segment_within(p, a, b, clearance, clearance2) ||
         point_segment_within(q, a, b, clearance, clearance2);
}

}  // namespace

bool EdgeIndex::segment_has_clearance(Point2 p, Point2 q, NodeId np, NodeId nq, double clearance,
                                      std::uint32_t skip_edge) const {
  return !impl_->any_edge(p, q, np, nq, skip_edge, clearance, [&](Point2 a, Point2 b) {
    return segments_within(p, q, a, b, clearance);
  });
}

std::optional<RayHit> EdgeIndex::cast_ray(Point2 o, Point2 dir, NodeId origin_node,
                                          double max_t) const {
  const Dcel& d = *impl_->dcel;
  const double norm = std::hypot(dir.x, dir.y);
  if (!(norm > 0.0)) return std::nullopt;
  const Point2 u{dir.x / norm, dir.y / norm};
  std::optional<RayHit> best;
  // The ray is searched piece by piece, each piece's box queried in turn, the pieces doubling in
  // length up to kMaxPieces-th of max_t: a near hit costs a small query, and a long diagonal ray
  // is covered by thin boxes instead of one box as wide as it is long (which holds every edge of
  // a densely sampled boundary in that square). The first piece with a hit holds the nearest
  // hit: it is the least (t, edge) of all, whatever the pieces.
  constexpr double kMaxPieces = 64.0;
  const double cap = max_t / kMaxPieces;
  double from = 0.0;
  for (double length = max_t / 1024.0;; length = std::min(2.0 * length, cap)) {
    const double reach = std::min(from + length, max_t);
    const Point2 start{o.x + from * u.x, o.y + from * u.y};
    const Point2 end{o.x + reach * u.x, o.y + reach * u.y};
    from = reach;
    for (auto it = impl_->tree.qbegin(bgi::intersects(box_of(start, end)));
         it != impl_->tree.qend(); ++it) {
      const auto [h, t] = impl_->halves(it->second);
      if (d.origin(h) == origin_node || d.origin(t) == origin_node) continue;
      const Point2 a = d.point(d.origin(h)), b = d.point(d.origin(t));
      const double ex = b.x - a.x, ey = b.y - a.y;
      const double den = u.x * ey - u.y * ex;
      if (den == 0.0) continue;  // parallel: no single hit point
      const double wx = a.x - o.x, wy = a.y - o.y;
      const double tr = (wx * ey - wy * ex) / den;
      const double se = (wx * u.y - wy * u.x) / den;
      if (tr <= 0.0 || se < 0.0 || se > 1.0 || tr > reach) continue;
      if (!best || tr < best->t_ray || (tr == best->t_ray && it->second < edge_of(best->halfedge)))
        best = RayHit{h, tr, se};
    }
    if (best || reach >= max_t) return best;
  }
}

// ---- NodeIndex ------------------------------------------------------------------------------

struct NodeIndex::Impl {
  bgi::rtree<std::pair<BPoint, std::uint32_t>, bgi::quadratic<16>> tree;
};

NodeIndex::NodeIndex(const Dcel& dcel) : impl_(std::make_unique<Impl>()) {
  std::vector<std::pair<BPoint, std::uint32_t>> values;
  for (std::uint32_t v = 0; v < dcel.node_capacity(); ++v) {
    const NodeId n{v};
    if (dcel.is_removed(n)) continue;
    values.emplace_back(BPoint(dcel.point(n).x, dcel.point(n).y), v);
  }
  impl_->tree = decltype(impl_->tree)(values.begin(), values.end());
}

NodeIndex::NodeIndex() : impl_(std::make_unique<Impl>()) {}

NodeIndex::~NodeIndex() = default;

void NodeIndex::insert(NodeId n, Point2 p) { impl_->tree.insert({BPoint(p.x, p.y), n.idx()}); }

std::vector<NodeId> NodeIndex::nearest(Point2 p, std::uint32_t k) const {
  std::vector<std::pair<BPoint, std::uint32_t>> found;
  impl_->tree.query(bgi::nearest(BPoint(p.x, p.y), k), std::back_inserter(found));
  std::vector<NodeId> ids;
  ids.reserve(found.size());
  for (const auto& v : found) ids.emplace_back(v.second);
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::uint32_t NodeIndex::size() const { return std::uint32_t(impl_->tree.size()); }

}  // namespace quadra::mesh
