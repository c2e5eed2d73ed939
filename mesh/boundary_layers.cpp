// Stage 2: graded boundary layers along densely subdivided rings (docs/algorithms.md §1b).
//
// A lake outline sampled at a spacing h far below a leaves the decomposition hundreds of nearly
// flat reflex nodes, each resolved by its own chord, and the chords fan out from a few coarse
// nodes: thin quads all around the lake (docs/robustness.md, "Why the dense fans come from the
// decomposition"). Here such a ring gets layers first: each layer joins the ring to an offset
// ring with half the nodes where it can (the 2-to-1 transition: five quads over four sub-edges,
// two nodes inside), so the spacing grows h, 2h, 4h, ... and the decomposition sees a ring
// spaced near a.
//
// Construction of one layer on a ring r_0 … r_{N−1} (the domain on the left of r_i → r_{i+1}):
//  * cells: greedily from r_0, four sub-edges make a pair if together at most 2·kMaxCellSpan·a
//    long and turning by at most kMaxCellTurnDeg at each inner node, else one sub-edge is a plain
//    cell; a pair becomes five quads with two new outer nodes (the 2-to-1 transition of
//    kPairTemplate), a plain cell one quad with one, so N and the new count K have the same
//    parity (N − K = 2 × the pairs) and the domain's boundary stays even;
//  * places: a template node u sub-edges along the ring and v local spacings (the mean of the
//    four sub-edges around) off it, along the sum of the four sub-edges' left normals;
//  * checks, cell by cell (piece_fits, drop_crossing_pieces): a cell that fails is dropped and
//    the new ring steps down to the old one there; then the next layer starts from the new ring,
//    while its mean spacing is below kDenseShare·a.
// The layers are kept as point lists until every ring is done, and the dcel is rebuilt once:
// the rings with each layered ring's outermost layer ring in its place, then the layers' quads
// by add_face, the original sub-edges given back their tags and attributes.
#include "mesh/boundary_layers.hpp"

#include <algorithm>
#include <array>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "geometry/precision.hpp"
#include "geometry/predicates.hpp"
#include "mesh/boundary_subdivision.hpp"
#include "mesh/chord.hpp"
#include "mesh/deadline.hpp"
#include "mesh/visibility.hpp"

namespace quadra::mesh {

namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;

/// A ring is layered while its mean sub-edge is below this share of a: above it the spacing is
/// within a factor 2.5 of a, which the decomposition's chords grade on their own.
constexpr double kDenseShare = 0.55;
/// The outer ring, and any ring with a corner (a turn over kMaxCellTurnDeg), is layered only
/// if its mean sub-edge is below this share of a (the median would layer a square lake with
/// graded sides again): at 3–8 times finer than a the rest of the
/// mesher did better there on a campaign's inputs (the outer ring a 2000-vertex circle at
/// a = 0.0177: p01 0.331 without layers, 0.068 with, the layered ring's 500 nodes fanning into
/// the centre; a square lake with graded sides: a perfect grid without, min 0.000 with, steps
/// at its corners) while smooth lakes gained at any density.
constexpr double kCornerTriggerShare = 0.125;
/// A pair's four sub-edges are together at most twice this many a long (each of its two outer
/// edges about this long at most).
constexpr double kMaxCellSpan = 1.25;
/// ... and turn by at most this at each of its three inner nodes (degrees).
constexpr double kMaxCellTurnDeg = 40.0;
/// A layer's outer edges keep this share of the least of their span and their ends' heights
/// from every other edge.
constexpr double kClearance = 1.0 / 3.0;
/// A layer must turn at least this share of its ring's sub-edges into kept pairs (else the ring
/// is too jagged or already near a, and the layer would add quads for little coarsening).
constexpr double kMinMergedShare = 0.5;
/// Runs of at least this many plain cells in a row are coarse stretches, not layered (with 3 the
/// square with three dense lakes at 1e4: min 0.673 → 0.566, p01 −0.006; no limit: the arc on a
/// square at a = 0.05, layered before kCornerTriggerShare, p01 0.721 → 0.641).
constexpr std::size_t kMaxPlainRun = 6;
/// A layer quad's edges span at least this many ulps of its coordinates (resolvable).
constexpr double kMinUlpsPerEdge = 1024.0;
/// A layer's outer ring has at least this many nodes (a smaller ring is left to the
/// decomposition, which meshes a hole a few a around without fans).
constexpr std::size_t kMinStations = 6;
/// Most layers along one ring (9 layers coarsen 2^9 = 512 times).
constexpr int kMaxLayers = 9;

Point2 sub(Point2 p, Point2 q) { return {p.x - q.x, p.y - q.y}; }
double length(Point2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }

/// A layer's points and quads; point ids index LayerSet::points.
struct Layer {
  std::vector<std::array<std::uint32_t, 4>> quads;  ///< counter-clockwise
  std::vector<std::uint32_t> outer;                 ///< the new ring, the domain on its left
};

/// A segment between two layer points, for the crossing tests.
struct Segment {
  std::uint32_t p, q;
};

/// Distance between the segments [a, b] and [c, d] (doubles), 0 if they cross.
double segment_distance(Point2 a, Point2 b, Point2 c, Point2 d) {
  auto point_segment = [](Point2 p, Point2 s, Point2 t) {
    const Point2 st = sub(t, s), sp = sub(p, s);
    const double len2 = st.x * st.x + st.y * st.y;
    const double u = len2 > 0.0 ? std::clamp((sp.x * st.x + sp.y * st.y) / len2, 0.0, 1.0) : 0.0;
    return length(sub(p, {s.x + u * st.x, s.y + u * st.y}));
  };
  if (geometry::segments_intersect(a, b, c, d)) return 0.0;
  return std::min({point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b),
                   point_segment(d, a, b)});
}

