// Stage 1: boundary subdivision with even parity (DESIGN §4).
#include "mesh/boundary_subdivision.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/input_error.hpp"
#include "geometry/precision.hpp"
#include "geometry/predicates.hpp"
#include "geometry/validate.hpp"
#include "mesh/chord.hpp"
#include "mesh/needle_ladder.hpp"
#include "mesh/splitting_cost.hpp"

namespace quadra::mesh {
namespace {

using geometry::Ring;

/// The rings in mesher order: 0 = outer, h + 1 = hole h.
std::vector<const Ring*> rings_of(const geometry::Polygon& polygon) {
  std::vector<const Ring*> rings{&polygon.outer};
  for (const Ring& h : polygon.holes) rings.push_back(&h);
  return rings;
}

double edge_length(const Ring& ring, std::size_t i) {
  const Point2 p = ring.points[i];
  const Point2 q = ring.points[(i + 1) % ring.points.size()];
  return std::hypot(q.x - p.x, q.y - p.y);
}

/// Plain count of an ordinary edge: max(1, round(L/a)).
std::uint32_t ordinary_count(double length, double a) {
  return std::uint32_t(std::max(1.0, std::round(length / a)));
}

/// Interior angle of ring vertex i in degrees, in [0, 360) (the domain is on the ring's left).
double interior_degrees(const Ring& ring, std::size_t i) {
  const std::size_t n = ring.points.size();
  return corner_angle_deg({ring.points[(i + n - 1) % n], ring.points[i], ring.points[(i + 1) % n]});
}

/// Whether ring vertex i is a needle tip: a convex corner sharper than kNeedleDeg.
bool is_needle_tip(const Ring& ring, std::size_t i) {
  const double deg = interior_degrees(ring, i);
  return deg > 0.0 && deg < kNeedleDeg;
}

/// Whether ring vertex i turns by less than 30° (its interior angle between 150° and 210°).
bool is_nearly_straight(const Ring& ring, std::size_t i) {
  const double deg = interior_degrees(ring, i);
  return deg > 150.0 && deg < 210.0;
}

/// Distances from an edge's start of its m − 1 sub-nodes (edge length len): evenly spaced, but
/// where exactly one end is a needle tip and the edge is the longer side there, the first nodes
/// from the tip sit at the distances from the tip of the shorter side's nodes — its first edge's
/// (spacing s = its length over its count), then those of the edges after it while that side
/// runs on nearly straight — so that rungs across the needle meet both sides square
/// (docs/algorithms.md §1).
std::vector<double> sub_node_fractions(const Ring& ring, const std::vector<std::uint32_t>& counts,
                                       std::size_t i) {
  const std::size_t n = ring.points.size();
  const std::uint32_t m = counts[i];
  std::vector<double> t(m - 1);
  for (std::uint32_t k = 1; k < m; ++k) t[k - 1] = double(k) / m;
  if (m < 2) return t;
  const bool tip_start = is_needle_tip(ring, i), tip_end = is_needle_tip(ring, (i + 1) % n);
  if (tip_start == tip_end) return t;
  const std::size_t partner = tip_start ? (i + n - 1) % n : (i + 1) % n;
  const double len = edge_length(ring, i), other = edge_length(ring, partner);
  if (other >= len) return t;  // the shorter side keeps even spacing
  const double s = other / counts[partner];
  // The shorter side's node distances from the tip: its first edge's, then, while that side
  // runs on nearly straight (a vertex between 150° and 210°) along evenly spaced edges, theirs.
  std::vector<double> match;
  for (std::uint32_t j = 1; j <= counts[partner]; ++j) match.push_back(j * s);
  const Point2 tip = ring.points[tip_start ? i : (i + 1) % n];
  const int step = tip_start ? -1 : 1;  // along the shorter side, away from the tip
  std::size_t far = tip_start ? partner : (partner + 1) % n;  // the shorter edge's far vertex
  std::size_t edge = partner;
  while (match.size() < m - 1) {
    if (!is_nearly_straight(ring, far)) break;
    edge = (edge + n + step) % n;
    if (edge == i) break;                                        // round the whole ring
    const std::size_t next = tip_start ? edge : (edge + 1) % n;  // the new edge's far vertex
    if (is_needle_tip(ring, next)) break;  // that edge may be graded from its far end
    const Point2 a = ring.points[far], b = ring.points[next];
    const std::uint32_t c = counts[edge];
    bool rising = true;
    for (std::uint32_t j = 1; j <= c && rising; ++j) {
      const double f = double(j) / c;
      const Point2 q{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
      const double dq = std::hypot(q.x - tip.x, q.y - tip.y);
      const double last = match.size() > 1 ? match.back() - match[match.size() - 2] : match.back();
      rising = dq > match.back() + 0.25 * last;  // the distances must keep growing
      if (rising) match.push_back(dq);
    }
    if (!rising) break;
    far = next;
  }
  std::uint32_t k = std::min(std::uint32_t(match.size()), m - 1);
  auto spacing = [&](std::uint32_t j) { return j == 1 ? match[0] : match[j - 1] - match[j - 2]; };
  while (k > 0 && (len - match[k - 1]) / (m - k) < 0.5 * spacing(k)) --k;
  if (k == 0) return t;
  const double rest = (len - match[k - 1]) / (m - k);
  std::vector<double> d(m - 1);
  for (std::uint32_t j = 1; j < m; ++j)
    d[j - 1] = j <= k ? match[j - 1] : match[k - 1] + (j - k) * rest;
  for (std::uint32_t j = 1; j < m; ++j)
    t[j - 1] = tip_start ? d[j - 1] / len : 1.0 - d[m - 1 - j] / len;
  return t;
}

/// Line ids of a ring's edges: consecutive edges through an exactly flat input vertex share one
/// id (one straight side), so the sub-nodes and that vertex count as flat by construction.
std::vector<std::uint32_t> ring_line_ids(const Ring& ring, std::uint32_t base) {
  const std::size_t n = ring.points.size();
  auto flat = [&](std::size_t i) {  // vertex i, between edge i-1 and edge i
    const Point2 a = ring.points[(i + n - 1) % n], v = ring.points[i], b = ring.points[(i + 1) % n];
    return geometry::orientation(a, v, b) == 0 &&
           geometry::collinear_are_ordered_along_line(a, v, b);
  };
  std::size_t start = 0;
  while (start < n && flat(start)) ++start;  // a valid ring has a non-flat vertex
  std::vector<std::uint32_t> ids(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (start + k) % n;
    ids[i] = (k > 0 && flat(i)) ? ids[(i + n - 1) % n] : base + std::uint32_t(i);
  }
  return ids;
}

/// True if every edge of every ring is exactly horizontal or vertical.
bool is_orthogonal(const std::vector<const Ring*>& rings) {
  for (const Ring* r : rings) {
    const std::size_t n = r->points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 p = r->points[i], q = r->points[(i + 1) % n];
      if (p.x != q.x && p.y != q.y) return false;
    }
  }
  return true;
}

/// Stations closer than this many ulps (of the axis's largest coordinate) are rounding, not a
/// step of the polygon (plan_boundary then subdivides plainly).
constexpr double kMinStationGapUlps = 1024.0;

/// Stations of one axis: the distinct vertex coordinates, each gap cut into
/// max(1, round(gap/a)) equal intervals (computed once, so equal on every edge bit for bit).
std::vector<double> axis_stations(std::vector<double> v, double a) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const double lo = v[i], hi = v[i + 1];
    const auto g = std::uint32_t(std::max(1.0, std::round((hi - lo) / a)));
    for (std::uint32_t k = 0; k < g; ++k) out.push_back(k == 0 ? lo : lo + (hi - lo) * k / g);
  }
  out.push_back(v.back());
  return out;
}

