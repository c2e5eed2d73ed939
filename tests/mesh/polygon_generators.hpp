#pragma once
// Random polygon families for the mesher's property tests: star-shaped, simple by 2-opt,
// orthogonal, spirals, combs, and stars with holes. Deterministic for a given seed.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/point.hpp"
#include "geometry/predicates.hpp"

namespace quadra::test {

using geometry::Point2;
/// Rings as written to a file: outer first (any orientation), then holes.
using Rings = std::vector<std::vector<Point2>>;

/// A double in [0, 1) from the generator's top 53 bits: the same on every standard library
/// (std::uniform_real_distribution is not), for tests whose golden values depend on it.
inline double unit_double(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1p-53; }

/// Star-shaped about the origin: n sorted random angles, radii in [r_min, 1].
inline Rings random_star(std::mt19937& rng, int n, double r_min = 0.3) {
  std::uniform_real_distribution<double> ang(0.0, 2 * std::numbers::pi), rad(r_min, 1.0);
  std::vector<double> a(n);
  for (double& x : a) x = ang(rng);
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
  std::vector<Point2> ring;
  for (double t : a) {
    const double r = rad(rng);
    ring.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return {ring};
}

/// A star with one or two small holes inside its kernel disk (radius r_min).
inline Rings random_star_with_holes(std::mt19937& rng, int n, int holes) {
  Rings rings = random_star(rng, n, 0.5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int h = 0; h < holes; ++h) {
    const double cx = (h == 0 ? -0.2 : 0.2) + 0.02 * u(rng), cy = 0.05 * u(rng), s = 0.08;
    const int k = 3 + h;  // a triangle, then a square
    std::vector<Point2> hole;
    for (int i = 0; i < k; ++i) {
      const double t = 2 * std::numbers::pi * i / k + 0.3 * u(rng);
      hole.push_back({cx + s * std::cos(t), cy + s * std::sin(t)});
    }
    rings.push_back(hole);
  }
  return rings;
}

/// Random simple polygon: random points in the unit square, untangled by 2-opt moves.
inline Rings random_two_opt(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Point2> p(n);
  for (auto& q : p) q = {u(rng), u(rng)};
  for (int pass = 0; pass < 200; ++pass) {
    bool changed = false;
    for (int i = 0; i < n; ++i)
      for (int j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;
        const Point2 a = p[i], b = p[i + 1], c = p[j], d = p[(j + 1) % n];
        if (geometry::segments_cross_properly(a, b, c, d)) {
          std::reverse(p.begin() + i + 1, p.begin() + j + 1);
          changed = true;
        }
      }
    if (!changed) break;
  }
  return {p};
}

/// Orthogonal "skyline": columns of random integer heights on a unit grid, scaled.
inline Rings random_orthogonal(std::mt19937& rng, int columns) {
  std::uniform_int_distribution<int> h(1, 6);
  std::vector<int> height(columns);
  for (int& x : height) x = h(rng);
  std::vector<Point2> ring{{0, 0}, {double(columns), 0}};
  for (int c = columns - 1; c >= 0; --c) {
    ring.push_back({double(c + 1), double(height[c])});
    ring.push_back({double(c), double(height[c])});
  }
  // Drop the collinear duplicates where neighbouring columns have equal heights.
  std::vector<Point2> out;
  for (const Point2& q : ring)
    if (out.empty() || !(out.back() == q)) out.push_back(q);
  for (Point2& q : out) q = {q.x / columns, q.y / 6.0};
  return {out};
}

/// An Archimedean spiral corridor of given turns and width.
inline Rings spiral(int turns, double width, int steps_per_turn = 24) {
  std::vector<Point2> outer, inner;
  const int steps = turns * steps_per_turn;
  for (int i = 0; i <= steps; ++i) {
    const double t = 2 * std::numbers::pi * i / steps_per_turn;
    const double r = 0.2 + 0.1 * t / (2 * std::numbers::pi);
    outer.push_back({(r + width) * std::cos(t), (r + width) * std::sin(t)});
    inner.push_back({r * std::cos(t), r * std::sin(t)});
  }
  std::vector<Point2> ring(outer.begin(), outer.end());
  ring.insert(ring.end(), inner.rbegin(), inner.rend());
  return {ring};
}

/// A comb of `teeth` teeth of relative width w and depth d.
inline Rings comb(int teeth, double w, double d) {
  std::vector<Point2> ring{{0, 0}, {1, 0}, {1, 1}};
  const double pitch = 1.0 / teeth;
  for (int t = teeth - 1; t >= 0; --t) {
    const double x0 = t * pitch;
    ring.push_back({x0 + pitch * (0.5 + w / 2), 1});
    ring.push_back({x0 + pitch * (0.5 + w / 2), 1 - d});
    ring.push_back({x0 + pitch * (0.5 - w / 2), 1 - d});
    ring.push_back({x0 + pitch * (0.5 - w / 2), 1});
  }
  ring.push_back({0, 1});
  return {ring};
}

}  // namespace quadra::test
