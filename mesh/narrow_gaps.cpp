// check_narrow_gaps: every vertex against the edges near it, through a Boost.Geometry rtree.
#include "mesh/narrow_gaps.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "geometry/input_error.hpp"
#include "geometry/precision.hpp"
#include "geometry/validate.hpp"

namespace quadra::mesh {

namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;

/// An edge of the polygon: ring r, from vertex i to vertex i + 1.
struct Edge {
  std::uint32_t ring = 0, i = 0;
};

/// Least gap allowed at p: kMinUlpsGap ulps of its largest coordinate.
double gap_at(geometry::Point2 p) {
  return kMinUlpsGap * geometry::ulp(std::max(std::abs(p.x), std::abs(p.y)));
}

/// Distance from p to the segment a–b (doubles).
double distance_to_segment(geometry::Point2 p, geometry::Point2 a, geometry::Point2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
  double t = len2 > 0.0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * ex), p.y - (a.y + t * ey));
}

/// Distance from o along the unit direction (dx, dy) to the segment a–b, or infinity if the ray
/// misses it (doubles: a figure for a refusal, not a predicate).
double ray_distance(geometry::Point2 o, double dx, double dy, geometry::Point2 a,
                    geometry::Point2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y, den = dx * ey - dy * ex;
  if (den == 0.0) return INFINITY;
  const double wx = a.x - o.x, wy = a.y - o.y;
  const double t = (wx * ey - wy * ex) / den, s = (wx * dy - wy * dx) / den;
  return t >= 0.0 && s >= 0.0 && s <= 1.0 ? t : INFINITY;
}

/// The slit at vertex i of pts (counter-clockwise about the interior) with its edges' lengths
/// and sin φ, if the corner is reflex by over 270°.
struct Slit {
  double dx = 0.0, dy = 0.0;  ///< unit bisector, into the interior
  double reach = 0.0;         ///< min(a, incident edges): how far a chord from the end goes
  double sine = 0.0;          ///< sin φ of the slit angle φ
};

std::optional<Slit> slit_at(const std::vector<geometry::Point2>& pts, std::uint32_t i, double a) {
  const std::size_t n = pts.size();
  const auto &p = pts[(i + n - 1) % n], &v = pts[i], &q = pts[(i + 1) % n];
  const double ux = p.x - v.x, uy = p.y - v.y, wx = q.x - v.x, wy = q.y - v.y;
  const double lu = std::hypot(ux, uy), lw = std::hypot(wx, wy);
  if (!(lu > 0.0) || !(lw > 0.0)) return std::nullopt;
  const double sine = (uy * wx - ux * wy) / (lu * lw);
  if (!(sine < 0.0) || ux * wx + uy * wy <= 0.0) return std::nullopt;  // not a slit
  const double bx = -(ux / lu + wx / lw), by = -(uy / lu + wy / lw), lb = std::hypot(bx, by);
  if (!(lb > 0.0)) return std::nullopt;
  return Slit{bx / lb, by / lb, std::min({a, lu, lw}), -sine};
}

}  // namespace

