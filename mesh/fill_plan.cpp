// Fill plans: exact checks, quality, and insertion into the DCEL by peeling quads.
#include "mesh/fill_plan.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace quadra::mesh {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_2 to_cgal(const Point2& p) { return {p.x, p.y}; }

/// Directed plan edge u -> v as one 64-bit key.
std::uint64_t edge_key(std::uint32_t u, std::uint32_t v) {
  return (std::uint64_t(u) << 32) | std::uint64_t(v);
}

/// Undirected plan edge key.
std::uint64_t undirected_key(std::uint32_t u, std::uint32_t v) {
  return edge_key(std::min(u, v), std::max(u, v));
}

double corner_jacobian(const Point2& prev, const Point2& p, const Point2& next) {
  const double ax = next.x - p.x, ay = next.y - p.y;
  const double bx = prev.x - p.x, by = prev.y - p.y;
  const double l2 = (ax * ax + ay * ay) * (bx * bx + by * by);
  if (!(l2 > 0.0)) return -1.0;
  return (ax * by - ay * bx) / std::sqrt(l2);
}

/// Peeling state: the remaining face f, its boundary edges in plan terms, created nodes.
class Peeler {
 public:
  Peeler(Dcel& dcel, FaceId f, const FillPlan& plan) : dcel_(dcel), f_(f), plan_(plan) {
    ids_.assign(plan.points.size(), NodeId{});
    const auto hes = dcel.face_halfedges(f);
    if (hes.size() != plan.num_boundary) throw std::logic_error("fill plan: face size mismatch");
    const std::uint32_t nb = plan.num_boundary;
    // Sized once: rehashing these maps dominated the fill of large structured grids.
    edges_.reserve(2 * plan.quads.size() + nb);
    adjacency_.reserve(2 * plan.quads.size() + nb);
    for (std::uint32_t k = 0; k < nb; ++k) {
      ids_[k] = dcel.origin(hes[k]);
      edges_[edge_key(k, (k + 1) % nb)] = hes[k];
    }
    for (std::uint32_t q = 0; q < plan.quads.size(); ++q)
      for (int e = 0; e < 4; ++e) {
        const auto key = undirected_key(plan.quads[q][e], plan.quads[q][(e + 1) % 4]);
        auto& slot = adjacency_.try_emplace(key, std::array<int, 2>{-1, -1}).first->second;
        (slot[0] < 0 ? slot[0] : slot[1]) = int(q);
      }
  }

  /// Peels quads with >= 2 edges on the remaining face first; when only quads with one such
  /// edge are left (e.g. a boundary ring) one is cut together with a neighbour.
  void run() {
    done_.assign(plan_.quads.size(), false);
    for (std::uint32_t q = 0; q < plan_.quads.size(); ++q) work_.push_back(q);
    while (remaining_ > 0) {
      drain();
      if (remaining_ > 0 && !peel_pair())
        throw std::logic_error("fill plan: " + std::to_string(remaining_) +
                               " quads could not be inserted into face " +
                               std::to_string(f_.idx()));
    }
  }

 private:
  bool exists(std::uint32_t u, std::uint32_t v) const { return edges_.count(edge_key(u, v)) != 0; }
  bool created(std::uint32_t node) const { return ids_[node].valid(); }

  void drain() {
    while (!work_.empty()) {
      const std::uint32_t q = work_.front();
      work_.pop_front();
      if (!done_[q] && try_peel(q)) finish(q);
    }
  }

  void finish(std::uint32_t q) {
    done_[q] = true;
    --remaining_;
  }

  /// The arc of existing edges of a cycle: start corner s and length; length 0 if there is
  /// none or it is not one contiguous arc, cycle size if all edges exist.
  std::pair<std::size_t, std::size_t> arc(const std::vector<std::uint32_t>& v) const {
    const std::size_t n = v.size();
    std::array<bool, 8> ex{};  // cycles here are quads (4) or two quads' union (6)
    if (n > ex.size()) throw std::logic_error("fill plan: arc of a cycle longer than 8");
    std::size_t count = 0;
    for (std::size_t e = 0; e < n; ++e) count += (ex[e] = exists(v[e], v[(e + 1) % n]));
    if (count == 0 || count == n) return {0, count};
    std::size_t s = 0;
    while (!(ex[s] && !ex[(s + n - 1) % n])) ++s;
    std::size_t len = 0;
    while (len < n && ex[(s + len) % n]) ++len;
    return {s, len == count ? len : 0};
  }

