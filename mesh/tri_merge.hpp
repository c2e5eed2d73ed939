#pragma once
// The triangulate-and-merge baseline: adjacent triangles merged into strictly convex quads,
// greedily (best pairs first) or by a maximum-cardinality matching (Boost.Graph). Triangles that
// find no partner stay in the mesh: the "trapped" triangles the direct method avoids.
#include <array>
#include <cstddef>

#include "geometry/point.hpp"
#include "geometry/polygon.hpp"
#include "mesh/cgal_triangle_mesher.hpp"
#include "mesh/mixed_mesh.hpp"

namespace quadra::mesh {

/// How pairs of triangles are chosen.
enum class MergeMethod {
  greedy,    ///< candidate pairs sorted by cost, taken while both triangles are free
  matching,  ///< maximum-cardinality matching (Edmonds) grown from the greedy one: most quads
};

/// Default of the smallest scaled Jacobian a merged quad must exceed: corners between about
/// 11.5° and 168.5°. At 1e4 quads it removes the degenerate merges (scaled Jacobian down to
/// 1e-16: corners within rounding of 180° at CGAL's Steiner points, inside and on the boundary)
/// for 7–12 % more triangles left and 1–2 % fewer quads (docs/benchmarks.md, quadra bench).
inline constexpr double kDefaultMergeMinScaledJacobian = 0.2;

/// Cost of merging into the quad with corners q (CCW): max over corners |angle − 90°|, degrees
/// in [0, 90) for a strictly convex quad; 0 for a rectangle (= 90 · (1 − Gmsh's eta)).
[[nodiscard]] double merge_cost(const std::array<geometry::Point2, 4>& q);

/// Whether two triangles may become the quad with corners q (CCW): strictly convex (exact
/// orientation tests) and scaled Jacobian (mesh/quality) > min_scaled_jacobian.
[[nodiscard]] bool mergeable_quad(const std::array<geometry::Point2, 4>& q,
                                  double min_scaled_jacobian);

/// Merges pairs of adjacent triangles of mesh whose union is a strictly convex quad with scaled
/// Jacobian > min_scaled_jacobian (mergeable_quad), by method; the threshold applies before the
/// choice, to greedy and matching alike. Input: mesh with triangles (quads are kept as they
/// are), min_scaled_jacobian in [0, 1] (0: strict convexity alone, up to rounding). Output: the
/// same nodes and boundary, the merged quads (CCW) and the triangles left over. Throws
/// std::invalid_argument for a threshold outside [0, 1] or NaN.
[[nodiscard]] MixedMesh merge_triangles(
    const MixedMesh& mesh, MergeMethod method,
    double min_scaled_jacobian = kDefaultMergeMinScaledJacobian);

/// The whole baseline: triangulate_polygon(polygon, options), then merge_triangles.
[[nodiscard]] MixedMesh tri_merge_mesh(const geometry::Polygon& polygon,
                                       const TriangleMeshOptions& options, MergeMethod method,
                                       double min_scaled_jacobian = kDefaultMergeMinScaledJacobian);

}  // namespace quadra::mesh
