// Template search. A sub-polygon is a cycle of indices into one growing point array; its best
// quadrangulation is (a) itself if a strictly convex quad, (b) a centre node joined to every
// other node (N/2 quads: 3 for a triangle-like hexagon, 2×2 for an octagon, 5 for a decagon),
// or (c) a chord (straight, with 0, 1 or 2 interior nodes) into two smaller even pieces, each
// filled recursively (this covers the 1×2, 1×3, 1×4 strips, 2×3 grids, 4+8 and 6+6 splits).
#include "mesh/quad_templates.hpp"

#include <algorithm>
#include <map>
#include <tuple>

namespace quadra::mesh {

namespace {

using Cycle = std::vector<std::uint32_t>;

/// A candidate quadrangulation of a sub-polygon: quads over the shared point array.
struct Candidate {
  std::vector<PlanQuad> quads;
  double min_sj = -2.0;  // minimum scaled Jacobian; -2 = no valid candidate
  double sum_sj = 0.0;   // sum of scaled Jacobians (tie-breaker: the mean)
  [[nodiscard]] bool valid() const { return min_sj > -2.0; }
  [[nodiscard]] double score() const {
    return min_sj + 1e-3 * sum_sj / double(std::max<std::size_t>(1, quads.size()));
  }
};

class TemplateSearch {
 public:
  explicit TemplateSearch(const std::vector<Point2>& ring) : pts_(ring) {}

  Candidate best(const Cycle& poly) {
    if (auto it = memo_.find(poly); it != memo_.end()) return it->second;
    Candidate best;
    if (poly.size() == 4) {
      best = from_quads({{poly[0], poly[1], poly[2], poly[3]}});
    } else {
      centre_patterns(poly, best);
      chord_splits(poly, best);
    }
    memo_[poly] = best;
    return best;
  }

  [[nodiscard]] const std::vector<Point2>& points() const { return pts_; }

 private:
  static void keep_better(Candidate& best, Candidate c) {
    if (c.valid() && (!best.valid() || c.score() > best.score())) best = std::move(c);
  }

  Candidate from_quads(std::vector<PlanQuad> quads) const {
    Candidate c;
    double lo = 1.0, sum = 0.0;
    for (const PlanQuad& q : quads) {
      const Point2 &a = pts_[q[0]], &b = pts_[q[1]], &cc = pts_[q[2]], &d = pts_[q[3]];
      if (!strictly_convex_quad(a, b, cc, d)) return c;
      const double sj = scaled_jacobian(a, b, cc, d);
      lo = std::min(lo, sj);
      sum += sj;
    }
    c.quads = std::move(quads);
    c.min_sj = lo;
    c.sum_sj = sum;
    return c;
  }

  std::uint32_t add_point(Point2 p) {
    pts_.push_back(p);
    return std::uint32_t(pts_.size() - 1);
  }

  /// Centre positions tried: vertex mean, mean of the joined nodes, area centroid.
  std::vector<Point2> centres(const Cycle& poly, std::size_t alt) const {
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
    std::vector<Point2> out{all, joined};
    if (a2 > 0.0) out.push_back({cx / (3.0 * a2), cy / (3.0 * a2)});
    return out;
  }

  void centre_patterns(const Cycle& poly, Candidate& best) {
    const std::size_t n = poly.size();
    for (std::size_t alt = 0; alt < 2; ++alt)
      for (const Point2& c : centres(poly, alt)) {
        const std::uint32_t ci = add_point(c);
        std::vector<PlanQuad> quads;
        for (std::size_t j = alt; j < n; j += 2)
          quads.push_back({poly[j], poly[(j + 1) % n], poly[(j + 2) % n], ci});
        keep_better(best, from_quads(std::move(quads)));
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
          keep_better(best, split(poly, i, j, m, best.min_sj));
        }
  }

  /// bound: the best min scaled Jacobian so far; a piece below it cannot win (pruned).
  Candidate split(const Cycle& poly, std::size_t i, std::size_t j, std::size_t m, double bound) {
    const std::size_t n = poly.size();
    const std::vector<std::uint32_t> inner = chord_nodes(poly[i], poly[(i + j) % n], m);
    Cycle left, right;
    for (std::size_t k = 0; k <= j; ++k) left.push_back(poly[(i + k) % n]);
    left.insert(left.end(), inner.rbegin(), inner.rend());
    for (std::size_t k = j; k <= n; ++k) right.push_back(poly[(i + k) % n]);
    right.insert(right.end(), inner.begin(), inner.end());
    Candidate l = best(left);
    if (!l.valid() || l.min_sj <= bound) return {};
    Candidate r = best(right);
    if (!r.valid() || r.min_sj <= bound) return {};
    l.quads.insert(l.quads.end(), r.quads.begin(), r.quads.end());
    l.min_sj = std::min(l.min_sj, r.min_sj);
    l.sum_sj += r.sum_sj;
    return l;
  }

  /// The m − 1 interior nodes of the chord a -> b (in that order), shared by every piece that
  /// uses the chord so that pieces repeat exactly and the memo finds them.
  std::vector<std::uint32_t> chord_nodes(std::uint32_t a, std::uint32_t b, std::size_t m) {
    const bool flip = b < a;
    auto [it, fresh] = chords_.try_emplace({std::min(a, b), std::max(a, b), m});
    if (fresh) {
      const Point2 p = pts_[std::min(a, b)], q = pts_[std::max(a, b)];
      for (std::size_t k = 1; k < m; ++k) {
        const double t = double(k) / double(m);
        it->second.push_back(add_point({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)}));
      }
    }
    std::vector<std::uint32_t> out = it->second;
    if (flip) std::reverse(out.begin(), out.end());
    return out;
  }

  std::vector<Point2> pts_;
  std::map<Cycle, Candidate> memo_;
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::size_t>, std::vector<std::uint32_t>>
      chords_;
};

/// The plan of a candidate, keeping only the interior points its quads use.
FillPlan to_plan(const std::vector<Point2>& pts, std::size_t nb, const Candidate& c) {
  FillPlan plan;
  plan.points.assign(pts.begin(), pts.begin() + std::ptrdiff_t(nb));
  plan.num_boundary = std::uint32_t(nb);
  std::map<std::uint32_t, std::uint32_t> remap;
  for (PlanQuad q : c.quads) {
    for (auto& v : q) {
      if (v < nb) continue;
      auto [it, fresh] = remap.try_emplace(v, std::uint32_t(plan.points.size()));
      if (fresh) plan.points.push_back(pts[v]);
      v = it->second;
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
  Cycle poly(n);
  for (std::size_t i = 0; i < n; ++i) poly[i] = std::uint32_t(i);
  const Candidate best = search.best(poly);
  if (!best.valid()) return std::nullopt;
  return to_plan(search.points(), n, best);
}

}  // namespace quadra::mesh