  /// True if the nodes of v after its arc (corners s+len+1 … s+n−1) are all still to be made.
  bool rest_new(const std::vector<std::uint32_t>& v, std::size_t s, std::size_t len) const {
    for (std::size_t k = s + len + 1; k < s + v.size(); ++k)
      if (created(v[k % v.size()])) return false;
    return true;
  }

  std::vector<std::uint32_t> quad_cycle(std::uint32_t q) const {
    return {plan_.quads[q].begin(), plan_.quads[q].end()};
  }

  /// Cuts the polygon v (a quad, or two quads' union) off the remaining face if its existing
  /// edges form one arc of >= 2 edges and its other nodes are new (the remaining face stays a
  /// disk). Returns the piece, or an invalid id (try later).
  FaceId try_cut(const std::vector<std::uint32_t>& v) {
    const auto [s, len] = arc(v);
    const std::size_t n = v.size();
    if (len < 2 || len == n || !rest_new(v, s, len)) return FaceId{};
    std::vector<std::uint32_t> path;
    for (std::size_t k = s + len; k <= s + n; ++k) path.push_back(v[k % n]);
    return cut(v[s % n], v[(s + 1) % n], v[(s + len - 1) % n], path);
  }

  /// Cuts quad q off the remaining face when possible (see try_cut); false = try later.
  bool try_peel(std::uint32_t q) {
    const auto v = quad_cycle(q);
    if (arc(v).second == 4) return true;  // the remaining face is this quad
    if (try_cut(v).valid()) return true;
    singles_.push_back(q);
    return false;
  }

  /// Splits off the face bounded by the remaining face's arc from edge (a0 -> a1) to the edge
  /// ending at path.front(), closed by the path (path.front() … path.back() == a0; its inner
  /// nodes are new). Returns the new face.
  FaceId cut(std::uint32_t a0, std::uint32_t a1, std::uint32_t before_end,
             const std::vector<std::uint32_t>& path) {
    const HalfedgeId ej = edges_.at(edge_key(a0, a1));
    const HalfedgeId ei = dcel_.next(edges_.at(edge_key(before_end, path.front())));
    const FaceId piece = dcel_.split_face(f_, ei, ej);
    HalfedgeId h = dcel_.prev(ej);  // the new half-edge path.front() -> a0, on the piece's side
    std::vector<HalfedgeId> segs;
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      const HalfedgeId h2 = dcel_.split_edge(h, plan_.points[path[k]]);
      ids_[path[k]] = dcel_.origin(h2);
      segs.push_back(h);
      h = h2;
    }
    segs.push_back(h);
    for (std::size_t i = 0; i < segs.size(); ++i) {
      edges_[edge_key(path[i + 1], path[i])] = dcel_.twin(segs[i]);
      for (int other : adjacency_.at(undirected_key(path[i], path[i + 1])))
        if (other >= 0 && !done_[other]) work_.push_back(std::uint32_t(other));
    }
    return piece;
  }

  /// When every remaining quad waits (e.g. a ring with one boundary edge each): cuts the union
  /// of a quad and a neighbour (a hexagon) off, then splits it along their shared edge.
  bool peel_pair() {
    for (bool full_scan : {false, true}) {
      std::vector<std::uint32_t> order = singles_;
      if (full_scan)
        for (std::uint32_t q = 0; q < plan_.quads.size(); ++q) order.push_back(q);
      singles_.clear();
      for (std::uint32_t q : order)
        if (!done_[q] && peel_with_neighbour(q)) return true;
    }
    return false;
  }

  bool peel_with_neighbour(std::uint32_t q) {
    const PlanQuad& v = plan_.quads[q];
    for (int e = 0; e < 4; ++e) {
      const std::uint32_t u = v[e], w = v[(e + 1) % 4];
      const int other = neighbour(q, u, w);
      if (other < 0 || done_[other]) continue;
      const PlanQuad& o = plan_.quads[other];
      int k = 0;
      while (o[k] != w) ++k;  // o = (w, u, c, d) from k
      const std::vector<std::uint32_t> hex{w, v[(e + 2) % 4], v[(e + 3) % 4],
                                           u, o[(k + 2) % 4], o[(k + 3) % 4]};
      const FaceId piece = try_cut(hex);
      if (!piece.valid()) continue;
      HalfedgeId hu, hw;
      dcel_.traverse_face(piece, [&](HalfedgeId h) {
        if (dcel_.origin(h) == ids_[u]) hu = h;
        if (dcel_.origin(h) == ids_[w]) hw = h;
      });
      dcel_.split_face(piece, hu, hw);
      finish(q);
      finish(std::uint32_t(other));
      return true;
    }
    return false;
  }

  /// The quad other than q on the edge (a, b), or -1.
  int neighbour(std::uint32_t q, std::uint32_t a, std::uint32_t b) const {
    for (int o : adjacency_.at(undirected_key(a, b)))
      if (o >= 0 && std::uint32_t(o) != q) return o;
    return -1;
  }

  Dcel& dcel_;
  FaceId f_;
  const FillPlan& plan_;
  std::vector<NodeId> ids_;
  std::vector<bool> done_;
  std::size_t remaining_ = plan_.quads.size();
  std::deque<std::uint32_t> work_;
  std::vector<std::uint32_t> singles_;  // quads seen with a single edge on the remaining face
  std::unordered_map<std::uint64_t, HalfedgeId> edges_;  // remaining face's cycle, plan terms
  std::unordered_map<std::uint64_t, std::array<int, 2>> adjacency_{};
};

}  // namespace

