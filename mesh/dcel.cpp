// Doubly connected edge list: construction, local operations, compaction and invariant checks.
#include "mesh/dcel.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace quadra::mesh {

namespace {

constexpr HalfedgeId kNoHalfedge{};

// Built by append: "h" + std::to_string(...) trips a GCC 12 -Wrestrict false positive.
std::string prefixed(char c, std::uint32_t i) {
  return std::string(1, c).append(std::to_string(i));
}
std::string id_str(HalfedgeId h) { return prefixed('h', h.idx()); }
std::string id_str(NodeId n) { return prefixed('n', n.idx()); }
std::string id_str(FaceId f) {
  return f == kOuter ? std::string("kOuter") : prefixed('f', f.idx());
}

[[noreturn]] void fail(const std::string& what) { throw std::logic_error("Dcel: " + what); }

// Minimal union-find for the component count of the Euler check.
struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

}  // namespace

// ---- special members --------------------------------------------------------------------

Dcel::Dcel() = default;
Dcel::~Dcel() = default;
Dcel::Dcel(Dcel&&) noexcept = default;
Dcel& Dcel::operator=(Dcel&&) noexcept = default;

Dcel::Dcel(const Dcel& o)
    : nodes_(o.nodes_),
      halfedges_(o.halfedges_),
      faces_(o.faces_),
      tags_(o.tags_),
      inner_(o.inner_),
      removed_edges_(o.removed_edges_),
      removed_faces_(o.removed_faces_),
      attributes_(o.attributes_ ? o.attributes_->clone() : nullptr) {}

Dcel& Dcel::operator=(const Dcel& o) {
  if (this != &o) {
    Dcel copy(o);
    *this = std::move(copy);
  }
  return *this;
}

// ---- record allocation ------------------------------------------------------------------

void Dcel::link(HalfedgeId a, HalfedgeId b) {
  he(a).next = b;
  he(b).prev = a;
}

void Dcel::grow_attributes(int kind, std::size_t n) {
  if (!attributes_) return;
  for (auto& [name, a] : attributes_->kinds[kind]) a->resize(n);
}

void Dcel::copy_attributes(int kind, std::uint32_t from, std::uint32_t to) {
  if (!attributes_) return;
  for (auto& [name, a] : attributes_->kinds[kind]) a->copy(from, to);
}

HalfedgeId Dcel::new_edge_pair() {
  const auto h = HalfedgeId(std::uint32_t(halfedges_.size()));
  const auto t = HalfedgeId(h.idx() + 1);
  halfedges_.push_back(Halfedge{NodeId{}, t, kNoHalfedge, kNoHalfedge, FaceId{}});
  halfedges_.push_back(Halfedge{NodeId{}, h, kNoHalfedge, kNoHalfedge, FaceId{}});
  tags_.resize(halfedges_.size(), kNoTag);
  grow_attributes(kHalfedgeKind, halfedges_.size());
  return h;
}

FaceId Dcel::new_face() {
  const auto f = FaceId(std::uint32_t(faces_.size()));
  faces_.push_back(Face{});
  grow_attributes(kFaceKind, faces_.size());
  return f;
}

NodeId Dcel::new_node(Point2 p) {
  const auto n = NodeId(std::uint32_t(nodes_.size()));
  nodes_.push_back(Node{p, kNoHalfedge});
  grow_attributes(kNodeKind, nodes_.size());
  return n;
}

// ---- construction -----------------------------------------------------------------------

