// Quality of quad + triangle meshes (meshcheck's definitions).
#include "mesh/mixed_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadra::mesh {
namespace {

/// Smallest angle of triangle (a, b, c), degrees.
double triangle_min_angle(const geometry::Point2& a, const geometry::Point2& b,
                          const geometry::Point2& c) {
  const geometry::Point2 p[3] = {a, b, c};
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const geometry::Point2& o = p[i];
    const geometry::Point2& n = p[(i + 1) % 3];
    const geometry::Point2& v = p[(i + 2) % 3];
    const double e1x = n.x - o.x, e1y = n.y - o.y, e2x = v.x - o.x, e2y = v.y - o.y;
    const double ang = std::atan2(std::abs(e1x * e2y - e1y * e2x), e1x * e2x + e1y * e2y);
    best = std::min(best, ang * (180.0 / std::numbers::pi));
  }
  return best;
}

}  // namespace

MixedQualityReport mixed_mesh_quality(const MixedMesh& mesh) {
  MixedQualityReport r;
  const std::size_t n = mesh.nodes.size();
  for (const auto& t : mesh.triangles)
    for (std::uint32_t v : t)
      if (v >= n)
        throw std::out_of_range("mixed_mesh_quality: a triangle refers to node " +
                                std::to_string(v) + " of " + std::to_string(n));
  QuadMesh quads{mesh.nodes, mesh.quads, {}};
  r.quads = mesh_quality(quads);

  r.triangles = mesh.triangles.size();
  r.triangle_min_angle = mesh.triangles.empty() ? std::numeric_limits<double>::quiet_NaN()
                                                : std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const auto &a = mesh.nodes[t[0]], &b = mesh.nodes[t[1]], &c = mesh.nodes[t[2]];
    const double area2 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (!(area2 > 0.0)) ++r.inverted_triangles;
    r.triangle_min_angle = std::min(r.triangle_min_angle, triangle_min_angle(a, b, c));
  }
  r.invalid = r.quads.invalid + r.inverted_triangles;

  // Topology over all elements, as meshcheck (the code of mesh_quality, triangles included).
  const NodeTopology topology = node_topology(n, mesh.quads, mesh.triangles);
  r.interior_nodes = topology.interior_nodes;
  r.irregular_nodes = topology.irregular_nodes;
  r.irregular_fraction = topology.irregular_fraction;
  return r;
}

}  // namespace quadra::mesh
