// check_narrow_gaps: every vertex against the edges near it, through a Boost.Geometry rtree.
#include "mesh/narrow_gaps.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

}  // namespace

void check_narrow_gaps(const geometry::Polygon& polygon) {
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
  std::vector<std::pair<BBox, std::uint32_t>> near;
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
    }
  }
}

}  // namespace quadra::mesh
