// DCEL: thousands of random operation sequences with invariants, Euler and attributes checked
// after every step (topology only: split_face chords need not be geometrically valid).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "mesh/dcel.hpp"

namespace quadra::mesh {
namespace {

constexpr std::uint32_t kFresh = 0xfffffff0u;  // init of the half-edge label attribute

std::vector<Point2> regular_polygon(int n) {
  std::vector<Point2> ring;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    ring.push_back({std::cos(a), std::sin(a)});
  }
  return ring;
}

std::vector<Point2> star(int tips) {
  std::vector<Point2> ring;
  for (int i = 0; i < 2 * tips; ++i) {
    const double a = std::numbers::pi * i / tips, r = i % 2 ? 0.4 : 1.0;
    ring.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return ring;
}

std::vector<std::uint32_t> edge_tags(std::size_t n, std::uint32_t base) {
  std::vector<std::uint32_t> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = base + std::uint32_t(i);
  return t;
}

// How many operations of each kind really happened (so a family cannot silently skip one).
struct OpCounts {
  int split_edge = 0, split_face = 0, remove_edge = 0, compact = 0, refused = 0;
};

// One random run: the mesh, its attributes and the checks done after each step.
class RandomRun {
 public:
  RandomRun(Dcel d, std::uint32_t seed, OpCounts& counts)
      : d_(std::move(d)), rng_(seed), counts_(counts) {
    label_ = d_.halfedge_attribute<std::uint32_t>("label", kFresh);
    weight_ = d_.node_attribute<int>("weight", -1);
    material_ = d_.face_attribute<int>("material", 0);
    for (std::uint32_t i = 0; i < d_.halfedge_capacity(); ++i) label_[HalfedgeId(i)] = i;
  }

  Dcel& dcel() { return d_; }

  // Performs `steps` random operations, checking everything after each.
  void run(int steps) {
    check("start");
    for (int s = 0; s < steps && !::testing::Test::HasFailure(); ++s) {
      const int op = pick(0, 99);
      const bool big = d_.num_edges() > 120;
      if (op < 5)
        do_compact();
      else if (op < 35 && !big)
        do_split_edge();
      else if (op < 70 && !big)
        do_split_face();
      else
        do_remove_edge();
      check("step " + std::to_string(s));
    }
  }

 private:
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  HalfedgeId random_live_halfedge() {
    for (;;) {
      const auto h = HalfedgeId(std::uint32_t(pick(0, int(d_.halfedge_capacity()) - 1)));
      if (!d_.is_removed(h)) return h;
    }
  }

  FaceId random_live_face() {
    for (;;) {
      const auto f = FaceId(std::uint32_t(pick(0, int(d_.face_capacity()) - 1)));
      if (!d_.is_removed(f)) return f;
    }
  }

  void do_split_edge() {
    const HalfedgeId h = random_live_halfedge(), t = d_.twin(h);
    const NodeId a = d_.origin(h), b = d_.target(h);
    const std::uint32_t lh = label_[h], lt = label_[t], tag = d_.boundary_tag(h);
    const Point2 pa = d_.point(a), pb = d_.point(b);
    const HalfedgeId hn = d_.split_edge(h, {(pa.x + pb.x) / 2, (pa.y + pb.y) / 2});
    const NodeId m = d_.origin(hn);
    EXPECT_EQ(d_.target(h), m);
    EXPECT_EQ(d_.target(hn), b);
    EXPECT_EQ(d_.origin(h), a);
    EXPECT_EQ(d_.next(h), hn);
    EXPECT_EQ(d_.degree(m), 2u);
    EXPECT_EQ(label_[h], lh);
    EXPECT_EQ(label_[hn], lh);
    EXPECT_EQ(label_[t], lt);
    EXPECT_EQ(label_[d_.twin(hn)], lt);
    EXPECT_EQ(weight_[m], -1);
    EXPECT_EQ(d_.boundary_tag(hn), tag);
    EXPECT_EQ(d_.boundary_tag(d_.twin(hn)), tag);
    ++counts_.split_edge;
  }

  void do_split_face() {
    const FaceId f = random_live_face();
    const std::vector<HalfedgeId> hs = d_.face_halfedges(f);
    const int n = int(hs.size());
    if (n < 4) return;
    const int i = pick(0, n - 1), j = (i + pick(2, n - 2)) % n;
    if (d_.origin(hs[i]) == d_.origin(hs[j])) {
      EXPECT_THROW(d_.split_face(f, hs[i], hs[j]), std::logic_error);
      ++counts_.refused;
      return;
    }
    const int m = pick(1, 1000);
    material_[f] = m;
    const FaceId g = d_.split_face(f, hs[i], hs[j]);
    EXPECT_EQ(material_[f], m);
    EXPECT_EQ(material_[g], m);  // the new face inherits f's face attributes
    EXPECT_EQ(d_.face_size(f) + d_.face_size(g), std::uint32_t(n + 2));
    EXPECT_EQ(d_.face_size(g), std::uint32_t((i - j + n) % n + 1));
    const HalfedgeId hg = d_.face(g).halfedge;
    EXPECT_EQ(label_[hg], kFresh);
    EXPECT_EQ(label_[d_.twin(hg)], kFresh);
    EXPECT_EQ(d_.boundary_tag(hg), kNoTag);
    EXPECT_EQ(d_.origin(hg), d_.origin(hs[i]));
    EXPECT_EQ(d_.target(hg), d_.origin(hs[j]));
    ++counts_.split_face;
  }

  void do_remove_edge() {
    for (int tries = 0; tries < 20; ++tries) {
      const HalfedgeId h = random_live_halfedge();
      const FaceId f1 = d_.face_of(h), f2 = d_.face_of(d_.twin(h));
      if (f1 == kOuter || f2 == kOuter || f1 == f2) continue;
      const std::uint32_t s1 = d_.face_size(f1), s2 = d_.face_size(f2);
      const int m = material_[f1];
      d_.remove_edge(h);
      EXPECT_TRUE(d_.is_removed(h));
      EXPECT_TRUE(d_.is_removed(f2));
      EXPECT_EQ(d_.face_size(f1), s1 + s2 - 2);
      EXPECT_EQ(material_[f1], m);
      ++counts_.remove_edge;
      return;
    }
  }

  // Everything a record says, in array order, with ids replaced by stable values.
  using Snapshot = std::vector<
      std::tuple<double, double, double, double, std::uint32_t, std::uint32_t, int, std::uint32_t>>;
  Snapshot snapshot() const {
    Snapshot s;
    for (std::uint32_t i = 0; i < d_.halfedge_capacity(); ++i) {
      const auto h = HalfedgeId(i);
      if (d_.is_removed(h)) continue;
      const Point2 a = d_.point(d_.origin(h)), b = d_.point(d_.target(h));
      const FaceId f = d_.face_of(h);
      s.emplace_back(a.x, a.y, b.x, b.y, label_[h], d_.boundary_tag(h),
                     f == kOuter ? -1 : material_[f], f == kOuter ? 0 : d_.face_size(f));
    }
    return s;
  }

  void do_compact() {
    const Snapshot before = snapshot();
    const std::uint32_t nodes = d_.num_nodes(), edges = d_.num_edges(), faces = d_.num_faces();
    std::vector<int> weights(weight_.vector());
    d_.compact();
    EXPECT_EQ(d_.halfedge_capacity(), 2 * edges);
    EXPECT_EQ(d_.face_capacity(), faces);
    EXPECT_EQ(d_.node_capacity(), nodes);
    EXPECT_EQ(label_.vector().size(), 2 * edges);
    EXPECT_EQ(material_.vector().size(), faces);
    EXPECT_EQ(weight_.vector(), weights);
    EXPECT_EQ(snapshot(), before);
    ++counts_.compact;
  }

  // Invariants, face sizes against labels, Euler counted independently, tags on the boundary.
  void check(const std::string& when) {
    ASSERT_EQ(d_.check_invariants(), "") << when;
    std::uint32_t bounded = 0, outer_he = 0;
    std::vector<bool> seen(d_.halfedge_capacity(), false);
    int outer_cycles = 0;
    for (std::uint32_t i = 0; i < d_.halfedge_capacity(); ++i) {
      const auto h = HalfedgeId(i);
      if (d_.is_removed(h)) continue;
      const bool boundary = d_.is_boundary(h);
      ASSERT_EQ(d_.boundary_tag(h) != kNoTag, boundary) << when << " h" << i;
      ASSERT_EQ(d_.boundary_tag(h), d_.boundary_tag(d_.twin(h))) << when;
      if (d_.face_of(h) != kOuter) {
        ++bounded;
        continue;
      }
      ++outer_he;
      if (seen[i]) continue;
      ++outer_cycles;
      for (HalfedgeId x = h; !seen[x.idx()]; x = d_.next(x)) seen[x.idx()] = true;
    }
    std::uint32_t sizes = 0;
    for (std::uint32_t f = 0; f < d_.face_capacity(); ++f)
      if (!d_.is_removed(FaceId(f))) {
        ASSERT_TRUE(d_.inner_cycles(FaceId(f)).empty()) << when;
        sizes += d_.face_size(FaceId(f));
      }
    ASSERT_EQ(sizes, bounded) << when;
    ASSERT_EQ(bounded + outer_he, 2 * d_.num_edges()) << when;
    int v = 0;
    for (std::uint32_t n = 0; n < d_.node_capacity(); ++n) v += d_.degree(NodeId(n)) > 0;
    const int euler = v - int(d_.num_edges()) + int(d_.num_faces());
    ASSERT_EQ(euler, 1 - (outer_cycles - 1)) << when;
  }

  Dcel d_;
  std::mt19937 rng_;
  Attribute<HalfedgeId, std::uint32_t> label_;
  Attribute<NodeId, int> weight_;
  Attribute<FaceId, int> material_;
  OpCounts& counts_;
};

void expect_all_ops(const OpCounts& c, bool refusals) {
  EXPECT_GT(c.split_edge, 1000);
  EXPECT_GT(c.split_face, 1000);
  EXPECT_GT(c.remove_edge, 1000);
  EXPECT_GT(c.compact, 100);
  if (refusals) {
    EXPECT_GT(c.refused, 0);
  }
}

constexpr int kSeeds = 800;  // per family; 3 families
constexpr int kSteps = 40;

TEST(DcelRandom, ConvexPolygons) {
  OpCounts counts;
  for (int seed = 0; seed < kSeeds && !HasFailure(); ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const int n = 3 + seed % 8;
    RandomRun run(Dcel::from_rings({regular_polygon(n)}, {edge_tags(n, 0)}), std::uint32_t(seed),
                  counts);
    run.run(kSteps);
  }
  expect_all_ops(counts, false);
}

TEST(DcelRandom, NonConvexPolygons) {
  const std::vector<Point2> l_shape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  OpCounts counts;
  for (int seed = 0; seed < kSeeds && !HasFailure(); ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const std::vector<Point2> ring = seed % 2 ? l_shape : star(3 + seed % 5);
    RandomRun run(Dcel::from_rings({ring}, {edge_tags(ring.size(), 100)}),
                  1000u + std::uint32_t(seed), counts);
    run.run(kSteps);
  }
  expect_all_ops(counts, false);
}

TEST(DcelRandom, SquareWithHole) {
  const std::vector<Point2> outer{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const std::vector<Point2> hole{{1, 1}, {1, 3}, {3, 3}, {3, 1}};  // clockwise
  OpCounts counts;
  for (int seed = 0; seed < kSeeds && !HasFailure(); ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Dcel d = Dcel::from_rings({outer, hole}, {edge_tags(4, 0), edge_tags(4, 4)});
    ASSERT_EQ(d.check_invariants(), "");
    const auto e_outer = HalfedgeId(2 * std::uint32_t(seed % 4));
    const auto e_inner = HalfedgeId(8 + 2 * std::uint32_t((seed / 4) % 4));
    d.connect_hole(FaceId(0), e_outer, e_inner);
    RandomRun run(std::move(d), 2000u + std::uint32_t(seed), counts);
    run.run(kSteps);
  }
  expect_all_ops(counts, true);  // bridge nodes repeat on the cycle
}

}  // namespace
}  // namespace quadra::mesh