BBox box_of(Point2 p, Point2 q, double grow = 0.0) {
  return {{std::min(p.x, q.x) - grow, std::min(p.y, q.y) - grow},
          {std::max(p.x, q.x) + grow, std::max(p.y, q.y) + grow}};
}

/// Every point and accepted segment of all layers built so far (over all rings), with an rtree
/// per layer of the segments; points [0, mesh_nodes) are the dcel's nodes (same ids).
class LayerSet {
 public:
  LayerSet(const Dcel& dcel) : dcel_(dcel), index_(dcel) {
    for (std::uint32_t n = 0; n < dcel.node_capacity(); ++n)
      points.push_back(dcel.point(NodeId{n}));
  }

  std::vector<Point2> points;

  [[nodiscard]] std::uint32_t add_point(Point2 p) {
    points.push_back(p);
    return std::uint32_t(points.size() - 1);
  }

  /// The dcel node of point id k, or an invalid id for a layer point.
  [[nodiscard]] NodeId node_of(std::uint32_t k) const {
    return k < dcel_.node_capacity() ? NodeId{k} : NodeId{};
  }

  /// Whether segment s meets no dcel edge and no accepted segment, except at its own ends
  /// (exact), and, with clearance > 0, keeps that distance from every edge and accepted segment
  /// not sharing an end with it.
  [[nodiscard]] bool clear(const Segment& s, double clearance) const {
    const Point2 p = points[s.p], q = points[s.q];
    const NodeId np = node_of(s.p), nq = node_of(s.q);
    if (!index_.segment_clear(p, q, np, nq)) return false;
    if (clearance > 0.0 && !index_.segment_has_clearance(p, q, np, nq, clearance)) return false;
    const BBox query = box_of(p, q, clearance);
    for (std::size_t t = 0; t < trees_.size(); ++t) {
      if (!bg::intersects(query, bounds_[t])) continue;
      for (auto it = trees_[t].qbegin(bgi::intersects(query)); it != trees_[t].qend(); ++it) {
        const Segment& o = segments_[it->second];
        if (o.p == s.p || o.p == s.q || o.q == s.p || o.q == s.q) continue;
        const Point2 a = points[o.p], b = points[o.q];
        if (geometry::segments_intersect(p, q, a, b)) return false;
        if (clearance > 0.0 && segment_distance(p, q, a, b) < clearance) return false;
      }
    }
    return true;
  }

  /// Accepts a layer's segments into the set (the tests of later layers see them): one packed
  /// rtree per layer (bulk loading is many times faster than inserting one by one), queried
  /// only where its bounding box meets the query.
  void accept(const std::vector<Segment>& segs) {
    std::vector<std::pair<BBox, std::uint32_t>> boxes;
    boxes.reserve(segs.size());
    for (const Segment& s : segs) {
      boxes.push_back({box_of(points[s.p], points[s.q]), std::uint32_t(segments_.size())});
      segments_.push_back(s);
    }
    trees_.emplace_back(boxes);
    bounds_.push_back(trees_.back().bounds());
  }

