// Transfinite interpolation (discrete Coons patch) with boundary-spacing-aware parameters.
#include "mesh/structured_fill.hpp"

#include <cmath>
#include <numbers>

namespace quadra::mesh {

namespace {

/// Interior angle in degrees at ring[i] (180 for a flat node).
double interior_angle_deg(const std::vector<Point2>& ring, std::size_t i) {
  const std::size_t n = ring.size();
  const Point2& a = ring[(i + n - 1) % n];
  const Point2& b = ring[i];
  const Point2& c = ring[(i + 1) % n];
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
  const double turn = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  return 180.0 - turn * 180.0 / std::numbers::pi;
}

/// Ring positions start, start + dir, … (steps + 1 of them), modulo the ring size.
std::vector<std::uint32_t> walk(std::size_t nr, std::size_t start, std::size_t steps, int dir) {
  std::vector<std::uint32_t> out;
  for (std::size_t k = 0; k <= steps; ++k)
    out.push_back(std::uint32_t((start + (dir > 0 ? k : nr * (steps + 1) - k)) % nr));
  return out;
}

/// The points at the given ring positions.
std::vector<Point2> at(const std::vector<Point2>& ring, const std::vector<std::uint32_t>& idx) {
  std::vector<Point2> out;
  for (std::uint32_t i : idx) out.push_back(ring[i]);
  return out;
}

/// Normalized cumulative arc length along a polyline, 0 … 1.
std::vector<double> arc_params(const std::vector<Point2>& pts) {
  std::vector<double> t(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i)
    t[i] = t[i - 1] + std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
  for (double& v : t) v /= t.back();
  return t;
}

}  // namespace

std::optional<std::array<std::size_t, 4>> structured_corners(const std::vector<Point2>& ring) {
  const std::size_t n = ring.size();
  std::array<std::size_t, 4> c{};
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (interior_angle_deg(ring, i) >= kCornerAngleDeg) continue;
    if (exact_orientation(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]) <= 0) return {};
    if (k == 4) return {};
    c[k++] = i;
  }
  if (k != 4) return {};
  auto count = [&](int s) { return (c[(s + 1) % 4] + n - c[s]) % n; };
  if (count(0) != count(2) || count(1) != count(3)) return {};
  return c;
}

FillPlan structured_plan(const std::vector<Point2>& ring, const std::array<std::size_t, 4>& c) {
  const std::size_t nr = ring.size();
  const std::size_t n = (c[1] + nr - c[0]) % nr, m = (c[2] + nr - c[1]) % nr;
  // Sides as grid lines: bottom c0->c1, right c1->c2, top c3->c2, left c0->c3.
  const auto ib = walk(nr, c[0], n, +1), ir = walk(nr, c[1], m, +1);
  const auto it = walk(nr, c[3], n, -1), il = walk(nr, c[0], m, -1);
  const auto bottom = at(ring, ib), right = at(ring, ir), top = at(ring, it), left = at(ring, il);
  const auto ub = arc_params(bottom), ut = arc_params(top);
  const auto vl = arc_params(left), vr = arc_params(right);

  FillPlan plan;
  plan.points = ring;
  plan.num_boundary = std::uint32_t(nr);
  // Sized once: at 1e6 quads, growth by doubling would leave up to twice the memory behind.
  plan.points.reserve(nr + (n - 1) * (m - 1));
  plan.quads.reserve(n * m);
  // Grid node (i, j) as a plan point index, in one flat array (row j = m + 1 entries apart).
  std::vector<std::uint32_t> ids((n + 1) * (m + 1));
  auto id = [&](std::size_t i, std::size_t j) -> std::uint32_t& { return ids[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) id(i, 0) = ib[i], id(i, m) = it[i];
  for (std::size_t j = 0; j <= m; ++j) id(0, j) = il[j], id(n, j) = ir[j];
  const Point2 &p00 = bottom.front(), &p10 = bottom.back(), &p11 = top.back(), &p01 = top.front();
  for (std::size_t i = 1; i < n; ++i)
    for (std::size_t j = 1; j < m; ++j) {
      const double du = ut[i] - ub[i], dv = vr[j] - vl[j];
      const double u = (ub[i] + vl[j] * du) / (1.0 - dv * du);
      const double v = vl[j] + u * dv;
      const double w00 = (1 - u) * (1 - v), w10 = u * (1 - v), w11 = u * v, w01 = (1 - u) * v;
      auto coons = [&](auto coord) {
        return (1 - v) * coord(bottom[i]) + v * coord(top[i]) + (1 - u) * coord(left[j]) +
               u * coord(right[j]) -
               (w00 * coord(p00) + w10 * coord(p10) + w11 * coord(p11) + w01 * coord(p01));
      };
      const Point2 p{coons([](const Point2& q) { return q.x; }),
                     coons([](const Point2& q) { return q.y; })};
      id(i, j) = std::uint32_t(plan.points.size());
      plan.points.push_back(p);
    }
  for (std::size_t j = 0; j < m; ++j)
    for (std::size_t i = 0; i < n; ++i)
      plan.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return plan;
}

}  // namespace quadra::mesh