void check_narrow_gaps(const geometry::Polygon& polygon, double a) {
  std::vector<const geometry::Ring*> rings{&polygon.outer};
  for (const auto& h : polygon.holes) rings.push_back(&h);
  std::vector<std::pair<BBox, std::uint32_t>> boxes;
  std::vector<Edge> edges;
  for (std::uint32_t r = 0; r < rings.size(); ++r) {
    const auto& pts = rings[r]->points;
    for (std::uint32_t i = 0; i < pts.size(); ++i) {
      const auto a = pts[i], b = pts[(i + 1) % pts.size()];
      const double g = std::max(gap_at(a), gap_at(b));
      boxes.push_back({BBox(BPoint(std::min(a.x, b.x) - g, std::min(a.y, b.y) - g),
                            BPoint(std::max(a.x, b.x) + g, std::max(a.y, b.y) + g)),
                       std::uint32_t(edges.size())});
      edges.push_back({r, i});
    }
  }
  const bgi::rtree<std::pair<BBox, std::uint32_t>, bgi::quadratic<16>> tree(boxes);
  std::vector<std::pair<BBox, std::uint32_t>> near, ahead;
  auto check_slit_end = [&](std::uint32_t r, std::uint32_t i) {
    const auto& pts = rings[r]->points;
    const std::optional<Slit> slit = slit_at(pts, i, a);
    if (!slit) return;
    const geometry::Point2 v = pts[i];
    const geometry::Point2 far{v.x + slit->reach * slit->dx, v.y + slit->reach * slit->dy};
    ahead.clear();
    tree.query(bgi::intersects(BBox(BPoint(std::min(v.x, far.x), std::min(v.y, far.y)),
                                    BPoint(std::max(v.x, far.x), std::max(v.y, far.y)))),
               std::back_inserter(ahead));
    double nearest = slit->reach, incidence = 1.0;
    Edge hit{};
    for (const auto& [box, k] : ahead) {
      const Edge e = edges[k];
      const auto& q = rings[e.ring]->points;
      const std::uint32_t j = e.i, j1 = (e.i + 1) % std::uint32_t(q.size());
      if (e.ring == r && (j == i || j1 == i)) continue;  // an edge at the slit's end
      const double d = ray_distance(v, slit->dx, slit->dy, q[j], q[j1]);
      if (d < nearest) {
        // The cone's footprint along an edge met at angle β is D·sin φ / sin β.
        const double ex = q[j1].x - q[j].x, ey = q[j1].y - q[j].y, le = std::hypot(ex, ey);
        nearest = d, hit = e, incidence = std::abs(slit->dx * ey - slit->dy * ex) / le;
      }
    }
    const double ulp = geometry::ulp(std::max(std::abs(v.x), std::abs(v.y)));
    const double footprint = nearest * slit->sine / std::max(incidence, 1e-300);
    if (nearest >= slit->reach || footprint >= kMinUlpsAtSlit * ulp) return;
    std::ostringstream msg;
    msg.precision(17);
    msg << geometry::ring_label(r) << " vertex " << rings[r]->source_vertex[i] << " at (" << v.x
        << ", " << v.y << "): its reflex corner, a slit of ";
    msg.precision(3);
    msg << std::asin(std::min(1.0, slit->sine)) * 180.0 / std::numbers::pi << " degrees, ends "
        << nearest << " (" << nearest / ulp << " ulps) from " << geometry::ring_label(hit.ring)
        << " edge " << rings[hit.ring]->source_edge[hit.i]
        << ": a chord from its end must lie within the slit's angle of its bisector, which is "
        << footprint / ulp << " ulps wide at that edge, below " << kMinUlpsAtSlit
        << "; move the polygon nearer the origin or the slit's end away from the edge";
    throw geometry::InputError(msg.str());
  };
  for (std::uint32_t r = 0; r < rings.size(); ++r) {
    const auto& pts = rings[r]->points;
    const std::uint32_t n = std::uint32_t(pts.size());
    for (std::uint32_t i = 0; i < n; ++i) {
      const geometry::Point2 p = pts[i];
      const double g = gap_at(p);
      near.clear();
      tree.query(bgi::intersects(BPoint(p.x, p.y)), std::back_inserter(near));
      for (const auto& [box, k] : near) {
        const Edge e = edges[k];
        const auto& q = rings[e.ring]->points;
        const std::uint32_t j = e.i, j1 = (e.i + 1) % std::uint32_t(q.size());
        if (e.ring == r && (j == i || j1 == i)) continue;  // an edge at p
        const double d = distance_to_segment(p, q[j], q[j1]);
        if (!(d < g)) continue;
        std::ostringstream msg;
        msg.precision(17);
        msg << geometry::ring_label(r) << " vertex " << rings[r]->source_vertex[i] << " at (" << p.x
            << ", " << p.y << ") is ";
        msg.precision(3);
        msg << d / (g / kMinUlpsGap) << " ulps (" << g / kMinUlpsGap << ") from "
            << geometry::ring_label(e.ring) << " edge " << rings[e.ring]->source_edge[j]
            << ", closer than " << kMinUlpsGap
            << ": at the precision of the coordinates nothing fits between them; move the "
               "polygon nearer the origin or the vertex away from the edge";
        throw geometry::InputError(msg.str());
      }
      check_slit_end(r, i);
    }
  }
}

}  // namespace quadra::mesh