 private:
  using Tree = bgi::rtree<std::pair<BBox, std::uint32_t>, bgi::quadratic<16>>;
  const Dcel& dcel_;
  EdgeIndex index_;
  std::vector<Segment> segments_;
  std::vector<Tree> trees_;   // one per accepted layer
  std::vector<BBox> bounds_;  // their bounding boxes
};

/// Turn at r_i between the sub-edges r_{i−1} r_i and r_i r_{i+1}, degrees in [0, 180].
double turn_deg(const std::vector<Point2>& pts, const std::vector<std::uint32_t>& ring,
                std::size_t i) {
  const std::size_t n = ring.size();
  const Point2 u = sub(pts[ring[i]], pts[ring[(i + n - 1) % n]]);
  const Point2 v = sub(pts[ring[(i + 1) % n]], pts[ring[i]]);
  return std::abs(std::atan2(u.x * v.y - u.y * v.x, u.x * v.x + u.y * v.y)) * 180.0 /
         std::numbers::pi;
}

/// A cell of a layer: one sub-edge of the ring (one quad) or four (a pair: the 2-to-1
/// transition of five quads, kPairTemplate).
struct Cell {
  std::uint32_t first, count;
};

/// The cells of one layer on `ring`, greedily from position 0: a pair where its four sub-edges
/// span at most 2·kMaxCellSpan·a and turn by at most kMaxCellTurnDeg at each inner node.
std::vector<Cell> group_cells(const std::vector<Point2>& pts,
                              const std::vector<std::uint32_t>& ring, double a) {
  const std::uint32_t n = std::uint32_t(ring.size());
  auto edge = [&](std::uint32_t i) { return length(sub(pts[ring[(i + 1) % n]], pts[ring[i]])); };
  std::vector<Cell> cells;
  for (std::uint32_t i = 0; i < n;) {
    bool pair = i + 4 <= n;
    double sum = 0.0;
    for (std::uint32_t k = 0; pair && k < 4; ++k) {
      sum += edge(i + k);
      pair = sum <= 2.0 * kMaxCellSpan * a &&
             (k == 0 || turn_deg(pts, ring, i + k) <= kMaxCellTurnDeg);
    }
    cells.push_back({i, pair ? 4u : 1u});
    i += pair ? 4 : 1;
  }
  return cells;
}

/// Unit direction of the new nodes at ring position i: the normalised sum of the left normals
/// of the four sub-edges around it, each as long as its sub-edge but at most `cap` (so that a long
/// sub-edge next to a corner does not turn the direction of its dense neighbours).
Point2 layer_direction(const std::vector<Point2>& pts, const std::vector<std::uint32_t>& ring,
                       std::size_t i, double cap) {
  const std::size_t n = ring.size();
  Point2 sum{0.0, 0.0};
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t e = (i + n - 2 + k) % n;  // sub-edges i−2 … i+1
    const Point2 d = sub(pts[ring[(e + 1) % n]], pts[ring[e]]);
    const double len = length(d), w = len > cap ? cap / len : 1.0;
    sum.x -= w * d.y, sum.y += w * d.x;
  }
  const double len = length(sum);
  return len > 0.0 ? Point2{sum.x / len, sum.y / len} : Point2{0.0, 0.0};
}

/// Mean length of the four sub-edges around ring position i.
double local_spacing(const std::vector<Point2>& pts, const std::vector<std::uint32_t>& ring,
                     std::size_t i) {
  const std::size_t n = ring.size();
  double sum = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t e = (i + n - 2 + k) % n;
    sum += length(sub(pts[ring[(e + 1) % n]], pts[ring[e]]));
  }
  return sum / 4.0;
}

/// A node of the pair template: u sub-edges along the ring from the pair's first node, v local
/// spacings off it.
struct TemplateNode {
  double u, v;
};

