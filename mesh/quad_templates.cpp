// Template search. A sub-polygon is a cycle of indices into one growing point array; its best
// quadrangulation is (a) itself if a strictly convex quad, (b) a centre node joined to every
// other node (N/2 quads: 3 for a triangle-like hexagon, 2×2 for an octagon, 5 for a decagon),
// or (c) a chord (straight, with 0, 1 or 2 interior nodes) into two smaller even pieces, each
// filled recursively (this covers the 1×2, 1×3, 1×4 strips, 2×3 grids, 4+8 and 6+6 splits).
#include "mesh/quad_templates.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace quadra::mesh {

namespace {

/// A sub-polygon: up to kMaxTemplateNodes indices into the search's point array, no allocation.
struct Cycle {
  std::array<std::uint32_t, kMaxTemplateNodes> v{};
  std::uint32_t n = 0;
  [[nodiscard]] std::size_t size() const { return n; }
  std::uint32_t operator[](std::size_t i) const { return v[i]; }
  void push_back(std::uint32_t x) { v[n++] = x; }
  bool operator==(const Cycle& o) const {
    return n == o.n && std::equal(v.begin(), v.begin() + n, o.v.begin());
  }
};

std::uint64_t hash_of(const Cycle& c) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull ^ c.n;
  for (std::uint32_t i = 0; i < c.n; ++i) h = (h ^ c.v[i]) * 0x100000001b3ull;
  return h ^ (h >> 29);
}

/// A 64-bit key's hash, its high bits folded into the low ones that pick the slot.
std::uint64_t mix(std::uint64_t key) {
  const std::uint64_t h = key * 0x9e3779b97f4a7c15ull;
  return h ^ (h >> 29);
}

/// No memo entry (an index into the search's pieces).
constexpr std::uint32_t kNoPiece = 0xffffffffu;

/// A candidate quadrangulation of a sub-polygon: quads over the shared point array, either its
/// own (a quad, a centre pattern) or the union of two memoized pieces (a chord split; the
/// pieces' quads in order, first then second, materialized only for the final plan).
struct Candidate {
  std::array<PlanQuad, kMaxTemplateNodes / 2> quads{};  // own quads (none for a split), no heap
  std::size_t own = 0;                                  // how many of quads are set
  std::uint32_t first = kNoPiece;  // split: the pieces, indices of memo entries
  std::uint32_t second = kNoPiece;
  std::size_t count = 0;  // number of quads
  double min_sj = -2.0;   // minimum scaled Jacobian; -2 = no valid candidate
  double sum_sj = 0.0;    // sum of scaled Jacobians (tie-breaker: the mean)
  [[nodiscard]] bool valid() const { return min_sj > -2.0; }
  [[nodiscard]] double score() const {
    return min_sj + 1e-3 * sum_sj / double(std::max<std::size_t>(1, count));
  }
};

/// A memoized piece: the sub-polygon and its best candidate.
struct Piece {
  Cycle cycle;
  Candidate best;
};

/// Open-addressing hash table of indices (kNoPiece: empty slot), linear probing, at most half
/// full; its slots and the pieces are kept from one search to the next of the same thread, so
/// that a face's search allocates nothing once the first faces have grown them (a decagon's
/// search memoizes about 200 pieces; at 1e6 quads on norway 7 000 decagons were searched).
class IndexTable {
 public:
  void clear(std::size_t expected) {
    std::size_t cap = 16;
    while (cap < 2 * expected) cap *= 2;
    slots_.assign(cap, kNoPiece);  // within the capacity a bigger search left: no allocation
    used_ = 0;
  }
  /// The slot of key (hash h): the one holding an index whose entry `is(index)` matches, or the
  /// empty one where it would go.
  template <class Is>
  std::uint32_t& slot(std::uint64_t h, const Is& is) {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t k = std::size_t(h) & mask;; k = (k + 1) & mask)
      if (slots_[k] == kNoPiece || is(slots_[k])) return slots_[k];
  }
  /// Records that an empty slot was just filled; doubles the table (rehash by hash_at) when
  /// half full. Slot references are invalid afterwards.
  template <class HashAt>
  void filled(const HashAt& hash_at) {
    if (2 * ++used_ <= slots_.size()) return;
    std::vector<std::uint32_t> old(slots_.size() * 2, kNoPiece);
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (const std::uint32_t i : old) {
      if (i == kNoPiece) continue;
      std::size_t k = std::size_t(hash_at(i)) & mask;
      while (slots_[k] != kNoPiece) k = (k + 1) & mask;
      slots_[k] = i;
    }
  }

 private:
  std::vector<std::uint32_t> slots_;
  std::size_t used_ = 0;
};

