#pragma once
// Quad quality (Verdict definitions, DESIGN §7), per quad and summarized over a mesh.
//
// The definitions are those of the independent checker tests/tools/meshcheck.py, which is the
// reference: the numbers here equal its numbers (to rounding) on the same mesh.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "geometry/point.hpp"
#include "mesh/quad_mesh.hpp"

namespace quadra::mesh {

/// Quality of one quad. All angles in degrees; area in polygon units squared.
struct QuadQuality {
  /// Verdict scaled Jacobian: min over the 4 corners of cross(e1, e2) / (|e1| |e2|), where e1
  /// runs to the next corner and e2 to the previous one; 1 for a rectangle, <= 0 when a corner
  /// is >= 180° (non-convex or inverted); -1 when a corner has a zero-length edge.
  double scaled_jacobian = 0.0;
  /// Smallest interior angle, degrees in [0, 360): atan2(cross, dot) of each corner, mod 360.
  double min_angle = 0.0;
  /// Largest interior angle, degrees in [0, 360).
  double max_angle = 0.0;
  /// Edge ratio (= DESIGN's aspect ratio): longest / shortest of the 4 edges, >= 1; +inf if an
  /// edge has zero length.
  double edge_ratio = 0.0;
  /// Gmsh's eta = 1 - max over corners |90° - angle| / 90°; 1 for a rectangle, <= 0 at 180°.
  double eta = 0.0;
  /// Signed area (shoelace), positive for a counter-clockwise quad.
  double area = 0.0;
};

/// Quality of one quad given its 4 corners in order (counter-clockwise for a valid quad).
/// Input: corners, 4 points. Output: the metrics of QuadQuality.
[[nodiscard]] QuadQuality quad_quality(const std::array<geometry::Point2, 4>& corners);

/// Per-quad quality of a mesh. Input: mesh (N nodes, M quads). Output: M entries, one per quad,
/// in mesh order. As meshcheck does, the orientation is global: if the quads' signed areas sum
/// to a negative number, every quad is read in reverse order (then a single flipped quad in a
/// counter-clockwise mesh shows up with a negative scaled Jacobian).
[[nodiscard]] std::vector<QuadQuality> quad_qualities(const QuadMesh& mesh);

/// numpy.percentile(values, q) with the default 'linear' method: sorted v, index (n-1)·q/100,
/// linear interpolation between its neighbours (numpy's _lerp rounding). Input: values (any
/// order, n >= 1), q in [0, 100]. Output: the percentile; NaN when values is empty.
[[nodiscard]] double percentile(std::vector<double> values, double q);

/// A histogram on fixed bin edges: counts[i] holds values in [edges[i], edges[i+1]) (the last
/// bin also holds values equal to its upper edge), below/above count values outside.
struct Histogram {
  std::vector<double> edges;          ///< K + 1 increasing bin edges
  std::vector<std::uint64_t> counts;  ///< K bin counts
  std::uint64_t below = 0;            ///< values < edges.front() (or NaN)
  std::uint64_t above = 0;            ///< values > edges.back()
};

/// Builds a histogram of values on the given edges (K + 1 increasing edges, K >= 1).
[[nodiscard]] Histogram make_histogram(const std::vector<double>& values,
                                       std::vector<double> edges);

/// Summary of one metric over the quads of a mesh (all NaN, count 0, for a mesh without quads).
struct MetricSummary {
  std::size_t count = 0;  ///< number of quads summarized
  double min = 0.0;       ///< smallest value
  double mean = 0.0;      ///< arithmetic mean
  double p01 = 0.0;       ///< 1st percentile (numpy.percentile, linear)
  double max = 0.0;       ///< largest value
  Histogram histogram;    ///< fixed bins, see the edges of each metric in mesh_quality
};

/// Summarizes values (any order) with the given histogram edges.
[[nodiscard]] MetricSummary summarize(const std::vector<double>& values,
                                      std::vector<double> histogram_edges);

/// Mesh-level quality report.
struct QualityReport {
  std::size_t nodes = 0;     ///< nodes in the mesh (used or not)
  std::size_t quads = 0;     ///< quads summarized
  std::size_t inverted = 0;  ///< quads with signed area <= 0 (against the global orientation)
  /// Invalid quads: a corner with cross(e1, e2) <= 0, i.e. non-convex, degenerate or inverted
  /// (meshcheck's "nonconvex"; scaled Jacobian <= 0).
  std::size_t invalid = 0;
  std::size_t sj_below_0_3 = 0;   ///< quads with scaled Jacobian < 0.3
  double angles_in_45_135 = 0.0;  ///< share of quads whose 4 angles all lie in [45°, 135°]
  MetricSummary scaled_jacobian;  ///< bins: 20 of width 0.1 on [-1, 1]
  MetricSummary min_angle;        ///< per-quad min angle, degrees; bins: 10° on [0, 180]
  MetricSummary max_angle;        ///< per-quad max angle, degrees; bins: 10° on [0, 360]
  MetricSummary edge_ratio;       ///< bins: 1, 1.1, 1.25, 1.5, 2, 3, 5, 10, 100
  MetricSummary eta;              ///< bins: 10 of width 0.1 on [0, 1]
  MetricSummary area;             ///< signed area; bins: area / mean area at 0, .25, .5, .75,
                                  ///< 1, 1.5, 2, 4, inf (times this mesh's mean area)
  /// Interior nodes: nodes used by a quad and not on a boundary edge, where a boundary edge is
  /// an edge used by exactly one quad (meshcheck's definition; for a mesh from to_quad_mesh
  /// these are exactly the boundary segments).
  std::size_t interior_nodes = 0;
  std::size_t irregular_nodes = 0;  ///< interior nodes whose valence (number of edges) != 4
  double irregular_fraction = 0.0;  ///< irregular_nodes / interior_nodes (0 without interior)
  std::map<std::uint32_t, std::size_t> valence_histogram;  ///< valence -> interior node count
};

/// Interior-node topology of a mesh's elements, as meshcheck defines it: the edges are the
/// distinct element edges, a boundary edge is used by exactly one element, an interior node is
/// used by an element and on no boundary edge, its valence is its number of distinct edges.
struct NodeTopology {
  std::size_t interior_nodes = 0;   ///< interior nodes
  std::size_t irregular_nodes = 0;  ///< interior nodes whose valence != 4
  double irregular_fraction = 0.0;  ///< irregular_nodes / interior_nodes (0 without interior)
  std::map<std::uint32_t, std::size_t> valence_histogram;  ///< valence -> interior node count
};

/// Topology of quads and triangles over nodes 0 … nodes - 1 (the one code behind
/// mesh_quality and mixed_mesh_quality). Input: node indices < nodes (not checked).
[[nodiscard]] NodeTopology node_topology(std::size_t nodes,
                                         std::span<const std::array<std::uint32_t, 4>> quads,
                                         std::span<const std::array<std::uint32_t, 3>> triangles);

/// Quality report of a mesh. Input: mesh (N nodes, M quads, node indices < N). Output: the
/// summaries of QualityReport. Throws std::out_of_range if a quad refers to a missing node.
[[nodiscard]] QualityReport mesh_quality(const QuadMesh& mesh);

}  // namespace quadra::mesh