/// The pair template's new nodes s0, m1, m2, s1 over the sub-edges r0 … r4 (s0 and s1 on the
/// layer's outer ring, the next cell's first station closing it): quads (r0 r1 m1 s0),
/// (r1 r2 m2 m1), (r2 r3 s1 m2), (m1 m2 s1 s0), (r3 r4 s2 s1). The places maximise the least
/// scaled Jacobian of the five quads in a straight periodic strip (0.80; each quad's shortest edge
/// at least a fifth of its longest); with the stations straight above r0 and r3 it would be 0.71,
/// three of the quads at s1 sharing 90°.
constexpr std::array<TemplateNode, 4> kPairTemplate{
    {{0.66, 2.00}, {1.34, 1.05}, {1.69, 1.05}, {2.39, 1.98}}};

/// Where a plain cell's station sits (u, v as above).
constexpr TemplateNode kPlainStation{0.0, 2.0};

/// Whether the quad (by point ids) is strictly convex, counter-clockwise (exact).
bool strictly_convex(const std::vector<Point2>& pts, const std::array<std::uint32_t, 4>& q) {
  for (int k = 0; k < 4; ++k)
    if (geometry::orientation(pts[q[k]], pts[q[(k + 1) % 4]], pts[q[(k + 2) % 4]]) <= 0)
      return false;
  return true;
}

/// Whether every edge of the quad spans at least kMinUlpsPerEdge ulps of its coordinates: a
/// quad a few doubles wide (a dense run far from the origin) is strictly convex by exact
/// orientation, yet no later floating-point step (areas, smoothing) can resolve it.
bool resolvable(const std::vector<Point2>& pts, const std::array<std::uint32_t, 4>& q) {
  double largest = 0.0, shortest = INFINITY;
  for (int k = 0; k < 4; ++k) {
    const Point2 p = pts[q[k]];
    largest = std::max({largest, std::abs(p.x), std::abs(p.y)});
    shortest = std::min(shortest, length(sub(pts[q[(k + 1) % 4]], p)));
  }
  return shortest >= kMinUlpsPerEdge * geometry::ulp(largest);
}

/// Point-in-convex-quad, closed (exact).
bool in_quad(const std::vector<Point2>& pts, const std::array<std::uint32_t, 4>& q, Point2 p) {
  for (int k = 0; k < 4; ++k)
    if (geometry::orientation(pts[q[k]], pts[q[(k + 1) % 4]], p) < 0) return false;
  return true;
}

/// One cell's part of a layer: its quads and segments.
struct Piece {
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::vector<Segment> segs;   ///< radials at both ends, inner segments
  std::vector<Segment> outer;  ///< its edges of the new ring
  std::vector<double> width;   ///< their clearance scales
};

/// Drops stretches of kMaxPlainRun or more plain cells in a row: coarse parts of the ring, left
/// as they are (a layer of thin quads along them would only make the ring left to mesh less
/// regular).
void drop_coarse_stretches(const std::vector<Cell>& cells, std::vector<char>& kept) {
  const std::size_t count = cells.size();
  const std::size_t start = std::size_t(
      std::find_if(cells.begin(), cells.end(), [](const Cell& c) { return c.count == 4; }) -
      cells.begin());
  for (std::size_t i = 0; i < count;) {  // runs of plain cells, from the first pair on
    if (cells[(start + i) % count].count == 4) {
      ++i;
      continue;
    }
    std::size_t run = 0;
    while (i + run < count && cells[(start + i + run) % count].count == 1) ++run;
    if (run >= kMaxPlainRun)
      for (std::size_t d = 0; d < run; ++d) kept[(start + i + d) % count] = 0;
    i += run;
  }
}

/// A piece on its own: strictly convex, resolvable quads, segments clear of the mesh and the
/// earlier layers, outer edges with their clearance, no other ring inside.
bool piece_fits(const LayerSet& set, const Piece& pc, const std::vector<Point2>& others) {
  const std::vector<Point2>& pts = set.points;
  for (const auto& q : pc.quads)
    if (!strictly_convex(pts, q) || !resolvable(pts, q)) return false;
  for (const Segment& sg : pc.segs)
    if (!set.clear(sg, 0.0)) return false;
  for (std::size_t j = 0; j < pc.outer.size(); ++j)
    if (!set.clear(pc.outer[j], kClearance * pc.width[j])) return false;
  for (const Point2& o : others)
    for (const auto& q : pc.quads)
      if (in_quad(pts, q, o)) return false;
  return true;
}

