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
  /// Interval assignment of an orthogonal polygon (plan_boundary): the sorted station values on
  /// the x and y axes. When non-empty, the sub-nodes of a horizontal (vertical) edge are exactly
  /// the stations strictly between its ends; empty = even spacing along every edge.
  std::vector<double> grid_x, grid_y;
};

/// Every edge of length L gets n = max(1, round(L/a)) sub-edges except the longest edge over
/// all rings, which gets the count nearest L/a whose parity makes the total even.
/// Inputs: polygon (validated), a > 0 (polygon units). Output: counts per ring and edge.
BoundaryCounts subdivide_boundary(const geometry::Polygon& polygon, double a);

/// Interval assignment before decomposition (DESIGN §6, "where quality comes from"). For an
/// orthogonal polygon (every edge of every ring horizontal or vertical, exactly), the distinct
/// vertex x values x_0 < … < x_k cut the x axis into gaps; gap i gets g_i = max(1, round(Δx_i/a))
/// equal intervals (the stations), and likewise on y. Every edge gets the stations it spans, so
/// any axis-parallel chord between vertices' lines crosses the same stations as the opposite
/// side: the rectangles of the decomposition have equal opposite counts and are filled as
/// perfect grids. The total is even (every closed rectilinear loop crosses each interval an even
/// number of times). Any other polygon: subdivide_boundary. Inputs: validated polygon, a > 0.
BoundaryCounts plan_boundary(const geometry::Polygon& polygon, double a);

/// The initial mesh: one bounded face (outer ring subdivided as counted, holes as inner
/// cycles), every sub-node placed evenly along its edge (or at the stations of counts.grid_x /
/// grid_y, see plan_boundary), except at a needle tip (a convex corner under kNeedleDeg): there
/// the longer side's first nodes from the tip sit at the distances of the shorter side's, so that
/// the needle's rungs meet both sides square (docs/algorithms.md §1). Boundary tags = the file edge index
/// (Ring::source_edge), ring attribute as kRingAttribute, input vertices marked.
Dcel make_boundary_dcel(const geometry::Polygon& polygon, const BoundaryCounts& counts);

}  // namespace quadra::mesh