Dcel Dcel::from_rings(const std::vector<std::vector<Point2>>& rings,
                      const std::vector<std::vector<std::uint32_t>>& tags) {
  if (rings.empty()) throw std::invalid_argument("Dcel::from_rings: no rings");
  if (!tags.empty() && tags.size() != rings.size())
    throw std::invalid_argument("Dcel::from_rings: tags must have one list per ring");
  Dcel d;
  const FaceId f = d.new_face();
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto& ring = rings[r];
    const std::size_t n = ring.size();
    if (n < 3) throw std::invalid_argument("Dcel::from_rings: ring with fewer than 3 points");
    if (!tags.empty() && tags[r].size() != n)
      throw std::invalid_argument("Dcel::from_rings: tags[r] must have one tag per ring edge");
    const std::uint32_t first_node = d.node_capacity();
    const std::uint32_t first_he = d.halfedge_capacity();
    for (const Point2& p : ring) d.new_node(p);
    // Pair i: inner 2i (p_i -> p_i+1, face f), outer 2i+1 (p_i+1 -> p_i, kOuter).
    auto inner = [&](std::size_t i) { return HalfedgeId(first_he + 2 * std::uint32_t(i % n)); };
    auto outer = [&](std::size_t i) { return HalfedgeId(inner(i).idx() + 1); };
    for (std::size_t i = 0; i < n; ++i) {
      const HalfedgeId h = d.new_edge_pair();
      const auto a = NodeId(first_node + std::uint32_t(i));
      const auto b = NodeId(first_node + std::uint32_t((i + 1) % n));
      d.he(h).origin = a;
      d.he(h).face = f;
      d.he(d.twin(h)).origin = b;
      d.he(d.twin(h)).face = kOuter;
      d.nodes_[a.idx()].halfedge = h;
      const std::uint32_t tag = tags.empty() ? kNoTag : tags[r][i];
      d.tags_[h.idx()] = d.tags_[h.idx() + 1] = tag;
    }
    for (std::size_t i = 0; i < n; ++i) {
      d.link(inner(i), inner(i + 1));
      d.link(outer(i + 1), outer(i));
    }
    if (r == 0)
      d.faces_[f.idx()].halfedge = inner(0);
    else
      d.inner_[f.idx()].push_back(inner(0));
  }
  return d;
}

NodeId Dcel::add_node(Point2 p) { return new_node(p); }

const std::vector<HalfedgeId>& Dcel::inner_cycles(FaceId f) const {
  static const std::vector<HalfedgeId> none;
  const auto it = inner_.find(f.idx());
  return it == inner_.end() ? none : it->second;
}

namespace {

/// Reserves room for extra more elements, geometrically (at least doubling) when a reallocation
/// is needed anyway, so that repeated calls stay amortized O(1) per element. True if it grew.
template <class T>
bool reserve_extra(std::vector<T>& v, std::size_t extra) {
  const std::size_t need = v.size() + extra;
  if (need <= v.capacity()) return false;
  v.reserve(std::max(need, std::min(2 * v.capacity(), v.max_size())));
  return true;
}

}  // namespace

void Dcel::reserve_more(std::size_t extra_nodes, std::size_t extra_halfedges,
                        std::size_t extra_faces) {
  const bool grew[3] = {reserve_extra(nodes_, extra_nodes),
                        reserve_extra(halfedges_, extra_halfedges),
                        reserve_extra(faces_, extra_faces)};
  reserve_extra(tags_, extra_halfedges);
  if (!attributes_) return;
  // The attributes grow with their records (to the records' capacity: it is what they reach).
  const std::size_t capacity[3] = {nodes_.capacity(), halfedges_.capacity(), faces_.capacity()};
  for (int k = 0; k < 3; ++k) {
    if (!grew[k]) continue;
    for (auto& [name, a] : attributes_->kinds[k]) a->reserve(capacity[k]);
  }
}

std::vector<HalfedgeId> Dcel::outgoing(NodeId n) const {
  std::vector<HalfedgeId> out;
  for_each_outgoing(n, [&](HalfedgeId h) { out.push_back(h); });
  return out;
}

void Dcel::check_add_face(std::span<const NodeId> nodes,
                          const std::vector<HalfedgeId>& found) const {
  const std::size_t n = nodes.size();
  for (std::size_t i = 0; i < n; ++i) {
    const NodeId v = nodes[i];
    if (found[i].valid() && face_of(found[i]) != kOuter)
      fail("add_face: edge " + id_str(v) + "->" + id_str(nodes[(i + 1) % n]) + " already bounds " +
           id_str(face_of(found[i])) + " on that side");
    if (!node(v).halfedge.valid()) continue;
    bool gap = false;
    for_each_outgoing(v, [&](HalfedgeId h) { gap = gap || face_of(h) == kOuter; });
    if (!gap) fail("add_face: node " + id_str(v) + " is surrounded by faces");
    // Both edges at v reused: they must bound the same boundary gap, i.e. be consecutive.
    const HalfedgeId in = found[(i + n - 1) % n];
    if (in.valid() && found[i].valid() && next(in) != found[i])
      fail("add_face: edges at node " + id_str(v) + " are not consecutive on the boundary");
  }
}

