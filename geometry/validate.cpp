// validate(): exact-predicate checks and repairs of a RawPolygon (see validate.hpp for the rules).
#include "geometry/validate.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <optional>
#include <utility>

#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "geometry/input_error.hpp"
#include "geometry/polygon_measures.hpp"
#include "geometry/predicates.hpp"

namespace quadra::geometry {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using BValue = std::pair<BBox, std::uint32_t>;
using RTree = bgi::rtree<BValue, bgi::rstar<16>>;

std::string fmt(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string fmt(const Point2& p) {
  std::string s = "(";
  s += fmt(p.x);
  s += ", ";
  s += fmt(p.y);
  s += ")";
  return s;
}

bool lex_less(const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

/// A ring after dropping duplicates: kept points and their file indices.
struct KeptRing {
  std::vector<Point2> points;         // kept vertices in file order
  std::vector<std::uint32_t> vertex;  // file index of each kept vertex
  std::vector<std::uint32_t> edge;    // file edge from kept i to kept i+1
  std::size_t file_size = 0;          // vertex count in the file
};

/// Everything the checks need to phrase messages in the file's numbering.
class Context {
 public:
  explicit Context(const RawPolygon& raw)
      : raw_(raw), source_(raw.source.empty() ? std::string("<inline>") : raw.source) {}

  /// Line of file vertex i of ring r, 0 if unknown.
  std::uint32_t line(std::size_t r, std::size_t i) const {
    const auto& lines = raw_.rings[r].lines;
    return i < lines.size() ? lines[i] : 0;
  }
  /// "FILE: " or "FILE:LINE: " for a message about file vertex i of ring r.
  std::string at(std::size_t r, std::size_t i) const {
    const std::uint32_t l = line(r, i);
    std::string s = source_;
    if (l) {
      s += ':';
      s += std::to_string(l);
    }
    return s + ": ";
  }
  std::string at() const { return source_ + ": "; }
  /// "edge j (lines A-B)" for file edge j of ring r.
  std::string edge(std::size_t r, std::size_t j) const {
    const std::size_t m = raw_.rings[r].points.size();
    const std::uint32_t a = line(r, j), b = line(r, (j + 1) % m);
    std::string s = "edge " + std::to_string(j);
    if (a && b) s += " (lines " + std::to_string(a) + "-" + std::to_string(b) + ")";
    return s;
  }
  [[noreturn]] void fail(const std::string& message) const { throw InputError(message); }

 private:
  const RawPolygon& raw_;
  std::string source_;
};

/// Drops consecutive duplicates and closing repeats of ring r; records the repairs.
KeptRing drop_duplicates(const RawRing& ring, std::size_t r, std::vector<std::string>& repairs) {
  KeptRing kept;
  const auto& p = ring.points;
  const std::size_t m = p.size();
  kept.file_size = m;
  std::vector<std::uint32_t> run_start;  // first file index of each kept vertex's run
  for (std::size_t i = 0; i < m; ++i) {
    if (i == 0 || !(p[i] == p[i - 1])) {
      kept.points.push_back(p[i]);
      kept.vertex.push_back(static_cast<std::uint32_t>(i));
      run_start.push_back(static_cast<std::uint32_t>(i));
    } else {
      repairs.push_back(ring_label(r) + ": dropped duplicate vertex " + std::to_string(i) +
                        " (equal to vertex " + std::to_string(kept.vertex.back()) + ")");
    }
  }
  // A last run equal to vertex 0 is the closing repeat: vertex 0 is kept, the run dropped.
  if (kept.points.size() > 1 && kept.points.back() == p[0]) {
    const std::uint32_t t = kept.vertex.back();
    // Its duplicate-repair lines (if any) are rephrased as closing repeats.
    std::size_t duplicates = m - 1 - t;
    repairs.resize(repairs.size() - duplicates);
    for (std::size_t i = t; i < m; ++i) {
      repairs.push_back(ring_label(r) + ": dropped closing vertex " + std::to_string(i) +
                        " (equal to vertex 0)");
    }
    kept.points.pop_back();
    kept.vertex.pop_back();
    run_start.pop_back();
    run_start[0] = t;
  }
  const std::size_t n = kept.points.size();
  kept.edge.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t next_start = run_start[(k + 1) % n];
    kept.edge[k] = static_cast<std::uint32_t>((next_start + m - 1) % m);
  }
  return kept;
}

BBox box_of(const Point2& a, const Point2& b) {
  return BBox(BPoint(std::min(a.x, b.x), std::min(a.y, b.y)),
              BPoint(std::max(a.x, b.x), std::max(a.y, b.y)));
}

/// All edges of all rings in one R-tree; global edge ids in ring order.
class EdgeIndex {
 public:
  explicit EdgeIndex(const std::vector<KeptRing>& rings) : rings_(rings) {
    std::vector<BValue> values;
    for (std::uint32_t r = 0; r < rings.size(); ++r) {
      const std::size_t n = rings[r].points.size();
      for (std::uint32_t k = 0; k < n; ++k) {
        ring_.push_back(r);
        local_.push_back(k);
        values.emplace_back(box_of(a(ring_.size() - 1), b(ring_.size() - 1)),
                            static_cast<std::uint32_t>(ring_.size() - 1));
      }
    }
    tree_ = RTree(values.begin(), values.end());  // bulk loading (packing)
  }
  std::size_t size() const { return ring_.size(); }
  std::uint32_t ring(std::size_t g) const { return ring_[g]; }
  std::uint32_t local(std::size_t g) const { return local_[g]; }
  const Point2& a(std::size_t g) const { return rings_[ring_[g]].points[local_[g]]; }
  const Point2& b(std::size_t g) const {
    const auto& pts = rings_[ring_[g]].points;
    return pts[(local_[g] + 1) % pts.size()];
  }
  /// True if edges g and h of the same ring share a vertex.
  bool adjacent(std::size_t g, std::size_t h) const {
    if (ring_[g] != ring_[h]) return false;
    const std::size_t n = rings_[ring_[g]].points.size();
    const std::size_t d = local_[g] > local_[h] ? local_[g] - local_[h] : local_[h] - local_[g];
    return d == 1 || d == n - 1;
  }
  /// Edges whose bounding box meets the closed box.
  std::vector<std::uint32_t> query(const BBox& box) const {
    std::vector<BValue> hits;
    tree_.query(bgi::intersects(box), std::back_inserter(hits));
    std::vector<std::uint32_t> ids;
    ids.reserve(hits.size());
    for (const auto& v : hits) ids.push_back(v.second);
    std::sort(ids.begin(), ids.end());
    return ids;
  }
  /// Parity (inside = true) of point p with respect to every ring, by a ray to +x through the
  /// tree (even-odd rule, exact orientations). p must lie on no ring's boundary.
  std::vector<bool> rings_containing(const Point2& p) const {
    std::vector<bool> inside(rings_.size(), false);
    const double inf = std::numeric_limits<double>::max();
    for (std::uint32_t g : query(BBox(BPoint(p.x, p.y), BPoint(inf, p.y)))) {
      const Point2& s = a(g);
      const Point2& t = b(g);
      const bool s_above = s.y > p.y, t_above = t.y > p.y;
      if (s_above == t_above) continue;
      const int o = orientation(s, t, p);
      if (t_above ? o > 0 : o < 0) inside[ring_[g]] = !inside[ring_[g]];
    }
    return inside;
  }

 private:
  const std::vector<KeptRing>& rings_;
  std::vector<std::uint32_t> ring_, local_;
  RTree tree_;
};

/// Checks local to one ring (after duplicates were dropped): count, collinearity, spikes.
void check_ring_shape(const Context& ctx, const KeptRing& ring, std::size_t r) {
  const auto& q = ring.points;
  const std::size_t n = q.size();
  std::vector<Point2> sorted = q;
  std::sort(sorted.begin(), sorted.end(), lex_less);
  const std::size_t distinct =
      static_cast<std::size_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
  if (distinct < 3) {
    ctx.fail(ctx.at(r, 0) + ring_label(r) + " has fewer than 3 distinct vertices (" +
             std::to_string(distinct) + ")");
  }
  bool all_collinear = true;
  for (std::size_t j = 2; j < n && all_collinear; ++j) {
    all_collinear = orientation(q[0], q[1], q[j]) == 0;
  }
  if (all_collinear) {
    ctx.fail(ctx.at() + "zero area: all " + std::to_string(n) + " vertices of " + ring_label(r) +
             " are collinear");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& u = q[(i + n - 1) % n];
    const Point2& v = q[i];
    const Point2& w = q[(i + 1) % n];
    if (orientation(u, v, w) == 0 && !collinear_are_ordered_along_line(u, v, w)) {
      const std::uint32_t fv = ring.vertex[i];
      ctx.fail(ctx.at(r, fv) + "spike: " + ring_label(r) + " vertex " + std::to_string(fv) +
               " at " + fmt(v) + ": the boundary folds back on itself (" +
               ctx.edge(r, ring.edge[(i + n - 1) % n]) + " and " + ctx.edge(r, ring.edge[i]) +
               " overlap)");
    }
  }
}

/// Kind word for a contact between rings r1 <= r2.
std::string contact_kind(std::size_t r1, std::size_t r2, bool crossing) {
  if (r1 == r2) return crossing ? "self-intersection" : "self-touching";
  if (r1 == 0) return crossing ? "hole crosses the outer ring" : "hole touches the outer ring";
  return crossing ? "holes cross" : "holes touch";
}

/// Rejects vertices that occur twice (in one ring or in two rings).
void check_repeated_vertices(const Context& ctx, const std::vector<KeptRing>& rings) {
  struct Item {
    Point2 p;
    std::uint32_t r, k;
  };
  std::vector<Item> items;
  for (std::uint32_t r = 0; r < rings.size(); ++r) {
    for (std::uint32_t k = 0; k < rings[r].points.size(); ++k)
      items.push_back({rings[r].points[k], r, k});
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    if (a.p.x != b.p.x) return a.p.x < b.p.x;
    if (a.p.y != b.p.y) return a.p.y < b.p.y;
    return std::pair(a.r, a.k) < std::pair(b.r, b.k);
  });
  std::optional<std::pair<Item, Item>> worst;  // the repeat whose later vertex comes first
  for (std::size_t i = 0; i + 1 < items.size(); ++i) {
    if (!(items[i].p == items[i + 1].p)) continue;
    if (i > 0 && items[i - 1].p == items[i].p) continue;  // only the first pair of a group
    const Item& later = items[i + 1];
    if (!worst || std::pair(later.r, later.k) < std::pair(worst->second.r, worst->second.k)) {
      worst = std::pair(items[i], later);
    }
  }
  if (!worst) return;
  const auto& [first, later] = *worst;
  const std::uint32_t fv1 = rings[first.r].vertex[first.k];
  const std::uint32_t fv2 = rings[later.r].vertex[later.k];
  std::string msg = ctx.at(later.r, fv2) + contact_kind(first.r, later.r, false) + ": ";
  if (first.r == later.r) {
    msg += ring_label(later.r) + " vertex " + std::to_string(fv2) + " repeats vertex " +
           std::to_string(fv1);
  } else {
    msg += ring_label(later.r) + " vertex " + std::to_string(fv2) + " coincides with " +
           ring_label(first.r) + " vertex " + std::to_string(fv1);
  }
  ctx.fail(msg + " at " + fmt(later.p));
}

/// Rejects crossing or touching non-adjacent edges (in one ring or between rings).
void check_crossings(const Context& ctx, const std::vector<KeptRing>& rings,
                     const EdgeIndex& index) {
  for (std::size_t g = 0; g < index.size(); ++g) {
    std::optional<std::uint32_t> hit;
    for (std::uint32_t h : index.query(box_of(index.a(g), index.b(g)))) {
      if (h <= g || index.adjacent(g, h)) continue;
      if (segments_intersect(index.a(g), index.b(g), index.a(h), index.b(h))) {
        hit = h;
        break;  // ids are sorted: the first hit is the smallest
      }
    }
    if (!hit) continue;
    const std::size_t h = *hit;
    const std::uint32_t rg = index.ring(g), rh = index.ring(h);
    const KeptRing& RG = rings[rg];
    const KeptRing& RH = rings[rh];
    const Point2 &a = index.a(g), &b = index.b(g), &c = index.a(h), &d = index.b(h);
    const std::string eg = ctx.edge(rg, RG.edge[index.local(g)]);
    const std::string eh = ctx.edge(rh, RH.edge[index.local(h)]);
    if (segments_cross_properly(a, b, c, d)) {
      std::string msg =
          ctx.at() + contact_kind(rg, rh, true) + ": " + ring_label(rg) + " " + eg + " crosses ";
      msg += (rg == rh ? std::string() : ring_label(rh) + " ") + eh + " at " +
             fmt(segment_intersection_point(a, b, c, d));
      ctx.fail(msg);
    }
    // A touch: some endpoint lies on the other edge (vertices are distinct, so in its interior).
    auto vertex_of = [&](std::size_t e, bool second) {
      const KeptRing& R = rings[index.ring(e)];
      const std::size_t k = (index.local(e) + (second ? 1 : 0)) % R.points.size();
      return R.vertex[k];
    };
    std::size_t toucher, touched;
    bool second;
    if (point_on_segment(c, a, b)) {
      toucher = h, touched = g, second = false;
    } else if (point_on_segment(d, a, b)) {
      toucher = h, touched = g, second = true;
    } else if (point_on_segment(a, c, d)) {
      toucher = g, touched = h, second = false;
    } else {
      toucher = g, touched = h, second = true;
    }
    const std::uint32_t rv = index.ring(toucher), re = index.ring(touched);
    const std::uint32_t fv = vertex_of(toucher, second);
    const Point2& p = second ? index.b(toucher) : index.a(toucher);
    std::string msg = ctx.at(rv, fv) + contact_kind(std::min(rv, re), std::max(rv, re), false) +
                      ": " + ring_label(rv) + " vertex " + std::to_string(fv) + " at " + fmt(p) +
                      " touches ";
    msg += (rv == re ? std::string() : ring_label(re) + " ") +
           ctx.edge(re, rings[re].edge[index.local(touched)]);
    ctx.fail(msg);
  }
}

/// Rejects holes outside the outer ring or inside another hole (rings are disjoint by now).
void check_nesting(const Context& ctx, const std::vector<KeptRing>& rings, const EdgeIndex& index) {
  for (std::size_t r = 1; r < rings.size(); ++r) {
    const Point2& p = rings[r].points[0];
    const std::uint32_t fv = rings[r].vertex[0];
    const std::vector<bool> inside = index.rings_containing(p);
    if (!inside[0]) {
      ctx.fail(ctx.at(r, fv) + "hole outside the outer ring: " + ring_label(r) + " vertex " +
               std::to_string(fv) + " at " + fmt(p) + " is outside " + ring_label(0));
    }
    for (std::size_t s = 1; s < rings.size(); ++s) {
      if (s != r && inside[s]) {
        ctx.fail(ctx.at(r, fv) + "hole inside another hole: " + ring_label(r) + " vertex " +
                 std::to_string(fv) + " at " + fmt(p) + " is inside " + ring_label(s));
      }
    }
  }
}

/// The validated ring, reversed if needed (vertex 0 stays first).
Ring make_ring(const KeptRing& kept, bool reverse) {
  Ring ring;
  const std::size_t n = kept.points.size();
  ring.points.resize(n);
  ring.source_vertex.resize(n);
  ring.source_edge.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t v = reverse ? (n - j) % n : j;
    const std::size_t e = reverse ? (2 * n - j - 1) % n : j;
    ring.points[j] = kept.points[v];
    ring.source_vertex[j] = kept.vertex[v];
    ring.source_edge[j] = kept.edge[e];
  }
  return ring;
}

}  // namespace