/// Whether two consecutive stations are within kMinStationGapUlps ulps of the largest one.
bool has_rounding_gap(const std::vector<double>& st) {
  if (st.size() < 2) return false;
  const double ulp = geometry::ulp(std::max(std::abs(st.front()), std::abs(st.back())));
  for (std::size_t i = 0; i + 1 < st.size(); ++i)
    if (st[i + 1] - st[i] < kMinStationGapUlps * ulp) return true;
  return false;
}

/// Number of stations in the half-open range between two of them: (min, max].
std::uint32_t stations_between(const std::vector<double>& st, double u, double w) {
  const auto lo = std::upper_bound(st.begin(), st.end(), std::min(u, w));
  const auto hi = std::upper_bound(st.begin(), st.end(), std::max(u, w));
  return std::uint32_t(hi - lo);
}

}  // namespace

BoundaryCounts plan_boundary(const geometry::Polygon& polygon, double a) {
  if (!(a > 0.0) || !std::isfinite(a)) throw std::invalid_argument("plan_boundary: a must be > 0");
  const auto rings = rings_of(polygon);
  if (!is_orthogonal(rings)) return subdivide_boundary(polygon, a);
  std::vector<double> xs, ys;
  for (const Ring* r : rings)
    for (const Point2& p : r->points) xs.push_back(p.x), ys.push_back(p.y);
  BoundaryCounts out;
  out.grid_x = axis_stations(std::move(xs), a);
  out.grid_y = axis_stations(std::move(ys), a);
  // Vertex coordinates a few ulps apart (a side of 1 000 vertices 0.001 apart, its opposite
  // side's x values rounded differently: 0.001 and 0.0010000000000000009) would put a station
  // that close to a vertex, a sub-edge no later step can work with: plain subdivision instead.
  if (has_rounding_gap(out.grid_x) || has_rounding_gap(out.grid_y))
    return subdivide_boundary(polygon, a);
  out.counts.resize(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const std::size_t n = rings[r]->points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 p = rings[r]->points[i], q = rings[r]->points[(i + 1) % n];
      // A flat input vertex splits one side into two collinear edges; both stay on stations.
      const std::uint32_t c = p.y == q.y ? stations_between(out.grid_x, p.x, q.x)
                                         : stations_between(out.grid_y, p.y, q.y);
      out.counts[r].push_back(std::max<std::uint32_t>(1, c));
      out.total += out.counts[r].back();
    }
  }
  if (out.total % 2 != 0) return subdivide_boundary(polygon, a);  // cannot happen; stay safe
  return out;
}