FaceId Dcel::add_face(std::span<const NodeId> ccw_nodes) {
  const std::size_t n = ccw_nodes.size();
  if (n < 3) fail("add_face: fewer than 3 nodes");
  for (NodeId v : ccw_nodes)
    if (!v.valid() || v.idx() >= node_capacity()) fail("add_face: unknown node " + id_str(v));
  std::vector<NodeId> sorted(ccw_nodes.begin(), ccw_nodes.end());
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    fail("add_face: a node is repeated");
  // Shoelace relative to the first node: a clockwise face would turn the outside into a face.
  // (Absolute coordinates cancel catastrophically far from the origin: a strictly convex quad
  // 1e-3 wide at x = 1e9 summed to a negative area.)
  double area2 = 0;
  const Point2 o = point(ccw_nodes[0]);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Point2 p = point(ccw_nodes[i]), q = point(ccw_nodes[i + 1]);
    area2 += (p.x - o.x) * (q.y - o.y) - (q.x - o.x) * (p.y - o.y);
  }
  if (!(area2 > 0)) fail("add_face: nodes are not counter-clockwise (signed area <= 0)");

  std::vector<HalfedgeId> hs(n);
  std::vector<std::vector<HalfedgeId>> outs(n);
  for (std::size_t i = 0; i < n; ++i) {
    hs[i] = find_halfedge(ccw_nodes[i], ccw_nodes[(i + 1) % n]);
    outs[i] = outgoing(ccw_nodes[i]);
  }
  check_add_face(ccw_nodes, hs);

  const FaceId f = new_face();
  std::vector<bool> created(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (!hs[i].valid()) {
      hs[i] = new_edge_pair();
      created[i] = true;
      he(hs[i]).origin = ccw_nodes[i];
      he(twin(hs[i])).origin = ccw_nodes[(i + 1) % n];
      he(twin(hs[i])).face = kOuter;
    }
    he(hs[i]).face = f;
  }
  for (std::size_t i = 0; i < n; ++i) link(hs[i], hs[(i + 1) % n]);
  faces_[f.idx()].halfedge = hs[0];
  for (std::size_t i = 0; i < n; ++i) {
    Node& v = nodes_[ccw_nodes[i].idx()];
    if (!v.halfedge.valid()) v.halfedge = hs[i];
    if (created[i]) outs[i].push_back(hs[i]);
    const std::size_t p = (i + n - 1) % n;
    if (created[p]) outs[i].push_back(twin(hs[p]));
  }
  for (std::size_t i = 0; i < n; ++i) relink_boundary_at(ccw_nodes[i], outs[i]);
  return f;
}

// Links the kOuter half-edges at v. The outgoing half-edges form "fans": maximal runs,
// counter-clockwise, from a start s (face(s) bounded, face(twin s) kOuter) through bounded faces
// to an end e (face(e) kOuter). Walking a fan needs only bounded faces' prev, which are always
// linked. Each gap from e_i to the next fan's start s_j is closed by next(twin(s_j)) = e_i.
void Dcel::relink_boundary_at(NodeId v, const std::vector<HalfedgeId>& out) {
  struct Fan {
    HalfedgeId start, end;
    double angle;
  };
  std::vector<Fan> fans;
  const Point2 pv = point(v);
  for (HalfedgeId s : out) {
    if (face_of(s) == kOuter || face_of(twin(s)) != kOuter) continue;
    HalfedgeId t = s;
    for (std::size_t steps = 0; face_of(t) != kOuter; ++steps) {
      if (steps > out.size()) fail("add_face: internal error, fan walk at " + id_str(v));
      t = twin(prev(t));
    }
    const Point2 q = point(target(s));
    fans.push_back(Fan{s, t, std::atan2(q.y - pv.y, q.x - pv.x)});
  }
  std::sort(fans.begin(), fans.end(), [](const Fan& a, const Fan& b) { return a.angle < b.angle; });
  for (std::size_t i = 0; i < fans.size(); ++i)
    link(twin(fans[(i + 1) % fans.size()].start), fans[i].end);
}

// ---- queries ----------------------------------------------------------------------------

bool Dcel::is_boundary(HalfedgeId h) const {
  return face_of(h) == kOuter || face_of(twin(h)) == kOuter;
}

std::uint32_t Dcel::num_nodes() const { return node_capacity(); }
std::uint32_t Dcel::num_edges() const { return halfedge_capacity() / 2 - removed_edges_; }
std::uint32_t Dcel::num_faces() const { return face_capacity() - removed_faces_; }
bool Dcel::is_removed(HalfedgeId h) const { return !origin(h).valid(); }
bool Dcel::is_removed(FaceId f) const { return !faces_[f.idx()].halfedge.valid(); }
bool Dcel::is_removed(NodeId) const { return false; }

