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

/// New sub-edges of a wall are at least this many times a long (on average over its runs).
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

  /// Adds up to `wanted` (rounded down to even) sub-edges to the wall of `len` sub-edges from
  /// cycle index `from`, none shorter on average than kMinWallSegment·a.
  void add_to_wall(const FaceShape& s, std::uint32_t from, std::uint32_t len,
                   std::uint32_t wanted) {
    std::vector<Run> runs;
    for (std::uint32_t k = 0; k < len; ++k) {
      const HalfedgeId h = s.halfedges[(from + k) % s.size()];
      if (k == 0 || fixed(runs.back().edges.back(), h)) {
        runs.push_back(Run{{}, d_.point(d_.origin(h)), {}, 0});
      }
      runs.back().edges.push_back(h);
      runs.back().to = d_.point(d_.target(h));
    }
    double length = 0.0;
    for (const Run& r : runs) length += r.length();
    const auto most = std::uint32_t(std::floor(length / (kMinWallSegment * a_)));
    std::uint32_t extra = std::min(wanted, most > len ? most - len : 0u);
    extra -= extra % 2;
    if (extra == 0 || !worth_a_grid(s, extra)) return;
    // Each new sub-edge goes to the run whose sub-edges are longest then (ties: the first).
    auto key = [&](std::size_t r) {
      return runs[r].length() / double(runs[r].edges.size() + runs[r].extra);
    };
    auto less = [&](std::size_t x, std::size_t y) {
      const double kx = key(x), ky = key(y);
      return kx < ky || (kx == ky && x > y);
    };
    std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(less)> heap(less);
    for (std::size_t r = 0; r < runs.size(); ++r) heap.push(r);
    for (std::uint32_t k = 0; k < extra; ++k) {
      const std::size_t r = heap.top();
      heap.pop();
      ++runs[r].extra;
      heap.push(r);
    }
    for (Run& r : runs)
      if (r.extra > 0) respace(r);
  }

  /// Splits the run's last sub-edge r.extra times, then spaces all its nodes evenly.
  void respace(const Run& r) {
    HalfedgeId h = r.edges.back();
    for (std::uint32_t k = 0; k < r.extra; ++k) {
      const Point2 p = d_.point(d_.origin(h)), q = d_.point(d_.target(h));
      d_.split_edge(h, {0.5 * (p.x + q.x), 0.5 * (p.y + q.y)});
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