BoundaryCounts subdivide_boundary(const geometry::Polygon& polygon, double a) {
  if (!(a > 0.0) || !std::isfinite(a))
    throw std::invalid_argument("subdivide_boundary: a must be > 0");
  const auto rings = rings_of(polygon);
  BoundaryCounts out;
  out.counts.resize(rings.size());
  // The longest edge over all rings; strict > keeps the lowest ring and edge index on ties.
  std::size_t long_ring = 0, long_edge = 0;
  double long_len = -1.0;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const std::size_t n = rings[r]->points.size();
    out.counts[r].resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double len = edge_length(*rings[r], i);
      out.counts[r][i] = ordinary_count(len, a);
      if (len > long_len) long_len = len, long_ring = r, long_edge = i;
    }
  }
  std::uint64_t ordinary = 0;
  for (std::size_t r = 0; r < rings.size(); ++r)
    for (std::size_t i = 0; i < out.counts[r].size(); ++i)
      if (r != long_ring || i != long_edge) ordinary += out.counts[r][i];
  // The count nearest L/a of the parity that makes the total even (ties: the larger count).
  out.counts[long_ring][long_edge] = parity_chord_count(long_len, a, ordinary % 2 == 1 ? 1u : 2u);
  out.total = ordinary + out.counts[long_ring][long_edge];
  return out;
}