HalfedgeId Dcel::find_halfedge(NodeId a, NodeId b) const {
  HalfedgeId found;
  for_each_outgoing(a, [&](HalfedgeId h) {
    if (!found.valid() && target(h) == b) found = h;
  });
  return found;
}

// ---- traversal --------------------------------------------------------------------------

std::vector<HalfedgeId> Dcel::face_halfedges(FaceId f) const {
  std::vector<HalfedgeId> out;
  out.reserve(16);
  traverse_face(f, [&](HalfedgeId h) { out.push_back(h); });
  return out;
}

std::vector<NodeId> Dcel::face_nodes(FaceId f) const {
  std::vector<NodeId> out;
  out.reserve(16);
  traverse_face(f, [&](HalfedgeId h) { out.push_back(origin(h)); });
  return out;
}

std::uint32_t Dcel::face_size(FaceId f) const {
  std::uint32_t n = 0;
  traverse_face(f, [&](HalfedgeId) { ++n; });
  return n;
}

void Dcel::for_each_outgoing(NodeId n, const std::function<void(HalfedgeId)>& fn) const {
  const HalfedgeId start = node(n).halfedge;
  if (!start.valid()) return;
  HalfedgeId h = start;
  do {
    fn(h);
    h = twin(prev(h));  // counter-clockwise: the face left of h comes in through twin of the next
  } while (h != start);
}

std::uint32_t Dcel::degree(NodeId n) const {
  std::uint32_t d = 0;
  for_each_outgoing(n, [&](HalfedgeId) { ++d; });
  return d;
}

// ---- operations -------------------------------------------------------------------------

bool Dcel::on_cycle(HalfedgeId start, HalfedgeId target) const {
  HalfedgeId h = start;
  do {
    if (h == target) return true;
    h = next(h);
  } while (h != start);
  return false;
}

void Dcel::check_split_face(FaceId f, HalfedgeId ei, HalfedgeId ej) const {
  if (f == kOuter || !f.valid() || f.idx() >= face_capacity() || is_removed(f))
    fail("split_face: " + id_str(f) + " is not a live bounded face");
  for (HalfedgeId h : {ei, ej}) {
    if (!h.valid() || h.idx() >= halfedge_capacity() || is_removed(h))
      fail("split_face: " + id_str(h) + " is not a live half-edge");
    if (face_of(h) != f)
      fail("split_face: " + id_str(h) + " lies on " + id_str(face_of(h)) + ", not " + id_str(f));
  }
  if (origin(ei) == origin(ej))
    fail("split_face: " + id_str(ei) + " and " + id_str(ej) + " share origin " +
         id_str(origin(ei)));
  if (ej == next(ei) || ei == next(ej))
    fail("split_face: " + id_str(ei) + " and " + id_str(ej) +
         " are consecutive: the new edge would duplicate a cycle edge");
  // Walk the new face's side ej ... prev(ei): it must reach ei (same cycle).
  const HalfedgeId marker = face(f).halfedge;
  bool saw_marker = false;
  for (HalfedgeId h = ej; h != ei; h = next(h)) {
    saw_marker = saw_marker || h == marker;
    if (next(h) == ej)
      fail("split_face: " + id_str(ei) + " and " + id_str(ej) + " lie on different cycles of " +
           id_str(f));
  }
  // Same cycle; with holes it could be an inner one: then the marker is on the other side.
  if (!saw_marker && !inner_cycles(f).empty() && !on_cycle(ei, marker))
    fail("split_face: " + id_str(ei) + " and " + id_str(ej) + " lie on an inner cycle of " +
         id_str(f));
}

FaceId Dcel::split_face(FaceId f, HalfedgeId ei, HalfedgeId ej) {
  check_split_face(f, ei, ej);
  const HalfedgeId pi = prev(ei);
  const HalfedgeId pj = prev(ej);
  const FaceId g = new_face();
  copy_attributes(kFaceKind, f.idx(), g.idx());
  const HalfedgeId hg = new_edge_pair();  // origin(ei) -> origin(ej), in g
  const HalfedgeId hn = twin(hg);         // origin(ej) -> origin(ei), stays in f
  he(hg).origin = origin(ei);
  he(hn).origin = origin(ej);
  he(hn).face = f;
  link(pj, hn);
  link(hn, ei);
  link(pi, hg);
  link(hg, ej);
  for (HalfedgeId h = hg;;) {  // relabel only the new side
    he(h).face = g;
    h = next(h);
    if (h == hg) break;
  }
  faces_[f.idx()].halfedge = ei;
  faces_[g.idx()].halfedge = hg;
  return g;
}

