// A structured grid built through from_rings, split_face and split_edge.
#include "mesh/structured_grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadra::mesh {
namespace {

// The half-edge leaving n whose face is f; O(degree).
HalfedgeId leaving_in(const Dcel& d, NodeId n, FaceId f) {
  HalfedgeId found;
  d.for_each_outgoing(n, [&](HalfedgeId h) {
    if (d.face_of(h) == f) found = h;
  });
  if (!found.valid())
    throw std::logic_error("structured_grid: node " + std::to_string(n.idx()) +
                           " has no half-edge in face " + std::to_string(f.idx()));
  return found;
}

}  // namespace

Dcel structured_grid(geometry::Point2 lo, geometry::Point2 hi, std::uint32_t nx, std::uint32_t ny) {
  if (nx == 0 || ny == 0) throw std::invalid_argument("structured_grid: nx and ny must be >= 1");
  if (!std::isfinite(lo.x) || !std::isfinite(lo.y) || !std::isfinite(hi.x) ||
      !std::isfinite(hi.y) || !(hi.x > lo.x) || !(hi.y > lo.y))
    throw std::invalid_argument("structured_grid: need a finite rectangle with hi > lo");

  auto coord = [](double a, double b, std::uint32_t i, std::uint32_t n) {
    if (i == 0) return a;
    if (i == n) return b;
    return a + (b - a) * (double(i) / double(n));
  };
  auto pt = [&](std::uint32_t i, std::uint32_t j) {
    return geometry::Point2{coord(lo.x, hi.x, i, nx), coord(lo.y, hi.y, j, ny)};
  };

  // The boundary ring, counter-clockwise from lo; ring position -> grid (i, j).
  std::vector<Point2> ring;
  std::vector<std::uint32_t> tags;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ij;
  auto add = [&](std::uint32_t i, std::uint32_t j, std::uint32_t side) {
    ring.push_back(pt(i, j));
    tags.push_back(side);
    ij.emplace_back(i, j);
  };
  for (std::uint32_t i = 0; i < nx; ++i) add(i, 0, 0);
  for (std::uint32_t j = 0; j < ny; ++j) add(nx, j, 1);
  for (std::uint32_t i = nx; i > 0; --i) add(i, ny, 2);
  for (std::uint32_t j = ny; j > 0; --j) add(0, j, 3);

  Dcel d = Dcel::from_rings({ring}, {tags});

  FaceId face;
  for (std::uint32_t f = 0; f < d.face_capacity() && !face.valid(); ++f)
    if (!d.is_removed(FaceId{f})) face = FaceId{f};
  if (!face.valid()) throw std::logic_error("structured_grid: from_rings made no face");

  std::vector<NodeId> id(std::size_t(nx + 1) * (ny + 1));
  auto at = [&](std::uint32_t i, std::uint32_t j) -> NodeId& {
    return id[std::size_t(j) * (nx + 1) + i];
  };
  {
    // Walk the face cycle from the node at lo; the k-th origin is ring position k.
    const std::vector<HalfedgeId> cycle = d.face_halfedges(face);
    std::size_t start = cycle.size();
    for (std::size_t k = 0; k < cycle.size(); ++k)
      if (d.point(d.origin(cycle[k])) == ring[0]) start = k;
    if (start == cycle.size() || cycle.size() != ring.size())
      throw std::logic_error("structured_grid: from_rings face does not match the ring");
    for (std::size_t k = 0; k < ring.size(); ++k)
      at(ij[k].first, ij[k].second) = d.origin(cycle[(start + k) % cycle.size()]);
  }

  // Horizontal chords: split off row j - 1 below the chord at height j, subdivide the chord.
  std::vector<FaceId> rows(ny);
  for (std::uint32_t j = 1; j < ny; ++j) {
    const HalfedgeId ei = leaving_in(d, at(nx, j), face);
    const HalfedgeId ej = leaving_in(d, at(0, j), face);
    rows[j - 1] = d.split_face(face, ei, ej);  // the new face is the part below the chord
    HalfedgeId h = d.twin(d.prev(ej));         // chord (0, j) -> (nx, j), in `face`
    for (std::uint32_t i = 1; i < nx; ++i) {
      h = d.split_edge(h, pt(i, j));
      at(i, j) = d.origin(h);
    }
  }
  rows[ny - 1] = face;

  // Vertical chords in each row: split off cell (i - 1, j) to the left of column i.
  for (std::uint32_t j = 0; j < ny; ++j) {
    const FaceId row = rows[j];
    for (std::uint32_t i = 1; i < nx; ++i) {
      const HalfedgeId ei = leaving_in(d, at(i, j), row);      // along the row's bottom
      const HalfedgeId ej = leaving_in(d, at(i, j + 1), row);  // along the row's top
      d.split_face(row, ei, ej);
    }
  }
  return d;
}

}  // namespace quadra::mesh