/// Pieces a search usually memoizes at most (the tables start this big).
constexpr std::size_t kMemoReserve = 512;

/// One thread's memo and chord tables, reused by its searches.
struct SearchStore {
  std::vector<Piece> pieces;
  IndexTable memo;                                                             // cycles -> pieces
  std::vector<std::pair<std::uint64_t, std::array<std::uint32_t, 2>>> chords;  // (a, b, m) -> nodes
  IndexTable chord_index;                                                      // keys -> chords
};

class TemplateSearch {
 public:
  explicit TemplateSearch(const std::vector<Point2>& ring) : pts_(ring), store_(thread_store()) {
    store_.pieces.clear();
    store_.memo.clear(kMemoReserve);
    store_.chords.clear();
    store_.chord_index.clear(kMemoReserve);
  }

  /// The memo entry of poly's best candidate (an index for piece()).
  std::uint32_t best(const Cycle& poly) {
    const std::uint64_t h = hash_of(poly);
    auto& pieces = store_.pieces;
    if (const std::uint32_t i = slot_of(poly, h); i != kNoPiece) return i;
    Candidate best;
    if (poly.size() == 4) {
      const PlanQuad q{poly[0], poly[1], poly[2], poly[3]};
      best = from_quads(&q, 1);
    } else {
      centre_patterns(poly, best);
      chord_splits(poly, best);
    }
    // The recursion above may have grown the table: the slot is looked up again.
    const auto index = std::uint32_t(pieces.size());
    pieces.push_back({poly, best});
    slot_of(poly, h) = index;
    store_.memo.filled([&](std::uint32_t i) { return hash_of(pieces[i].cycle); });
    return index;
  }

  [[nodiscard]] const Candidate& piece(std::uint32_t i) const { return store_.pieces[i].best; }
  [[nodiscard]] const std::vector<Point2>& points() const { return pts_; }

  /// The quads of piece i's candidate, in order (a split's first piece, then its second).
  void append_quads(const Candidate& c, std::vector<PlanQuad>& out) const {
    if (c.first != kNoPiece) {
      append_quads(piece(c.first), out);
      append_quads(piece(c.second), out);
    } else {
      out.insert(out.end(), c.quads.begin(), c.quads.begin() + std::ptrdiff_t(c.own));
    }
  }

 private:
  static void keep_better(Candidate& best, Candidate&& c) {
    if (c.valid() && (!best.valid() || c.score() > best.score())) best = std::move(c);
  }