/// The kept pieces against each other: where two meet (not at a shared end), the later goes.
void drop_crossing_pieces(const std::vector<Point2>& pts, const std::vector<Piece>& pieces,
                          std::vector<char>& kept) {
  std::vector<std::pair<BBox, std::uint32_t>> boxes;
  std::vector<std::pair<Segment, std::uint32_t>> all;  // segment, cell
  for (std::uint32_t c = 0; c < pieces.size(); ++c) {
    if (!kept[c]) continue;
    for (const auto* list : {&pieces[c].segs, &pieces[c].outer})
      for (const Segment& sg : *list) {
        boxes.push_back({box_of(pts[sg.p], pts[sg.q]), std::uint32_t(all.size())});
        all.push_back({sg, c});
      }
  }
  const bgi::rtree<std::pair<BBox, std::uint32_t>, bgi::quadratic<16>> tree(boxes);
  for (std::uint32_t j = 0; j < all.size(); ++j) {
    const auto& [x, cx] = all[j];
    if (!kept[cx]) continue;
    for (auto it = tree.qbegin(bgi::intersects(box_of(pts[x.p], pts[x.q]))); it != tree.qend();
         ++it) {
      const auto& [y, cy] = all[it->second];
      if (cy == cx || !kept[cy]) continue;
      if (x.p == y.p || x.p == y.q || x.q == y.p || x.q == y.q) continue;
      if (geometry::segments_intersect(pts[x.p], pts[x.q], pts[y.p], pts[y.q]))
        kept[std::max(cx, cy)] = 0;
    }
  }
}

/// The layer of the kept pieces: their quads, and as its ring their stations, and where a cell
/// is dropped, a step down to the old ring (the next kept cell's first station is then reached
/// by a step up).
Layer assemble_layer(const std::vector<std::uint32_t>& ring, const std::vector<Cell>& cells,
                     const std::vector<std::uint32_t>& station,
                     const std::vector<std::size_t>& first_station,
                     const std::vector<Piece>& pieces, const std::vector<char>& kept) {
  const std::size_t n = ring.size(), cell_count = cells.size();
  Layer layer;
  for (std::size_t c = 0; c < cell_count; ++c) {
    const bool prev_kept = kept[(c + cell_count - 1) % cell_count];
    const std::size_t k = first_station[c];
    if (kept[c]) {
      if (!prev_kept) layer.outer.push_back(ring[cells[c].first]);
      layer.outer.push_back(station[k]);
      if (cells[c].count == 4) layer.outer.push_back(station[k + 1]);
      for (const auto& q : pieces[c].quads) layer.quads.push_back(q);
      continue;
    }
    if (prev_kept) layer.outer.push_back(station[k]);
    for (std::uint32_t d = 0; d < cells[c].count; ++d)
      layer.outer.push_back(ring[(cells[c].first + d) % n]);
  }
  return layer;
}