int detail::exact_orientation_cgal(const Point2& a, const Point2& b, const Point2& c) {
  return int(CGAL::orientation(to_cgal(a), to_cgal(b), to_cgal(c)));
}

bool strictly_between(const Point2& a, const Point2& b, const Point2& c) {
  return CGAL::collinear_are_strictly_ordered_along_line(to_cgal(a), to_cgal(b), to_cgal(c));
}

double scaled_jacobian(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return std::min({corner_jacobian(d, a, b), corner_jacobian(a, b, c), corner_jacobian(b, c, d),
                   corner_jacobian(c, d, a)});
}

bool plan_is_valid(const FillPlan& plan) {
  const auto& p = plan.points;
  return std::all_of(plan.quads.begin(), plan.quads.end(), [&](const PlanQuad& q) {
    return strictly_convex_quad(p[q[0]], p[q[1]], p[q[2]], p[q[3]]);
  });
}

double plan_min_scaled_jacobian(const FillPlan& plan) {
  if (plan.quads.empty()) return -2.0;
  double lo = 1.0;
  for (const PlanQuad& q : plan.quads) {
    const auto& p = plan.points;
    lo = std::min(lo, scaled_jacobian(p[q[0]], p[q[1]], p[q[2]], p[q[3]]));
  }
  return lo;
}

double plan_score(const FillPlan& plan) {
  if (plan.quads.empty()) return -2.0;
  double lo = 1.0, sum = 0.0;
  for (const PlanQuad& q : plan.quads) {
    const auto& p = plan.points;
    const double sj = scaled_jacobian(p[q[0]], p[q[1]], p[q[2]], p[q[3]]);
    lo = std::min(lo, sj);
    sum += sj;
  }
  return lo + 1e-3 * sum / double(plan.quads.size());
}

std::vector<Point2> face_points(const Dcel& dcel, FaceId f) {
  std::vector<Point2> pts;
  pts.reserve(16);
  dcel.traverse_face(f, [&](HalfedgeId h) { pts.push_back(dcel.point(dcel.origin(h))); });
  return pts;
}

void apply_fill_plan(Dcel& dcel, FaceId f, const FillPlan& plan) {
  if (plan.quads.size() == 1 && plan.num_boundary == 4) return;
  Peeler(dcel, f, plan).run();
  if (dcel.face_size(f) != 4)
    throw std::logic_error("fill plan: face " + std::to_string(f.idx()) + " left with " +
                           std::to_string(dcel.face_size(f)) + " edges");
}

}  // namespace quadra::mesh