std::string ring_label(std::size_t r) {
  return r == 0 ? std::string("ring 0 (outer)")
                : "ring " + std::to_string(r) + " (hole " + std::to_string(r - 1) + ")";
}

ValidationReport validate(const RawPolygon& raw) {
  const Context ctx(raw);
  ValidationReport report;
  bool any_vertex = false;
  for (const RawRing& ring : raw.rings) any_vertex = any_vertex || !ring.points.empty();
  if (!any_vertex) ctx.fail(ctx.at() + "empty polygon: no ring and no vertex found");

  for (std::size_t r = 0; r < raw.rings.size(); ++r) {
    const auto& pts = raw.rings[r].points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y)) {
        ctx.fail(ctx.at(r, i) + "non-finite coordinate: " + ring_label(r) + " vertex " +
                 std::to_string(i) + " is " + fmt(pts[i]));
      }
    }
  }

  std::vector<KeptRing> rings;
  rings.reserve(raw.rings.size());
  for (std::size_t r = 0; r < raw.rings.size(); ++r) {
    rings.push_back(drop_duplicates(raw.rings[r], r, report.repairs));
    report.vertices_as_read.push_back(raw.rings[r].points.size());
  }
  for (std::size_t r = 0; r < rings.size(); ++r) check_ring_shape(ctx, rings[r], r);
  check_repeated_vertices(ctx, rings);
  const EdgeIndex index(rings);
  check_crossings(ctx, rings, index);
  check_nesting(ctx, rings, index);

  for (std::size_t r = 0; r < rings.size(); ++r) {
    const int o = ring_orientation(rings[r].points);  // strict: the ring is simple, no spikes
    report.orientation_as_read.push_back(o);
    const bool reverse = r == 0 ? o < 0 : o > 0;
    if (reverse) {
      report.repairs.push_back(ring_label(r) +
                               (r == 0 ? ": reversed clockwise ring to counter-clockwise"
                                       : ": reversed counter-clockwise hole to clockwise"));
    }
    Ring ring = make_ring(rings[r], reverse);
    if (r == 0) {
      report.polygon.outer = std::move(ring);
    } else {
      report.polygon.holes.push_back(std::move(ring));
    }
  }
  return report;
}

}  // namespace quadra::geometry