HalfedgeId Dcel::connect_hole(FaceId f, HalfedgeId e_outer, HalfedgeId e_inner) {
  if (f == kOuter || !f.valid() || f.idx() >= face_capacity() || is_removed(f))
    fail("connect_hole: " + id_str(f) + " is not a live bounded face");
  for (HalfedgeId h : {e_outer, e_inner})
    if (!h.valid() || h.idx() >= halfedge_capacity() || is_removed(h) || face_of(h) != f)
      fail("connect_hole: " + id_str(h) + " is not a live half-edge of " + id_str(f));
  if (!on_cycle(e_outer, face(f).halfedge))
    fail("connect_hole: " + id_str(e_outer) + " is not on the outer cycle of " + id_str(f));
  const auto cycles = inner_.find(f.idx());
  if (cycles == inner_.end())
    fail("connect_hole: " + id_str(e_inner) + " is not on an inner cycle of " + id_str(f));
  auto& inner = cycles->second;
  auto entry =
      std::find_if(inner.begin(), inner.end(), [&](HalfedgeId i) { return on_cycle(e_inner, i); });
  if (entry == inner.end())
    fail("connect_hole: " + id_str(e_inner) + " is not on an inner cycle of " + id_str(f));
  inner.erase(entry);
  if (inner.empty()) inner_.erase(cycles);
  const HalfedgeId po = prev(e_outer);
  const HalfedgeId pi = prev(e_inner);
  const HalfedgeId h1 = new_edge_pair();  // origin(e_outer) -> origin(e_inner)
  const HalfedgeId h2 = twin(h1);
  he(h1).origin = origin(e_outer);
  he(h2).origin = origin(e_inner);
  he(h1).face = he(h2).face = f;
  link(po, h1);
  link(h1, e_inner);
  link(pi, h2);
  link(h2, e_outer);
  return h1;
}

HalfedgeId Dcel::split_edge(HalfedgeId h, Point2 p) {
  if (!h.valid() || h.idx() >= halfedge_capacity() || is_removed(h))
    fail("split_edge: " + id_str(h) + " is not a live half-edge");
  const HalfedgeId t = twin(h);
  const NodeId b = target(h);
  const HalfedgeId nh = next(h);
  const HalfedgeId pt = prev(t);
  const NodeId m = new_node(p);
  const HalfedgeId hn = new_edge_pair();  // m -> b, h's direction
  const HalfedgeId tn = twin(hn);         // b -> m, t's direction
  he(hn).origin = m;
  he(hn).face = face_of(h);
  he(tn).origin = b;
  he(tn).face = face_of(t);
  he(t).origin = m;  // t now runs m -> origin(h)
  tags_[hn.idx()] = tags_[h.idx()];
  tags_[tn.idx()] = tags_[t.idx()];
  copy_attributes(kHalfedgeKind, h.idx(), hn.idx());
  copy_attributes(kHalfedgeKind, t.idx(), tn.idx());
  if (nh == t) {  // b is a dead end: h, hn, tn, t run consecutively
    link(h, hn);
    link(hn, tn);
    link(tn, t);
  } else {
    link(hn, nh);
    link(h, hn);
    link(pt, tn);
    link(tn, t);
  }
  nodes_[m.idx()].halfedge = hn;
  if (node(b).halfedge == t) nodes_[b.idx()].halfedge = tn;
  return hn;
}

