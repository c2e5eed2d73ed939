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
  // Half-edges leaving grid node i of the current row bottom, going right (+i).
  std::vector<HalfedgeId> bottom(n);
  for (std::size_t i = 0; i < n; ++i) bottom[i] = hes[id(i, 0)];
  struct Strip {
    FaceId face;
    std::vector<HalfedgeId> bottom;  // leaving node i going right, i = 0..n-1
    std::vector<HalfedgeId> row;     // the chord above, leaving node i going right (empty: top)
  };
  std::vector<Strip> strips;
  FaceId rest = f;
  for (std::size_t j = 1; j < m; ++j) {
    // Chord from the left side's node (0, j) to the right side's node (n, j): the strip below
    // becomes the new face, the rest of the face keeps f's id.
    const HalfedgeId up_right = hes[id(n, j)], down_left = hes[id(0, j)];
    const FaceId strip = dcel.split_face(rest, up_right, down_left);
    HalfedgeId h = dcel.prev(up_right);  // (0, j) -> (n, j), on the rest's side
    std::vector<HalfedgeId> row(n);
    for (std::size_t i = 1; i < n; ++i) {
      row[i - 1] = h;
      h = dcel.split_edge(h, plan.points[id(i, j)]);
    }
    row[n - 1] = h;
    strips.push_back({strip, bottom, row});
    bottom = row;
  }
  strips.push_back({rest, bottom, {}});
  // Columns, right to left: each split cuts off one quad as the new face, O(1) relabelling.
  for (const Strip& s : strips) {
    for (std::size_t i = n - 1; i >= 1; --i) {
      const HalfedgeId top_left = s.row.empty() ? hes[id(i, m)] : dcel.twin(s.row[i - 1]);
      dcel.split_face(s.face, top_left, s.bottom[i]);
    }
  }
}

}  // namespace quadra::mesh
