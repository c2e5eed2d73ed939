// Facing boundary walls with matching counts (docs/algorithms.md §3, "Matching walls").
//
// The boundary is subdivided edge by edge before anything knows which walls face each other.
// Across a corridor (spiral, a fjord) the outer wall is longer than the inner one, so the
// pieces between the cross chords get unequal wall counts, and every difference of two is a
// transition: an irregular cluster. Added here, the sub-edges of the shorter wall are shorter
// (down to 0.6·a), and the piece can be one grid.
#include "mesh/wall_counts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>
#include <vector>

#include "mesh/boundary_subdivision.hpp"
#include "mesh/chord.hpp"
#include "mesh/face_shape.hpp"

namespace quadra::mesh {
namespace {

/// No run's sub-edges are made shorter than this many times a.
constexpr double kMinWallSegment = 0.6;

/// Summed scaled-Jacobian loss of one transition (an irregular pair and the quads around it):
/// spiral at 1e5 quads lost 738 over 102 512 quads with about 670 such pairs, 205 without them.
constexpr double kTransitionLoss = 1.0;

/// Consecutive sub-edges of a wall between two fixed nodes, on one input edge.
struct Run {
  std::vector<HalfedgeId> edges;  ///< in the face's cycle order
  Point2 from, to;                ///< the fixed end nodes' positions
  std::uint32_t extra = 0;        ///< sub-edges to add
  [[nodiscard]] double length() const { return std::hypot(to.x - from.x, to.y - from.y); }
};

bool all_axis_parallel(const Dcel& dcel) {
  for (std::uint32_t k = 0; k < dcel.halfedge_capacity(); ++k) {
    const HalfedgeId h{k};
    if (dcel.is_removed(h) || dcel.face_of(h) != kOuter) continue;
    const Point2 p = dcel.point(dcel.origin(h)), q = dcel.point(dcel.target(h));
    if (p.x != q.x && p.y != q.y) return false;
  }
  return true;
}

class WallMatcher {
 public:
  WallMatcher(Dcel& dcel, double a)
      : d_(dcel),
        a_(a),
        input_(dcel.node_attribute<std::uint32_t>(kInputVertexAttribute, kNoTag)),
        line_(dcel.halfedge_attribute<std::uint32_t>(kLineAttribute, kNoTag)) {}

  void match(FaceId f) {
    const FaceShape s = face_shape(d_, f);
    if (s.corners.size() != 4) return;
    const std::uint32_t n = s.size();
    std::uint32_t count[4];
    bool wall[4];
    for (int q = 0; q < 4; ++q) {
      const std::uint32_t from = s.corners[q], to = s.corners[(q + 1) % 4];
      count[q] = (to + n - from) % n;
      wall[q] = is_wall(s, from, count[q]);
    }
    for (int q = 0; q < 2; ++q) {
      if (!wall[q] || !wall[q + 2]) continue;
      const int fewer = count[q] < count[q + 2] ? q : q + 2, more = fewer == q ? q + 2 : q;
      if (count[more] < count[fewer] + 2) continue;
      add_to_wall(s, s.corners[fewer], count[fewer], count[more] - count[fewer]);
      return;  // the shape has changed; one pair per face (the other pair is rarely both walls)
    }
  }

 private:
  [[nodiscard]] bool is_wall(const FaceShape& s, std::uint32_t from, std::uint32_t len) const {
    for (std::uint32_t k = 0; k < len; ++k)
      if (d_.face_of(d_.twin(s.halfedges[(from + k) % s.size()])) != kOuter) return false;
    return true;
  }

  /// Whether one grid over the face (its corners' angle errors spread over every quad by the
  /// transfinite fill) loses less than the extra / 2 transitions it saves, each an irregular
  /// pair that costs about kTransitionLoss of summed scaled Jacobian. The grid's loss is about
  /// the face's quads (area / a²) times mean(δ²) / 4, δ the corners' deviations from 90° in
  /// radians (measured: 0.0017 per quad on the 0.5 × 0.55 slanted trapezoid, whose corners are
  /// 90, 90, 84.3, 95.7; 0.0025 on the spiral's pieces, ±7° at the corners).
  [[nodiscard]] bool worth_a_grid(const FaceShape& s, std::uint32_t extra) const {
    double mean_square = 0.0;
    for (const std::uint32_t c : s.corners) {
      const double delta = (s.angle[c] - 90.0) * (std::numbers::pi / 180.0);
      mean_square += 0.25 * delta * delta;
    }
    const double quads = std::abs(s.area) / (a_ * a_);
    return quads * mean_square / 4.0 < kTransitionLoss * 0.5 * double(extra);
  }

