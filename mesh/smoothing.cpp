// Validity-guarded smoothing of interior nodes (DESIGN §7, docs/algorithms-fill.md).
//
// Per interior node P (every incident face a quad, no boundary edge at P), O(valence):
//  * target T_a: angle-based (Zhou–Shimada): for each vertex V of P's link polygon (edge and
//    diagonal neighbours, CCW), rotate P about V onto the bisector of the link angle at V; T_a is
//    the mean of these rotated positions;
//  * target T_l: the mean of the edge neighbours (plain Laplacian).
//  * an ascent step on (worst + mean/10 incident scaled Jacobian), by central differences.
// Each is tried with backtracking (full step, 1/2, 1/4, 1/8) in that order; the first is accepted
// if every incident quad stays strictly convex (exact orientation of all corners) and the
// incident quads' minimum scaled Jacobian does not decrease (when it stays equal, their sum must
// increase, so a sweep never cycles). Sweeps in node id order; stops early if nothing moved.
#include "mesh/smoothing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include "mesh/fill_plan.hpp"

namespace quadra::mesh {

namespace {

/// The incident quads of a node as (A, B, C) around it, CCW; empty if not interior or not quads.
using Wedge = std::array<NodeId, 3>;

std::vector<Wedge> interior_wedges(const Dcel& dcel, NodeId n) {
  std::vector<Wedge> out;
  bool ok = true;
  dcel.for_each_outgoing(n, [&](HalfedgeId h) {
    if (!ok) return;
    const HalfedgeId h1 = dcel.next(h), h2 = dcel.next(h1), h3 = dcel.next(h2);
    if (dcel.is_boundary(h) || dcel.face_of(h) == kOuter || dcel.next(h3) != h) {
      ok = false;
      return;
    }
    out.push_back({dcel.target(h), dcel.target(h1), dcel.target(h2)});
  });
  if (!ok || out.size() < 3) out.clear();
  return out;
}

struct LocalQuality {
  bool valid = true;
  double min_sj = 1.0;
  double sum_sj = 0.0;
};

LocalQuality local_quality(const Dcel& dcel, const Point2& p, const std::vector<Wedge>& ws) {
  LocalQuality q;
  for (const Wedge& w : ws) {
    const Point2 a = dcel.point(w[0]), b = dcel.point(w[1]), c = dcel.point(w[2]);
    if (!strictly_convex_quad(p, a, b, c)) return {false, -2.0, 0.0};
    const double sj = scaled_jacobian(p, a, b, c);
    q.min_sj = std::min(q.min_sj, sj);
    q.sum_sj += sj;
  }
  return q;
}

/// CCW angle from u to w in [0, 2π).
double ccw_angle(double ux, double uy, double wx, double wy) {
  double a = std::atan2(ux * wy - uy * wx, ux * wx + uy * wy);
  return a < 0.0 ? a + 2.0 * std::numbers::pi : a;
}

/// Angle-based target: mean over the link vertices of P rotated onto the link-angle bisector.
Point2 angle_target(const Dcel& dcel, const Point2& p, const std::vector<Wedge>& ws) {
  std::vector<Point2> link;
  for (const Wedge& w : ws) link.push_back(dcel.point(w[0])), link.push_back(dcel.point(w[1]));
  const std::size_t n = link.size();
  Point2 t{0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &v = link[i], &vm = link[(i + n - 1) % n], &vp = link[(i + 1) % n];
    const double ux = p.x - v.x, uy = p.y - v.y;
    const double a_minus = ccw_angle(ux, uy, vm.x - v.x, vm.y - v.y);
    const double a_plus = ccw_angle(vp.x - v.x, vp.y - v.y, ux, uy);
    const double th = 0.5 * (a_minus - a_plus), c = std::cos(th), s = std::sin(th);
    t.x += v.x + c * ux - s * uy;
    t.y += v.y + s * ux + c * uy;
  }
  return {t.x / double(n), t.y / double(n)};
}

Point2 laplacian_target(const Dcel& dcel, const std::vector<Wedge>& ws) {
  Point2 t{0.0, 0.0};
  for (const Wedge& w : ws) t.x += dcel.point(w[0]).x, t.y += dcel.point(w[0]).y;
  return {t.x / double(ws.size()), t.y / double(ws.size())};
}

Point2 towards(const Point2& a, const Point2& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

bool better(const LocalQuality& now, const LocalQuality& old) {
  if (!now.valid || now.min_sj < old.min_sj) return false;
  return now.min_sj > old.min_sj || now.sum_sj > old.sum_sj;
}

/// Objective of the ascent step: worst incident scaled Jacobian plus a tenth of their mean.
double objective(const LocalQuality& q, std::size_t n) {
  return q.valid ? q.min_sj + 0.1 * q.sum_sj / double(n) : -10.0;
}

/// Ascent direction of the objective by central differences, scaled to the local edge length.
Point2 ascent_target(const Dcel& dcel, const Point2& p, const std::vector<Wedge>& ws) {
  double len = 0.0;
  for (const Wedge& w : ws) len += std::hypot(dcel.point(w[0]).x - p.x, dcel.point(w[0]).y - p.y);
  len /= double(ws.size());
  const double h = 1e-4 * len;
  auto f = [&](double dx, double dy) {
    return objective(local_quality(dcel, {p.x + dx, p.y + dy}, ws), ws.size());
  };
  const double gx = f(h, 0) - f(-h, 0), gy = f(0, h) - f(0, -h), g = std::hypot(gx, gy);
  if (!(g > 0.0)) return p;
  return {p.x + 0.2 * len * gx / g, p.y + 0.2 * len * gy / g};
}

/// Tries the candidates for one node; returns true if it moved. Candidates: the angle-based
/// and Laplacian targets, then an ascent step, each with backtracking (1, 1/2, 1/4, 1/8).
bool smooth_node(Dcel& dcel, NodeId n, const std::vector<Wedge>& ws) {
  const Point2 p = dcel.point(n);
  const LocalQuality old = local_quality(dcel, p, ws);
  const Point2 targets[] = {angle_target(dcel, p, ws), laplacian_target(dcel, ws)};
  auto try_towards = [&](const Point2& target) {
    for (double t : {1.0, 0.5, 0.25, 0.125}) {
      const Point2 cand = towards(p, target, t);
      if (!std::isfinite(cand.x) || !std::isfinite(cand.y) || cand == p) continue;
      if (better(local_quality(dcel, cand, ws), old)) {
        dcel.set_point(n, cand);
        return true;
      }
    }
    return false;
  };
  for (const Point2& target : targets)
    if (try_towards(target)) return true;
  return try_towards(ascent_target(dcel, p, ws));
}

}  // namespace

void smooth(Dcel& dcel, int iterations) {
  std::vector<std::pair<NodeId, std::vector<Wedge>>> interior;
  for (std::uint32_t i = 0; i < dcel.node_capacity(); ++i) {
    const NodeId n{i};
    if (dcel.is_removed(n) || !dcel.node(n).halfedge.valid()) continue;
    if (auto ws = interior_wedges(dcel, n); !ws.empty()) interior.emplace_back(n, std::move(ws));
  }
  for (int it = 0; it < iterations; ++it) {
    bool moved = false;
    for (const auto& [n, ws] : interior) moved |= smooth_node(dcel, n, ws);
    if (!moved) break;
  }
}

}  // namespace quadra::mesh
