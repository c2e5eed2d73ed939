#pragma once
// Test support: a validated-looking Ring from points, numbered as if read from a file.
#include <cstdint>
#include <utility>
#include <vector>

#include "geometry/polygon.hpp"

namespace quadra::test {

/// A Ring whose vertex i and edge i are the file's vertex i and edge i.
inline geometry::Ring ring(std::vector<geometry::Point2> pts) {
  geometry::Ring r;
  r.points = std::move(pts);
  for (std::uint32_t i = 0; i < r.points.size(); ++i)
    r.source_vertex.push_back(i), r.source_edge.push_back(i);
  return r;
}

}  // namespace quadra::test
