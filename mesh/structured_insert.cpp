// Structured grids straight into the DCEL: row chords, then columns (see structured_fill.hpp).
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/structured_fill.hpp"

namespace quadra::mesh {

namespace {

/// Grid node (i, j), 0 <= i <= n, 0 <= j <= m, as plan point indices, read back from the quads
/// that structured_plan lays out row by row: quad (i, j) = {(i,j), (i+1,j), (i+1,j+1), (i,j+1)}.
class GridIds {
 public:
  GridIds(const FillPlan& plan, std::size_t n, std::size_t m) : plan_(plan), n_(n), m_(m) {
    if (plan.quads.size() != n * m)
      throw std::logic_error("insert_structured_plan: " + std::to_string(plan.quads.size()) +
                             " quads, expected " + std::to_string(n * m));
  }
  [[nodiscard]] std::uint32_t operator()(std::size_t i, std::size_t j) const {
    const std::size_t qi = i < n_ ? i : n_ - 1, qj = j < m_ ? j : m_ - 1;
    const auto& q = plan_.quads[qj * n_ + qi];
    const int corner = (i < n_ ? 0 : 1) + (j < m_ ? 0 : (i < n_ ? 3 : 1));
    return q[corner];  // 0: (i,j), 1: (i+1,j), 2: (i+1,j+1), 3: (i,j+1)
  }

 private:
  const FillPlan& plan_;
  std::size_t n_, m_;
};

}  // namespace

void insert_structured_plan(Dcel& dcel, FaceId f, const FillPlan& plan, std::size_t n,
                            std::size_t m) {
  const std::vector<HalfedgeId> hes = dcel.face_halfedges(f);  // hes[k] leaves plan point k
  const GridIds id(plan, n, m);
  // Exactly what the grid adds: (n-1)(m-1) nodes, n(m-1) + m(n-1) edges, nm - 1 faces.
  const FillGrowth g = structured_growth(n, m);
  dcel.reserve_more(g.nodes, g.halfedges, g.faces);
  // right[j * n + i]: the half-edge leaving grid node (i, j) going right (+i), rows j < m; row
  // j is the bottom of strip j and, twinned, the top of strip j - 1. One flat array (peak
  // memory of a 1e6-quad grid), filled as the chords go in.
  std::vector<HalfedgeId> right(n * m);
  for (std::size_t i = 0; i < n; ++i) right[i] = hes[id(i, 0)];
  std::vector<FaceId> strips(m);
  FaceId rest = f;
  for (std::size_t j = 1; j < m; ++j) {
    // Chord from the left side's node (0, j) to the right side's node (n, j): the strip below
    // becomes the new face, the rest of the face keeps f's id.
    const HalfedgeId up_right = hes[id(n, j)], down_left = hes[id(0, j)];
    strips[j - 1] = dcel.split_face(rest, up_right, down_left);
    HalfedgeId h = dcel.prev(up_right);  // (0, j) -> (n, j), on the rest's side
    HalfedgeId* row = right.data() + j * n;
    for (std::size_t i = 1; i < n; ++i) {
      row[i - 1] = h;
      h = dcel.split_edge(h, plan.points[id(i, j)]);
    }
    row[n - 1] = h;
  }
  strips[m - 1] = rest;
  // Columns, right to left: each split cuts off one quad as the new face, O(1) relabelling.
  for (std::size_t j = 0; j < m; ++j) {
    const HalfedgeId* bottom = right.data() + j * n;
    const HalfedgeId* top = j + 1 < m ? right.data() + (j + 1) * n : nullptr;
    for (std::size_t i = n - 1; i >= 1; --i) {
      const HalfedgeId top_left = top ? dcel.twin(top[i - 1]) : hes[id(i, m)];
      dcel.split_face(strips[j], top_left, bottom[i]);
    }
  }
}

}  // namespace quadra::mesh