Dcel make_boundary_dcel(const geometry::Polygon& polygon, const BoundaryCounts& counts) {
  const auto rings = rings_of(polygon);
  if (counts.counts.size() != rings.size())
    throw std::invalid_argument("make_boundary_dcel: ring count mismatch");
  std::vector<std::vector<Point2>> pts(rings.size());
  std::vector<std::vector<std::uint32_t>> tags(rings.size());
  // Per subdivided point: (ring, input vertex or kNoTag, line id of the sub-edge it starts).
  struct PointInfo {
    std::uint32_t ring, input_vertex, line;
  };
  std::map<std::pair<double, double>, PointInfo> info;
  std::uint32_t line_base = 0;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const Ring& ring = *rings[r];
    const std::size_t n = ring.points.size();
    if (counts.counts[r].size() != n)
      throw std::invalid_argument("make_boundary_dcel: edge count mismatch");
    const auto lines = ring_line_ids(ring, line_base);
    line_base += std::uint32_t(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 p = ring.points[i], q = ring.points[(i + 1) % n];
      const std::uint32_t m = counts.counts[r][i];
      // Stations of an axis-parallel edge (plan_boundary), in the edge's direction.
      std::vector<double> st;
      const bool horizontal = p.y == q.y;
      const std::vector<double>& axis = horizontal ? counts.grid_x : counts.grid_y;
      if (!axis.empty() && (p.x == q.x || p.y == q.y)) {
        const double u = horizontal ? p.x : p.y, w = horizontal ? q.x : q.y;
        const auto lo = std::upper_bound(axis.begin(), axis.end(), std::min(u, w));
        const auto hi = std::lower_bound(axis.begin(), axis.end(), std::max(u, w));
        st.assign(lo, hi);
        if (u > w) std::reverse(st.begin(), st.end());
        if (st.size() + 1 != m) st.clear();  // counts not from plan_boundary: even spacing
      }
      const std::vector<double> frac = sub_node_fractions(ring, counts.counts[r], i);
      for (std::uint32_t k = 0; k < m; ++k) {
        const double t = k == 0 ? 0.0 : frac[k - 1];
        Point2 s = k == 0 ? p : Point2{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
        if (k > 0 && !st.empty()) s = horizontal ? Point2{st[k - 1], p.y} : Point2{p.x, st[k - 1]};
        pts[r].push_back(s);
        tags[r].push_back(ring.source_edge.empty() ? kNoTag : ring.source_edge[i]);
        const auto [it, fresh] =
            info.emplace(std::make_pair(s.x, s.y),
                         PointInfo{std::uint32_t(r), k == 0 ? std::uint32_t(i) : kNoTag, lines[i]});
        if (!fresh) {
          // Sub-nodes a apart that round to one double (a near the coordinates' precision), or
          // counts that do not fit the rings: refused, naming the place in the file's numbering.
          std::ostringstream msg;
          msg << geometry::ring_label(r) << " edge "
              << (ring.source_edge.empty() ? std::uint32_t(i) : ring.source_edge[i])
              << ": boundary subdivision point " << k << " of " << m << " at (" << s.x << ", "
              << s.y << ") coincides with another boundary point (the element size is too "
              << "small for the precision of the coordinates there)";
          throw geometry::InputError(msg.str());
        }
      }
    }
  }
  Dcel dcel = Dcel::from_rings(pts, tags);
  auto ring_attr = dcel.halfedge_attribute<std::uint32_t>(kRingAttribute, kNoTag);
  auto line_attr = dcel.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag);
  auto input_attr = dcel.node_attribute<std::uint32_t>(kInputVertexAttribute, kNoTag);
  for (std::uint32_t v = 0; v < dcel.node_capacity(); ++v) {
    const NodeId n{v};
    if (dcel.is_removed(n)) continue;
    const Point2 p = dcel.point(n);
    input_attr[n] = info.at({p.x, p.y}).input_vertex;
  }
  // Every half-edge is a boundary half-edge here; the one with the domain on its left starts the
  // sub-edge whose info its origin holds, and its twin gets the same ring and line.
  for (std::uint32_t h = 0; h < dcel.halfedge_capacity(); ++h) {
    const HalfedgeId he{h};
    if (dcel.is_removed(he) || dcel.face_of(he) == kOuter) continue;
    const Point2 p = dcel.point(dcel.origin(he));
    const PointInfo& pi = info.at({p.x, p.y});
    ring_attr[he] = ring_attr[dcel.twin(he)] = pi.ring;
    line_attr[he] = line_attr[dcel.twin(he)] = pi.line;
  }
  return dcel;
}

}  // namespace quadra::mesh
