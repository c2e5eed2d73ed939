#pragma once
// Stage 1: boundary subdivision with even parity (DESIGN §4).
#include <cstdint>
#include <vector>

#include "geometry/polygon.hpp"
#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// Name of the Dcel half-edge attribute (uint32) holding the ring of a boundary half-edge:
/// 0 = outer ring, h + 1 = hole h; kNoTag on interior half-edges.
inline constexpr const char* kRingAttribute = "ring";
/// Name of the Dcel node attribute (uint32) holding, for nodes that are input vertices, the
/// vertex index in its ring's validated order; kNoTag for Steiner nodes.
inline constexpr const char* kInputVertexAttribute = "input_vertex";

/// Sub-edge counts: counts[r][i] = number of sub-edges of edge i (points[i] -> points[i+1]) of
/// ring r (0 = outer, h + 1 = hole h); the sum over all rings is even.
struct BoundaryCounts {
  std::vector<std::vector<std::uint32_t>> counts;  ///< per ring, per edge, >= 1
  std::uint64_t total = 0;                         ///< sum of all counts (even)
};

/// Every edge of length L gets n = max(1, round(L/a)) sub-edges except the longest edge over
/// all rings, which gets the count nearest L/a whose parity makes the total even.
/// Inputs: polygon (validated), a > 0 (polygon units). Output: counts per ring and edge.
BoundaryCounts subdivide_boundary(const geometry::Polygon& polygon, double a);

/// The initial mesh: one bounded face (outer ring subdivided as counted, holes as inner
/// cycles), every sub-node placed evenly along its edge. Boundary tags = the file edge index
/// (Ring::source_edge), ring attribute as kRingAttribute, input vertices marked.
Dcel make_boundary_dcel(const geometry::Polygon& polygon, const BoundaryCounts& counts);

}  // namespace quadra::mesh