/// One layer on `ring` (point ids in set.points), or an empty layer where none is valid.
/// others: one point of every other ring (none may lie in a new quad).
Layer build_layer(LayerSet& set, const std::vector<std::uint32_t>& ring, double a,
                  const std::vector<Point2>& others) {
  const std::vector<Cell> cells = group_cells(set.points, ring, a);
  std::size_t paired = 0, stations = 0;
  for (const Cell& c : cells) paired += c.count == 4 ? 4 : 0, stations += c.count == 4 ? 2 : 1;
  if (double(paired) < kMinMergedShare * double(ring.size()) || stations < kMinStations) return {};
  const std::size_t n = ring.size();
  std::vector<Point2>& pts = set.points;
  // The pairs' mean sub-edge: a plain cell's station is placed at most that many local spacings
  // high, so that along a coarse stretch of the ring the layer stays as thin as along its dense
  // stretches (a plain cell a wide there, instead of 2 a high: at a corner such a quad folds).
  double pair_length = 0.0;
  for (const Cell& c : cells)
    for (std::uint32_t d = 0; c.count == 4 && d < 4; ++d)
      pair_length += length(sub(pts[ring[(c.first + d + 1) % n]], pts[ring[(c.first + d) % n]]));
  pair_length /= double(paired);
  std::vector<Point2> dir(n);
  std::vector<double> spacing(n);
  for (std::size_t i = 0; i < n; ++i) {
    dir[i] = layer_direction(pts, ring, i, 2.0 * pair_length);
    spacing[i] = local_spacing(pts, ring, i);
  }
  // Node i's offset scale: its local spacing, at most pair_length.
  for (std::size_t i = 0; i < n; ++i) spacing[i] = std::min(spacing[i], pair_length);
  // The point u sub-edges along the ring from position `first` and v local spacings off it
  // (ring point, direction and spacing interpolated between the ring nodes).
  const std::size_t first_new = pts.size();
  auto place = [&](std::uint32_t first, TemplateNode t) {
    const double at = double(first) + t.u;
    const std::size_t i = std::size_t(std::floor(at)) % n, j = (i + 1) % n;
    const double w = at - std::floor(at);
    const Point2 p0 = pts[ring[i]], p1 = pts[ring[j]];
    Point2 d{(1 - w) * dir[i].x + w * dir[j].x, (1 - w) * dir[i].y + w * dir[j].y};
    const double dl = length(d);
    d = {d.x / dl, d.y / dl};
    const double h = t.v * ((1 - w) * spacing[i] + w * spacing[j]);
    return set.add_point(
        {(1 - w) * p0.x + w * p1.x + h * d.x, (1 - w) * p0.y + w * p1.y + h * d.y});
  };
  // Every cell's stations (its first, and a pair's second), then every cell's piece: its quads
  // and segments, checked on their own; a cell that fails is dropped, and the layer's ring runs
  // along the old ring there (a step down the radial of the next station, which stays).
  std::vector<std::uint32_t> station, station_base;  // new node, and the ring node below it
  std::vector<std::size_t> first_station;            // by cell
  for (const Cell& c : cells) {
    first_station.push_back(station.size());
    station.push_back(place(c.first, c.count == 4 ? kPairTemplate[0] : kPlainStation));
    station_base.push_back(ring[c.first]);
    if (c.count == 4) {
      station.push_back(place(c.first, kPairTemplate[3]));
      station_base.push_back(ring[(c.first + 3) % n]);
    }
  }
  const std::size_t m = station.size(), cell_count = cells.size();
  std::vector<Piece> pieces(cell_count);
  for (std::size_t c = 0; c < cell_count; ++c) {
    const Cell& cell = cells[c];
    Piece& pc = pieces[c];
    auto r = [&](std::uint32_t d) { return ring[(cell.first + d) % n]; };
    const std::size_t k = first_station[c],
                      last = (first_station[(c + 1) % cell_count] + m - 1) % m;
    for (std::size_t j = k;; j = (j + 1) % m) {  // the cell's outer edges: its stations to the next
      const std::size_t j1 = (j + 1) % m;
      pc.outer.push_back({station[j], station[j1]});
      pc.width.push_back(std::min({length(sub(pts[station_base[j1]], pts[station_base[j]])),
                                   length(sub(pts[station[j]], pts[station_base[j]])),
                                   length(sub(pts[station[j1]], pts[station_base[j1]]))}));
      if (j == last) break;
    }
    const std::uint32_t s0 = station[k], s_next = station[(last + 1) % m];
    pc.segs.push_back({station_base[k], s0});
    pc.segs.push_back({station_base[(last + 1) % m], s_next});
    if (cell.count == 1) {
      pc.quads.push_back({r(0), r(1), s_next, s0});
      continue;
    }
    const std::uint32_t s1 = station[k + 1];
    const std::uint32_t m1 = place(cell.first, kPairTemplate[1]);
    const std::uint32_t m2 = place(cell.first, kPairTemplate[2]);
    pc.quads.push_back({r(0), r(1), m1, s0});
    pc.quads.push_back({r(1), r(2), m2, m1});
    pc.quads.push_back({r(2), r(3), s1, m2});
    pc.quads.push_back({m1, m2, s1, s0});
    pc.quads.push_back({r(3), r(4), s_next, s1});
    for (Segment sg : {Segment{station_base[k + 1], s1}, Segment{r(1), m1}, Segment{r(2), m2},
                       Segment{m1, m2}, Segment{m1, s0}, Segment{m2, s1}})
      pc.segs.push_back(sg);
  }
  std::vector<char> kept(cell_count, 1);
  drop_coarse_stretches(cells, kept);
  for (std::size_t c = 0; c < cell_count; ++c)
    kept[c] = kept[c] && piece_fits(set, pieces[c], others);
  drop_crossing_pieces(pts, pieces, kept);
  std::size_t kept_pairs = 0;
  for (std::size_t c = 0; c < cell_count; ++c) kept_pairs += kept[c] && cells[c].count == 4;
  if (double(4 * kept_pairs) < kMinMergedShare * double(n)) {
    pts.resize(first_new);
    return {};
  }
  Layer layer = assemble_layer(ring, cells, station, first_station, pieces, kept);
  std::vector<Segment> accepted;
  for (std::size_t c = 0; c < cell_count; ++c) {
    if (!kept[c]) continue;
    accepted.insert(accepted.end(), pieces[c].segs.begin(), pieces[c].segs.end());
    accepted.insert(accepted.end(), pieces[c].outer.begin(), pieces[c].outer.end());
  }
  set.accept(accepted);
  return layer;
}