void Dcel::remove_edge(HalfedgeId h) {
  if (!h.valid() || h.idx() >= halfedge_capacity() || is_removed(h))
    fail("remove_edge: " + id_str(h) + " is not a live half-edge");
  const HalfedgeId t = twin(h);
  const FaceId f1 = face_of(h);
  const FaceId f2 = face_of(t);
  if (f1 == kOuter || f2 == kOuter) fail("remove_edge: " + id_str(h) + " is a boundary edge");
  if (f1 == f2) fail("remove_edge: both sides of " + id_str(h) + " are " + id_str(f1));
  if (!on_cycle(h, face(f1).halfedge) || !on_cycle(t, face(f2).halfedge))
    fail("remove_edge: " + id_str(h) + " is on an inner cycle");
  for (HalfedgeId x = next(t); x != t; x = next(x)) he(x).face = f1;
  const NodeId a = origin(h);
  const NodeId b = origin(t);
  const HalfedgeId nh = next(h);
  const HalfedgeId nt = next(t);
  link(prev(h), nt);
  link(prev(t), nh);
  if (node(a).halfedge == h) nodes_[a.idx()].halfedge = nt;
  if (node(b).halfedge == t) nodes_[b.idx()].halfedge = nh;
  Face& survivor = faces_[f1.idx()];
  if (survivor.halfedge == h) survivor.halfedge = nh;
  faces_[f2.idx()] = Face{};
  if (const auto gone = inner_.find(f2.idx()); gone != inner_.end()) {
    auto moved = std::move(gone->second);
    inner_.erase(gone);
    for (HalfedgeId cycle : moved) {  // the holes now lie in f1
      HalfedgeId x = cycle;
      do he(x).face = f1, x = next(x);
      while (x != cycle);
    }
    auto& into = inner_[f1.idx()];
    into.insert(into.end(), moved.begin(), moved.end());
  }
  for (HalfedgeId x : {h, t}) {
    Halfedge& r = he(x);
    r.origin = NodeId{};
    r.next = r.prev = kNoHalfedge;
    r.face = FaceId{};
  }
  ++removed_edges_;
  ++removed_faces_;
}

void Dcel::rotate_edge(HalfedgeId h, HalfedgeId ei, HalfedgeId ej) {
  if (!h.valid() || h.idx() >= halfedge_capacity() || is_removed(h))
    fail("rotate_edge: " + id_str(h) + " is not a live half-edge");
  const HalfedgeId t = twin(h);
  const FaceId f1 = face_of(h), f2 = face_of(t);
  if (f1 == kOuter || f2 == kOuter) fail("rotate_edge: " + id_str(h) + " is a boundary edge");
  if (f1 == f2) fail("rotate_edge: both sides of " + id_str(h) + " are " + id_str(f1));
  if (!inner_cycles(f1).empty() || !inner_cycles(f2).empty())
    fail("rotate_edge: a face of " + id_str(h) + " has inner cycles");
  if (!on_cycle(h, face(f1).halfedge) || !on_cycle(t, face(f2).halfedge))
    fail("rotate_edge: " + id_str(h) + " is on an inner cycle");
  const HalfedgeId hn = next(h), hp = prev(h), tn = next(t), tp = prev(t);
  if (ei == h || ei == hn || !on_cycle(h, ei))
    fail("rotate_edge: " + id_str(ei) + " is not a free half-edge of " + id_str(f1));
  if (ej == t || ej == tn || !on_cycle(t, ej))
    fail("rotate_edge: " + id_str(ej) + " is not a free half-edge of " + id_str(f2));
  const NodeId u = origin(h), v = origin(t);
  const HalfedgeId ei_prev = prev(ei), ej_prev = prev(ej);
  // f1: ei … hp, tn … prev(ej), h; f2: ej … tp, hn … prev(ei), twin(h).
  link(hp, tn);
  link(ej_prev, h);
  link(h, ei);
  link(tp, hn);
  link(ei_prev, t);
  link(t, ej);
  he(h).origin = origin(ej);
  he(t).origin = origin(ei);
  for (HalfedgeId x = tn; x != h; x = next(x)) he(x).face = f1;
  for (HalfedgeId x = hn; x != t; x = next(x)) he(x).face = f2;
  faces_[f1.idx()].halfedge = ei;
  faces_[f2.idx()].halfedge = ej;
  if (node(u).halfedge == h) nodes_[u.idx()].halfedge = tn;
  if (node(v).halfedge == t) nodes_[v.idx()].halfedge = hn;
}

