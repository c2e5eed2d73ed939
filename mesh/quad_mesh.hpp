#pragma once
// The flat, exported form of a finished mesh: what io, quality and the FEM read.
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/point.hpp"

namespace quadra::mesh {

/// A boundary segment of a finished mesh: two node indices (domain on the left of a -> b) and
/// the input edge it lies on.
struct BoundarySegment {
  std::uint32_t a = 0;     ///< first node (0-based)
  std::uint32_t b = 0;     ///< second node (0-based)
  std::uint32_t ring = 0;  ///< 0 = outer ring, h + 1 = hole h
  std::uint32_t edge = 0;  ///< input edge index within that ring, in the file's own numbering
};

/// An all-quad mesh as flat arrays: nodes (x, y) and quads (4 node indices, counter-clockwise).
struct QuadMesh {
  std::vector<geometry::Point2> nodes;              ///< N nodes, polygon units
  std::vector<std::array<std::uint32_t, 4>> quads;  ///< M quads, CCW node indices
  std::vector<BoundarySegment> boundary;            ///< boundary segments, tagged by input edge
};

}  // namespace quadra::mesh