/// Whether a cycle turns by more than kMaxCellTurnDeg at one of its nodes.
bool has_corner(const Dcel& dcel, const std::vector<HalfedgeId>& cycle) {
  std::vector<Point2> pts;
  std::vector<std::uint32_t> ring;
  for (HalfedgeId h : cycle) {
    ring.push_back(std::uint32_t(pts.size()));
    pts.push_back(dcel.point(dcel.origin(h)));
  }
  for (std::size_t i = 0; i < ring.size(); ++i)
    if (turn_deg(pts, ring, i) > kMaxCellTurnDeg) return true;
  return false;
}

/// The half-edges of a cycle from h0 on.
std::vector<HalfedgeId> cycle_of(const Dcel& dcel, HalfedgeId h0) {
  std::vector<HalfedgeId> out;
  HalfedgeId h = h0;
  do {
    out.push_back(h);
    h = dcel.next(h);
  } while (h != h0);
  return out;
}

/// The mean length of a cycle's half-edges.
double mean_sub_edge(const Dcel& dcel, const std::vector<HalfedgeId>& cycle) {
  double sum = 0.0;
  for (HalfedgeId h : cycle)
    sum += length(sub(dcel.point(dcel.target(h)), dcel.point(dcel.origin(h))));
  return sum / double(cycle.size());
}

/// The layers of one ring (its cycle, the domain on the left), until the spacing reaches
/// kDenseShare·a or a layer is rejected.
std::vector<Layer> layer_ring(LayerSet& set, const Dcel& dcel, const std::vector<HalfedgeId>& cycle,
                              double a, const std::vector<Point2>& others) {
  std::vector<std::uint32_t> ring;
  for (HalfedgeId h : cycle) ring.push_back(dcel.origin(h).idx());
  std::vector<Layer> layers;
  double perimeter = mean_sub_edge(dcel, cycle) * double(cycle.size());
  for (int l = 0; l < kMaxLayers && perimeter / double(ring.size()) < kDenseShare * a; ++l) {
    check_deadline("add_boundary_layers");
    Layer layer = build_layer(set, ring, a, others);
    if (layer.quads.empty()) break;
    ring = layer.outer;
    perimeter = 0.0;
    for (std::size_t k = 0; k < ring.size(); ++k)
      perimeter += length(sub(set.points[ring[(k + 1) % ring.size()]], set.points[ring[k]]));
    layers.push_back(std::move(layer));
  }
  return layers;
}