  Candidate from_quads(const PlanQuad* quads, std::size_t count) const {
    Candidate c;
    double lo = 1.0, sum = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
      const PlanQuad& q = quads[k];
      const Point2 &a = pts_[q[0]], &b = pts_[q[1]], &cc = pts_[q[2]], &d = pts_[q[3]];
      if (!strictly_convex_quad(a, b, cc, d)) return c;
      const double sj = scaled_jacobian(a, b, cc, d);
      lo = std::min(lo, sj);
      sum += sj;
    }
    std::copy(quads, quads + count, c.quads.begin());
    c.own = count;
    c.count = count;
    c.min_sj = lo;
    c.sum_sj = sum;
    return c;
  }

  std::uint32_t add_point(Point2 p) {
    pts_.push_back(p);
    return std::uint32_t(pts_.size() - 1);
  }

  /// Centre positions tried: vertex mean, mean of the joined nodes, area centroid; returns
  /// how many of out are set.
  std::size_t centres(const Cycle& poly, std::size_t alt, std::array<Point2, 3>& out) const {
    const std::size_t n = poly.size();
    Point2 all{}, joined{};
    double a2 = 0.0, cx = 0.0, cy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 &p = pts_[poly[i]], &q = pts_[poly[(i + 1) % n]];
      all.x += p.x / double(n), all.y += p.y / double(n);
      if (i % 2 == alt) joined.x += p.x / double(n / 2), joined.y += p.y / double(n / 2);
      const double w = p.x * q.y - q.x * p.y;
      a2 += w, cx += (p.x + q.x) * w, cy += (p.y + q.y) * w;
    }
    out[0] = all;
    out[1] = joined;
    if (!(a2 > 0.0)) return 2;
    out[2] = {cx / (3.0 * a2), cy / (3.0 * a2)};
    return 3;
  }

  void centre_patterns(const Cycle& poly, Candidate& best) {
    const std::size_t n = poly.size();
    std::array<Point2, 3> cs;
    for (std::size_t alt = 0; alt < 2; ++alt) {
      const std::size_t nc = centres(poly, alt, cs);
      for (std::size_t k = 0; k < nc; ++k) {
        const std::uint32_t ci = add_point(cs[k]);
        std::array<PlanQuad, kMaxTemplateNodes / 2> quads;
        std::size_t count = 0;
        for (std::size_t j = alt; j < n; j += 2)
          quads[count++] = {poly[j], poly[(j + 1) % n], poly[(j + 2) % n], ci};
        keep_better(best, from_quads(quads.data(), count));
      }
    }
  }

  /// Splits by a chord poly[i] -> poly[i + j] with m segments (m − 1 new nodes); both pieces
  /// have j + m and n − j + m nodes, which must be even and smaller than n.
  void chord_splits(const Cycle& poly, Candidate& best) {
    const std::size_t n = poly.size();
    for (std::size_t m = 1; m <= 3; ++m)
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 2; j + 2 <= n; ++j) {
          if ((j + m) % 2 != 0 || j + m >= n || n - j + m >= n || j + m < 4 || n - j + m < 4)
            continue;
          if (2 * j > n || (2 * j == n && i >= n / 2)) continue;  // each chord once
          split(poly, i, j, m, best);
        }
  }

  /// Keeps the split in best if it wins. A piece whose min scaled Jacobian is not above the best
  /// so far cannot win (pruned, the second piece is then not searched).
  void split(const Cycle& poly, std::size_t i, std::size_t j, std::size_t m, Candidate& best) {
    const double bound = best.min_sj;
    const std::size_t n = poly.size();
    const std::array<std::uint32_t, 2> inner = chord_nodes(poly[i], poly[(i + j) % n], m);
    const bool flip = poly[(i + j) % n] < poly[i];
    auto inner_at = [&](std::size_t k) { return inner[flip ? m - 2 - k : k]; };  // a -> b order
    Cycle left, right;
    for (std::size_t k = 0; k <= j; ++k) left.push_back(poly[(i + k) % n]);
    for (std::size_t k = m - 1; k-- > 0;) left.push_back(inner_at(k));
    for (std::size_t k = j; k <= n; ++k) right.push_back(poly[(i + k) % n]);
    for (std::size_t k = 0; k + 1 < m; ++k) right.push_back(inner_at(k));
    // A piece whose every quadrangulation has min ≤ bound fails the test below whatever its
    // best is: such pieces are not searched (the same decisions, and so the same plan).
    if (cannot_beat(left, bound) || cannot_beat(right, bound)) return;
    const std::uint32_t li = this->best(left);
    if (!piece(li).valid() || piece(li).min_sj <= bound) return;
    const std::uint32_t ri = this->best(right);
    const Candidate &l = piece(li), &r = piece(ri);
    if (!r.valid() || r.min_sj <= bound) return;
    Candidate c;
    c.first = li;
    c.second = ri;
    c.count = l.count + r.count;
    c.min_sj = std::min(l.min_sj, r.min_sj);
    c.sum_sj = l.sum_sj + r.sum_sj;
    keep_better(best, std::move(c));
  }

  /// Whether no quadrangulation of poly has a minimum scaled Jacobian above bound, by its acute
  /// corners: the quads at a corner of angle θ < 90° split θ, so each has an angle ≤ θ there and
  /// a scaled Jacobian ≤ sin θ. (kCornerSlack covers the rounding of sin θ against that of a
  /// quad's own corner: both are a cross product over a square root, a few ulps apart.)
  [[nodiscard]] bool cannot_beat(const Cycle& poly, double bound) const {
    if (!(bound > -1.0)) return false;
    constexpr double kCornerSlack = 1e-12;
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Point2 &prev = pts_[poly[k == 0 ? n - 1 : k - 1]], &p = pts_[poly[k]],
                   &next = pts_[poly[k + 1 == n ? 0 : k + 1]];
      const double ax = next.x - p.x, ay = next.y - p.y, bx = prev.x - p.x, by = prev.y - p.y;
      const double cross = ax * by - ay * bx;
      if (!(cross > 0.0) || !(ax * bx + ay * by > 0.0)) continue;  // not an acute corner
      if (cross / std::sqrt((ax * ax + ay * ay) * (bx * bx + by * by)) + kCornerSlack <= bound)
        return true;
    }
    return false;
  }

  /// The m − 1 (at most 2) interior nodes of the chord between a and b, from the lower index to
  /// the higher, shared by every piece that uses the chord so that pieces repeat exactly and the
  /// memo finds them.
  std::array<std::uint32_t, 2> chord_nodes(std::uint32_t a, std::uint32_t b, std::size_t m) {
    // Indices stay far below 2^28 (a ring of at most 10 nodes and its search's points).
    const std::uint64_t key =
        (std::uint64_t(std::min(a, b)) << 34) | (std::uint64_t(std::max(a, b)) << 4) | m;
    auto& chords = store_.chords;
    const std::uint64_t h = mix(key);
    std::uint32_t& slot =
        store_.chord_index.slot(h, [&](std::uint32_t i) { return chords[i].first == key; });
    if (slot != kNoPiece) return chords[slot].second;
    std::array<std::uint32_t, 2> nodes{};
    const Point2 p = pts_[std::min(a, b)], q = pts_[std::max(a, b)];
    for (std::size_t k = 1; k < m; ++k) {
      const double t = double(k) / double(m);
      nodes[k - 1] = add_point({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
    slot = std::uint32_t(chords.size());
    chords.push_back({key, nodes});
    store_.chord_index.filled([&](std::uint32_t i) { return mix(chords[i].first); });
    return chords.back().second;
  }

  /// The memo slot of poly (hash h): holding its piece's index, or kNoPiece where it would go.
  std::uint32_t& slot_of(const Cycle& poly, std::uint64_t h) {
    return store_.memo.slot(h, [&](std::uint32_t i) { return store_.pieces[i].cycle == poly; });
  }

  static SearchStore& thread_store() {
    thread_local SearchStore store;
    return store;
  }

  std::vector<Point2> pts_;
  SearchStore& store_;
};

/// The plan of a candidate, keeping only the interior points its quads use.
FillPlan to_plan(const TemplateSearch& search, std::size_t nb, const Candidate& c) {
  const std::vector<Point2>& pts = search.points();
  FillPlan plan;
  plan.points.assign(pts.begin(), pts.begin() + std::ptrdiff_t(nb));
  plan.num_boundary = std::uint32_t(nb);
  std::vector<PlanQuad> quads;
  quads.reserve(c.count);
  search.append_quads(c, quads);
  std::vector<std::uint32_t> remap(pts.size(), 0xffffffffu);
  for (PlanQuad q : quads) {
    for (auto& v : q) {
      if (v < nb) continue;
      if (remap[v] == 0xffffffffu) {
        remap[v] = std::uint32_t(plan.points.size());
        plan.points.push_back(pts[v]);
      }
      v = remap[v];
    }
    plan.quads.push_back(q);
  }
  return plan;
}

}  // namespace

std::optional<FillPlan> best_template_plan(const std::vector<Point2>& ring) {
  const std::size_t n = ring.size();
  if (n < 4 || n > kMaxTemplateNodes || n % 2 != 0) return std::nullopt;
  TemplateSearch search(ring);
  Cycle poly;
  for (std::size_t i = 0; i < n; ++i) poly.push_back(std::uint32_t(i));
  const Candidate& best = search.piece(search.best(poly));
  if (!best.valid()) return std::nullopt;
  return to_plan(search, n, best);
}

}  // namespace quadra::mesh