  /// Node between half-edges in and out of one wall stays where it is.
  [[nodiscard]] bool fixed(HalfedgeId in, HalfedgeId out) const {
    return input_[d_.origin(out)] != kNoTag || d_.boundary_tag(in) != d_.boundary_tag(out) ||
           line_[in] != line_[out];
  }

  /// Adds up to `wanted` sub-edges (an even number) to the wall of `len` sub-edges from cycle
  /// index `from`, each to the run whose sub-edges would be longest after it, and none that
  /// would make a run's sub-edges shorter than kMinWallSegment·a (nor, near the coordinates'
  /// precision, than the chord clearance).
  void add_to_wall(const FaceShape& s, std::uint32_t from, std::uint32_t len,
                   std::uint32_t wanted) {
    std::vector<Run> runs;
    double magnitude = 0.0;
    for (std::uint32_t k = 0; k < len; ++k) {
      const HalfedgeId h = s.halfedges[(from + k) % s.size()];
      if (k == 0 || fixed(runs.back().edges.back(), h)) {
        runs.push_back(Run{{}, d_.point(d_.origin(h)), {}, 0});
      }
      runs.back().edges.push_back(h);
      runs.back().to = d_.point(d_.target(h));
      magnitude = std::max({magnitude, std::abs(runs.back().to.x), std::abs(runs.back().to.y)});
    }
    const double shortest = std::max(kMinWallSegment * a_, chord_clearance(a_, magnitude));
    // The sub-edge length of run r after one more.
    auto after_one = [&](std::size_t r) {
      return runs[r].length() / double(runs[r].edges.size() + runs[r].extra + 1);
    };
    auto less = [&](std::size_t x, std::size_t y) {
      const double kx = after_one(x), ky = after_one(y);
      return kx < ky || (kx == ky && x > y);  // ties: the first run
    };
    std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(less)> heap(less);
    for (std::size_t r = 0; r < runs.size(); ++r) heap.push(r);
    std::uint32_t extra = 0;
    std::size_t last = 0;
    while (extra < wanted && after_one(heap.top()) >= shortest) {
      last = heap.top();
      heap.pop();
      ++runs[last].extra, ++extra;
      heap.push(last);
    }
    if (extra % 2 != 0) --runs[last].extra, --extra;  // the face stays even
    if (extra == 0 || !worth_a_grid(s, extra)) return;
    for (Run& r : runs)
      if (r.extra > 0) respace(r);
  }

  /// Inserts r.extra nodes on the run's last sub-edge, then spaces all its nodes evenly
  /// between its fixed ends.
  void respace(const Run& r) {
    HalfedgeId tail = r.edges.back();
    const Point2 p = d_.point(d_.origin(tail)), q = d_.point(d_.target(tail));
    for (std::uint32_t k = 1; k <= r.extra; ++k) {  // in order along the sub-edge, distinct
      const double t = double(k) / double(r.extra + 1);
      tail = d_.split_edge(tail, {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
    const std::uint32_t total = std::uint32_t(r.edges.size()) + r.extra;
    HalfedgeId x = r.edges.front();
    for (std::uint32_t k = 1; k < total; ++k) {
      x = d_.next(x);
      const double t = double(k) / double(total);
      d_.set_point(d_.origin(x),
                   {r.from.x + t * (r.to.x - r.from.x), r.from.y + t * (r.to.y - r.from.y)});
    }
  }

  Dcel& d_;
  double a_;
  Attribute<NodeId, std::uint32_t> input_;
  Attribute<HalfedgeId, std::uint32_t> line_;
};

}  // namespace

void match_wall_counts(Dcel& dcel, double a) {
  if (all_axis_parallel(dcel)) return;
  WallMatcher matcher(dcel, a);
  const std::uint32_t faces = dcel.face_capacity();
  for (std::uint32_t k = 0; k < faces; ++k)
    if (!dcel.is_removed(FaceId(k))) matcher.match(FaceId(k));
}

}  // namespace quadra::mesh