void Dcel::compact() {
  // Maps: new_to_old per kind, old_to_new for the remap of references.
  std::vector<std::uint32_t> node_new_to_old(nodes_.size());
  std::iota(node_new_to_old.begin(), node_new_to_old.end(), 0u);  // nodes are never removed
  std::vector<std::uint32_t> he_new_to_old, he_old_to_new(halfedges_.size(), HalfedgeId::kInvalid);
  for (std::uint32_t i = 0; i < halfedges_.size(); ++i)
    if (origin(HalfedgeId(i)).valid()) {
      he_old_to_new[i] = std::uint32_t(he_new_to_old.size());
      he_new_to_old.push_back(i);
    }
  std::vector<std::uint32_t> face_new_to_old, face_old_to_new(faces_.size(), FaceId::kInvalid);
  for (std::uint32_t i = 0; i < faces_.size(); ++i)
    if (faces_[i].halfedge.valid()) {
      face_old_to_new[i] = std::uint32_t(face_new_to_old.size());
      face_new_to_old.push_back(i);
    }
  auto map_h = [&](HalfedgeId h) { return h.valid() ? HalfedgeId(he_old_to_new[h.idx()]) : h; };
  auto map_f = [&](FaceId f) { return f == kOuter ? f : FaceId(face_old_to_new[f.idx()]); };

  std::vector<Halfedge> hes;
  std::vector<std::uint32_t> tags;
  hes.reserve(he_new_to_old.size());
  tags.reserve(he_new_to_old.size());
  for (std::uint32_t old : he_new_to_old) {
    Halfedge r = halfedges_[old];
    hes.push_back(Halfedge{r.origin, map_h(r.twin), map_h(r.next), map_h(r.prev), map_f(r.face)});
    tags.push_back(tags_[old]);
  }
  std::vector<Face> faces;
  faces.reserve(face_new_to_old.size());
  std::unordered_map<std::uint32_t, std::vector<HalfedgeId>> inner;
  for (std::uint32_t old : face_new_to_old) {
    if (const auto cycles = inner_.find(old); cycles != inner_.end()) {
      auto& to = inner[std::uint32_t(faces.size())];
      for (HalfedgeId i : cycles->second) to.push_back(map_h(i));
    }
    faces.push_back(Face{map_h(faces_[old].halfedge)});
  }
  inner_ = std::move(inner);
  for (Node& n : nodes_) n.halfedge = map_h(n.halfedge);
  halfedges_ = std::move(hes);
  tags_ = std::move(tags);
  faces_ = std::move(faces);
  removed_edges_ = removed_faces_ = 0;
  if (attributes_) {
    const std::vector<std::uint32_t>* maps[3] = {&node_new_to_old, &he_new_to_old,
                                                 &face_new_to_old};
    for (int k = 0; k < 3; ++k)
      for (auto& [name, a] : attributes_->kinds[k]) a->permute(*maps[k]);
  }
}

// ---- invariants -------------------------------------------------------------------------

namespace {

// Collects the first violation; later ones are ignored.
struct Report {
  std::string first;
  bool ok() const { return first.empty(); }
  void add(const std::string& s) {
    if (first.empty()) first = s;
  }
};

}  // namespace

