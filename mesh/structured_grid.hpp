#pragma once
// A structured nx × ny grid of quads on an axis-parallel rectangle, built through the DCEL's
// own operations (a reference mesh for tests, the FEM's convergence studies and benchmarks).
#include <cstdint>

#include "geometry/point.hpp"
#include "mesh/dcel.hpp"

namespace quadra::mesh {

/// Builds the grid: Dcel::from_rings of the rectangle's boundary subdivided into nx segments
/// along x and ny along y (counter-clockwise from lo), then ny - 1 horizontal chords by
/// split_face, each subdivided by split_edge into nx pieces, then nx - 1 split_face per row.
/// Inputs: lo, hi the lower-left and upper-right corners (hi.x > lo.x, hi.y > lo.y, polygon
/// units); nx, ny >= 1. Output: (nx + 1)(ny + 1) nodes, nx·ny quad faces; boundary tags = the
/// rectangle side: 0 bottom (y = lo.y), 1 right, 2 top, 3 left; node (i, j) at
/// lo + (i/nx, j/ny)·(hi - lo), with the corners and sides exactly at lo and hi. The "ring"
/// attribute is not created (all segments are on ring 0). Throws std::invalid_argument for
/// nx or ny = 0 or an empty/non-finite rectangle. O(nx·ny).
[[nodiscard]] Dcel structured_grid(geometry::Point2 lo, geometry::Point2 hi, std::uint32_t nx,
                                   std::uint32_t ny);

}  // namespace quadra::mesh