/// The dcel rebuilt with the layers: the rings as the remaining face's boundary (each layered
/// ring's outermost layer ring in its place), then the layered rings' nodes and the layers' quads
/// face by face (outermost layer first), then the original sub-edges given back their tags and
/// attributes and the input vertices their marks. Counts what it adds into stats.
Dcel rebuild(Dcel& dcel, const std::vector<std::vector<HalfedgeId>>& cycles,
             const std::vector<std::vector<Layer>>& layers, const LayerSet& set,
             BoundaryLayerStats& stats) {
  auto ring_attr = dcel.halfedge_attribute<std::uint32_t>(kRingAttribute, kNoTag);
  auto line_attr = dcel.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  auto input_attr = dcel.node_attribute<std::uint32_t>(kInputVertexAttribute, kNoTag);
  std::vector<std::vector<Point2>> rings(cycles.size());
  std::vector<std::vector<std::uint32_t>> tags(cycles.size()), ids(cycles.size());
  for (std::size_t r = 0; r < cycles.size(); ++r) {
    if (layers[r].empty()) {
      for (HalfedgeId h : cycles[r]) {
        ids[r].push_back(dcel.origin(h).idx());
        tags[r].push_back(dcel.boundary_tag(h));
      }
    } else {
      ids[r] = layers[r].back().outer;
      tags[r].assign(ids[r].size(), kNoTag);
    }
    for (std::uint32_t k : ids[r]) rings[r].push_back(set.points[k]);
  }
  Dcel out = Dcel::from_rings(rings, tags);
  auto out_ring = out.halfedge_attribute<std::uint32_t>(kRingAttribute, kNoTag);
  auto out_line = out.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  auto out_input = out.node_attribute<std::uint32_t>(kInputVertexAttribute, kNoTag);
  // Point id -> node of out (the rings' nodes come first, in ring order).
  std::vector<NodeId> node(set.points.size());
  std::uint32_t next = 0;
  for (const auto& r : ids)
    for (std::uint32_t k : r) node[k] = NodeId{next++};
  for (std::size_t r = 0; r < cycles.size(); ++r) {
    if (layers[r].empty()) continue;
    ++stats.rings;
    stats.layers += std::uint32_t(layers[r].size());
    auto ensure = [&](std::uint32_t k) {
      if (!node[k].valid()) node[k] = out.add_node(set.points[k]);
      return node[k];
    };
    for (auto layer = layers[r].rbegin(); layer != layers[r].rend(); ++layer)
      for (const auto& q : layer->quads) {
        const std::array<NodeId, 4> nq{ensure(q[0]), ensure(q[1]), ensure(q[2]), ensure(q[3])};
        out.add_face(nq);
        ++stats.quads;
      }
  }
  for (const auto& cycle : cycles)
    for (HalfedgeId h : cycle) {
      const NodeId a = node[dcel.origin(h).idx()], b = node[dcel.target(h).idx()];
      out_input[a] = input_attr[dcel.origin(h)];
      const HalfedgeId w = out.find_halfedge(a, b);
      for (auto [o, v] : {std::pair{h, w}, std::pair{dcel.twin(h), out.twin(w)}}) {
        out.set_boundary_tag(v, dcel.boundary_tag(o));
        out_ring[v] = ring_attr[o];
        out_line[v] = line_attr[o];
      }
    }
  return out;
}

}  // namespace

BoundaryLayerStats add_boundary_layers(Dcel& dcel, double a) {
  BoundaryLayerStats stats;
  if (dcel.num_faces() != 1) return stats;
  FaceId face{};
  for (std::uint32_t f = 0; f < dcel.face_capacity(); ++f)
    if (!dcel.is_removed(FaceId{f})) face = FaceId{f};
  const auto& holes = dcel.inner_cycles(face);
  std::vector<std::vector<HalfedgeId>> cycles{cycle_of(dcel, dcel.face(face).halfedge)};
  for (HalfedgeId h : holes) cycles.push_back(cycle_of(dcel, h));
  // Which rings to layer: a smooth hole below kDenseShare·a; the outer ring, or a ring with a
  // corner, only below kCornerTriggerShare·a (see there).
  std::vector<char> dense(cycles.size(), 0);
  for (std::size_t r = 0; r < cycles.size(); ++r) {
    const double mean = mean_sub_edge(dcel, cycles[r]);
    if (mean >= kDenseShare * a) continue;
    dense[r] = (r > 0 && !has_corner(dcel, cycles[r])) || mean < kCornerTriggerShare * a;
  }
  if (std::none_of(dense.begin(), dense.end(), [](char d) { return d != 0; })) return stats;

  LayerSet set(dcel);
  std::vector<std::vector<Layer>> layers(cycles.size());
  for (std::size_t r = 0; r < cycles.size(); ++r) {
    if (!dense[r]) continue;
    std::vector<Point2> others;
    for (std::size_t o = 0; o < cycles.size(); ++o)
      if (o != r) others.push_back(dcel.point(dcel.origin(cycles[o][0])));
    layers[r] = layer_ring(set, dcel, cycles[r], a, others);
  }
  if (std::all_of(layers.begin(), layers.end(), [](const auto& l) { return l.empty(); }))
    return stats;

  dcel = rebuild(dcel, cycles, layers, set, stats);
  return stats;
}

}  // namespace quadra::mesh