std::string Dcel::check_invariants() const {
  Report r;
  const std::uint32_t nh = halfedge_capacity();
  if (nh % 2 != 0) return "odd number of half-edge records: " + std::to_string(nh);
  if (tags_.size() != nh) return "boundary tag array size differs from half-edge array size";
  auto live_h = [&](HalfedgeId x) { return x.valid() && x.idx() < nh && !is_removed(x); };
  auto live_f = [&](FaceId f) { return f.valid() && f.idx() < face_capacity() && !is_removed(f); };

  // Half-edge records.
  std::vector<std::uint32_t> out_count(nodes_.size(), 0);
  std::uint32_t removed_pairs = 0;
  for (std::uint32_t i = 0; i < nh && r.ok(); ++i) {
    const auto h = HalfedgeId(i);
    const std::string s = id_str(h) + ": ";
    if (twin(h) != HalfedgeId(i ^ 1u)) r.add(s + "twin is " + id_str(twin(h)) + ", not h^1");
    if (is_removed(h)) {
      if (!is_removed(twin(h))) r.add(s + "removed but its twin is live");
      removed_pairs += i % 2;
      continue;
    }
    if (origin(h).idx() >= nodes_.size()) {
      r.add(s + "origin " + id_str(origin(h)) + " out of range");
      continue;
    }
    ++out_count[origin(h).idx()];
    if (!live_h(next(h)) || !live_h(prev(h))) {
      r.add(s + "next or prev is not a live half-edge");
      continue;
    }
    if (twin(twin(h)) != h) r.add(s + "twin(twin(h)) != h");
    if (next(prev(h)) != h) r.add(s + "next(prev(h)) != h");
    if (prev(next(h)) != h) r.add(s + "prev(next(h)) != h");
    if (origin(next(h)) != target(h))
      r.add(s + "origin(next) " + id_str(origin(next(h))) + " != target " + id_str(target(h)));
    if (face_of(next(h)) != face_of(h))
      r.add(s + "face " + id_str(face_of(h)) + " but next " + id_str(next(h)) + " has face " +
            id_str(face_of(next(h))));
    if (face_of(h) != kOuter && !live_f(face_of(h)))
      r.add(s + "face " + id_str(face_of(h)) + " is not a live face");
    if (face_of(h) == kOuter && face_of(twin(h)) == kOuter)
      r.add(s + "kOuter on both sides of the edge");
  }
  if (!r.ok()) return r.first;
  if (removed_pairs != removed_edges_) return "removed edge count is out of date";

  // Node records and rotation around nodes.
  for (std::uint32_t i = 0; i < nodes_.size() && r.ok(); ++i) {
    const auto n = NodeId(i);
    const HalfedgeId h0 = node(n).halfedge;
    if (!h0.valid()) {
      if (out_count[i] != 0) r.add(id_str(n) + ": has edges but no halfedge");
      continue;
    }
    if (!live_h(h0) || origin(h0) != n) {
      r.add(id_str(n) + ": halfedge " + id_str(h0) + " does not leave the node");
      continue;
    }
    std::uint32_t k = 0;
    HalfedgeId h = h0;
    do {
      h = twin(prev(h));
      ++k;
    } while (h != h0 && k <= out_count[i]);
    if (k != out_count[i])
      r.add(id_str(n) + ": rotation reaches " + std::to_string(k) + " of " +
            std::to_string(out_count[i]) + " outgoing half-edges");
  }
  if (!r.ok()) return r.first;

  // Face records: every bounded half-edge on exactly one referenced cycle.
  std::vector<bool> seen(nh, false);
  std::uint32_t sum_inner = 0, removed_f = 0;
  auto walk = [&](FaceId f, HalfedgeId start, const char* what) {
    const std::string s = id_str(f) + " " + what + " cycle at " + id_str(start) + ": ";
    if (!live_h(start) || face_of(start) != f) return r.add(s + "not a live half-edge of it");
    std::uint32_t len = 0;
    HalfedgeId h = start;
    do {
      if (seen[h.idx()]) return r.add(s + "reaches " + id_str(h) + " twice or shared");
      seen[h.idx()] = true;
      h = next(h);
      ++len;
    } while (h != start);
    if (len < 3) r.add(s + "has " + std::to_string(len) + " edges (< 3)");
  };
  for (std::uint32_t i = 0; i < faces_.size() && r.ok(); ++i) {
    const auto f = FaceId(i);
    if (is_removed(f)) {
      ++removed_f;
      if (!inner_cycles(f).empty()) r.add(id_str(f) + ": removed but has inner cycles");
      continue;
    }
    walk(f, face(f).halfedge, "outer");
    for (HalfedgeId in : inner_cycles(f)) walk(f, in, "inner");
    sum_inner += std::uint32_t(inner_cycles(f).size());
  }
  if (!r.ok()) return r.first;
  if (removed_f != removed_faces_) return "removed face count is out of date";
  for (std::uint32_t i = 0; i < nh; ++i) {
    const auto h = HalfedgeId(i);
    if (!is_removed(h) && face_of(h) != kOuter && !seen[i])
      return id_str(h) + ": on no cycle referenced by " + id_str(face_of(h));
  }

  // Euler (generalized to several pieces; see the header).
  std::int64_t v = 0, k = 0, c = 0;
  UnionFind uf(nodes_.size());
  for (std::uint32_t i = 0; i < nh; i += 2)
    if (!is_removed(HalfedgeId(i)))
      uf.unite(origin(HalfedgeId(i)).idx(), target(HalfedgeId(i)).idx());
  for (std::uint32_t i = 0; i < nodes_.size(); ++i) {
    if (out_count[i] == 0) continue;
    ++v;
    c += uf.find(i) == i;
  }
  for (std::uint32_t i = 0; i < nh; ++i) {
    if (is_removed(HalfedgeId(i)) || face_of(HalfedgeId(i)) != kOuter || seen[i]) continue;
    ++k;
    for (HalfedgeId h = HalfedgeId(i); !seen[h.idx()]; h = next(h)) seen[h.idx()] = true;
  }
  const std::int64_t e = num_edges(), f = num_faces(), in = sum_inner;
  const std::int64_t lhs = v - e + f - in;
  const std::int64_t rhs = 2 * (c - in) - k;
  if (lhs != rhs) {
    std::ostringstream os;
    os << "Euler: V - E + sum(1 - inner) = " << lhs << " but expected " << rhs << " (V=" << v
       << " E=" << e << " F=" << f << " inner=" << in << " kOuter cycles=" << k
       << " components=" << c << ")";
    return os.str();
  }
  return {};
}

}  // namespace quadra::mesh
