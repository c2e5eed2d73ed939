// Isotherm tracing (fem/isotherms.cpp): vertices on edges at their level, closed or boundary
// ends, no crossings between levels, agreement with a brute-force marching squares, the saddle
// pairing against the bilinear interpolant, levels through nodes, and the work counter.
#include "fem/isotherms.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include "fem/heat_solver.hpp"
#include "fem/point_value.hpp"
#include "fem/problem_mesh.hpp"
#include "fem/problem_reader.hpp"
#include "fem/problem_support.hpp"
#include "fem/quad_grid.hpp"
#include "geometry/input_error.hpp"

namespace {

using quadra::fem::compute_isotherms;
using quadra::fem::Isotherms;
using quadra::fem::SaddleRule;
using quadra::geometry::Point2;
using quadra::mesh::QuadMesh;
using quadra::test::quad_grid;
using quadra::test::sample;

using Key = std::pair<std::uint32_t, std::uint32_t>;

Key key(std::uint32_t a, std::uint32_t b) { return {std::min(a, b), std::max(a, b)}; }

/// Undirected mesh edges with the number of quads using each.
std::map<Key, int> edge_use(const QuadMesh& mesh) {
  std::map<Key, int> use;
  for (const auto& q : mesh.quads)
    for (int i = 0; i < 4; ++i) ++use[key(q[i], q[(i + 1) % 4])];
  return use;
}

double cross(Point2 o, Point2 a, Point2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Closed segments pq and rs share a point.
bool segments_meet(Point2 p, Point2 q, Point2 r, Point2 s) {
  const double d1 = cross(p, q, r), d2 = cross(p, q, s), d3 = cross(r, s, p), d4 = cross(r, s, q);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on = [](Point2 a, Point2 b, Point2 c) {  // c on segment ab, given collinear
    return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
           c.y <= std::max(a.y, b.y);
  };
  return (d1 == 0 && on(p, q, r)) || (d2 == 0 && on(p, q, s)) || (d3 == 0 && on(r, s, p)) ||
         (d4 == 0 && on(r, s, q));
}

/// Every property the issue asks of a set of isotherms on any mesh.
void expect_valid_isotherms(const QuadMesh& mesh, const std::vector<double>& t,
                            const Isotherms& iso) {
  const auto use = edge_use(mesh);
  std::vector<bool> boundary_node(mesh.nodes.size(), false);
  for (const auto& [e, n] : use)
    if (n == 1) boundary_node[e.first] = boundary_node[e.second] = true;
  ASSERT_FALSE(iso.lines.empty());

  // Per (quad, level): the segments drawn there, to check crossings and repeats.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::pair<Point2, Point2>>> in_quad;
  for (const auto& line : iso.lines) {
    const std::size_t n = line.points.size();
    ASSERT_EQ(line.edges.size(), n);
    ASSERT_EQ(line.quads.size(), line.closed ? n : n - 1);
    ASSERT_GE(n, 2u);
    EXPECT_EQ(line.level, iso.levels[line.level_index]);
    const double c = line.level;
    // 1. Every vertex on a mesh edge, the edge's linear interpolation equal to the level.
    for (std::size_t i = 0; i < n; ++i) {
      const auto [a, b] = line.edges[i];
      const Point2 p = line.points[i];
      if (a == b) {
        EXPECT_EQ(p, mesh.nodes[a]);
        EXPECT_EQ(t[a], c) << "a vertex at a node is where the node's value is the level";
        continue;
      }
      ASSERT_TRUE(use.count(key(a, b))) << "(" << a << ", " << b << ") is not a mesh edge";
      const Point2 pa = mesh.nodes[a], pb = mesh.nodes[b];
      const double len = std::hypot(pb.x - pa.x, pb.y - pa.y);
      EXPECT_LE(std::abs(cross(pa, pb, p)) / len, 1e-12 * len) << "off the edge";
      const double s = std::hypot(p.x - pa.x, p.y - pa.y) / len;
      ASSERT_GE(s, 0.0);
      ASSERT_LE(s, 1.0);
      const double interpolated = t[a] + s * (t[b] - t[a]);
      const double scale = std::max({std::abs(c), std::abs(t[a]), std::abs(t[b])});
      EXPECT_LE(std::abs(interpolated - c), 1e-12 * scale) << "level " << c;
    }
    // No zero-length segment; a point repeats only where the line passes a node twice (a level
    // through a node where four crossings meet).
    std::set<std::pair<double, double>> seen;
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 p = line.points[i];
      if (line.closed || i + 1 < n) {
        EXPECT_FALSE(p == line.points[(i + 1) % n]) << "zero length";
      }
      if (!seen.insert({p.x, p.y}).second) {
        EXPECT_EQ(line.edges[i].a, line.edges[i].b) << "a point inside an edge repeated";
      }
    }
    // 2. Closed, or both ends on the boundary.
    if (!line.closed) {
      for (const std::size_t i : {std::size_t(0), n - 1}) {
        const auto [a, b] = line.edges[i];
        const bool on_boundary = a == b ? bool(boundary_node[a]) : use.at(key(a, b)) == 1;
        EXPECT_TRUE(on_boundary) << "an open line ends inside the mesh, level " << c;
      }
    }
    for (std::size_t i = 0; i < line.quads.size(); ++i) {
      const Point2 p = line.points[i], q = line.points[(i + 1) % n];
      // The segment lies in the quad it is recorded for (its midpoint does).
      quadra::fem::QuadCorners corners;
      for (int k = 0; k < 4; ++k) corners[k] = mesh.nodes[mesh.quads[line.quads[i]][k]];
      EXPECT_TRUE(quadra::fem::locate_in_quad(corners, {(p.x + q.x) / 2, (p.y + q.y) / 2}));
      in_quad[{line.quads[i], line.level_index}].emplace_back(p, q);
    }
  }
  // 3. A line of one level passes through a quad once, twice only in a saddle quad and then by
  // two disjoint segments; lines of different levels never meet.
  std::map<std::uint32_t, std::vector<std::pair<std::uint32_t, std::pair<Point2, Point2>>>> by_quad;
  for (const auto& [ql, segs] : in_quad) {
    const auto [q, level] = ql;
    ASSERT_LE(segs.size(), 2u);
    if (segs.size() == 2) {
      int changes = 0;
      for (int k = 0; k < 4; ++k)
        changes += (t[mesh.quads[q][k]] >= iso.levels[level]) !=
                   (t[mesh.quads[q][(k + 1) % 4]] >= iso.levels[level]);
      EXPECT_EQ(changes, 4) << "two passes through quad " << q << " that is no saddle";
      EXPECT_FALSE(segments_meet(segs[0].first, segs[0].second, segs[1].first, segs[1].second));
    }
    for (const auto& s : segs) by_quad[q].push_back({level, s});
  }
  for (const auto& [q, segs] : by_quad)
    for (std::size_t i = 0; i < segs.size(); ++i)
      for (std::size_t j = i + 1; j < segs.size(); ++j)
        if (segs[i].first != segs[j].first) {
          EXPECT_FALSE(segments_meet(segs[i].second.first, segs[i].second.second,
                                     segs[j].second.first, segs[j].second.second))
              << "levels " << iso.levels[segs[i].first] << " and " << iso.levels[segs[j].first]
              << " meet in quad " << q;
        }
}

double wavy(double x, double y) {
  return std::sin(5.0 * x + 1.0) * std::cos(4.0 * y - 0.5) + 0.3 * x * y;
}

TEST(Isotherms, StraightLineOfALinearField) {
  const QuadMesh mesh = quad_grid(10, 10);
  const auto t = sample(mesh, [](double x, double) { return x; });
  const Isotherms iso = compute_isotherms(mesh, t, {0.55});
  ASSERT_EQ(iso.lines.size(), 1u);
  const auto& line = iso.lines[0];
  EXPECT_FALSE(line.closed);
  ASSERT_EQ(line.points.size(), 11u);  // one crossing on each of the 11 horizontal grid lines
  for (const Point2 p : line.points) EXPECT_NEAR(p.x, 0.55, 1e-14);
  EXPECT_EQ(iso.work.edges_visited, 220u);  // 2 × 10 × 11 edges, each once
  EXPECT_EQ(iso.work.crossings, 11u);
  expect_valid_isotherms(mesh, t, iso);
}

/// Random nodal values in [0, 1): saddle quads everywhere.
std::vector<double> random_values(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = u(rng);
  return v;
}

TEST(Isotherms, ValidOnAMovedGridWithSaddles) {
  const QuadMesh mesh = quad_grid(40, 30, 0.3);
  const auto t = sample(mesh, wavy);
  const Isotherms iso = compute_isotherms(mesh, t, quadra::fem::levels_inside(-1.2, 1.2, 15));
  expect_valid_isotherms(mesh, t, iso);
  // Around a maximum the lines close.
  EXPECT_TRUE(
      std::any_of(iso.lines.begin(), iso.lines.end(), [](const auto& l) { return l.closed; }));
  // Random values: many saddle quads, for every rule.
  const auto r = random_values(mesh.nodes.size(), 11);
  for (const SaddleRule rule : {SaddleRule::Decider, SaddleRule::Mean}) {
    const Isotherms noisy = compute_isotherms(mesh, r, quadra::fem::levels_inside(0, 1, 9), rule);
    EXPECT_GT(noisy.work.saddles, 50u) << "the test must meet saddles";
    expect_valid_isotherms(mesh, r, noisy);
  }
}

TEST(Isotherms, ValidOnTheDirectMeshersMeshWithAHole) {
  // A square plate with a square hole: hot outer edge 0, hole cooled by convection.
  const auto problem = quadra::test::problem_from_json(
      R"({"polygon": [[0,0],[1,0],[1,1],[0,1]], "holes": [[[0.35,0.3],[0.65,0.3],[0.65,0.7],[0.35,0.7]]],
          "element_size": 0.04, "material": {"k": 1, "Q": 20},
          "boundary": [{"edges": [0], "type": "dirichlet", "T": 100},
                       {"hole": 0, "edges": "all", "type": "convective", "h": 5, "T_inf": 10}]})");
  const QuadMesh mesh = quadra::fem::make_problem_mesh(problem);
  const auto solution = quadra::fem::solve_heat(mesh, problem);
  const auto [lo, hi] =
      std::minmax_element(solution.temperature.begin(), solution.temperature.end());
  const Isotherms iso =
      compute_isotherms(mesh, solution.temperature, quadra::fem::levels_inside(*lo, *hi, 12));
  EXPECT_EQ(iso.levels.size(), 12u);
  expect_valid_isotherms(mesh, solution.temperature, iso);
  // Also the exact node value of every tenth node as a level: lines through nodes.
  std::vector<double> node_levels;
  for (std::size_t i = 0; i < solution.temperature.size(); i += 10)
    node_levels.push_back(solution.temperature[i]);
  // Levels an ulp apart (two nodes of equal temperature but for rounding) have crossings that
  // round to the same points, so "never meet" cannot hold for them: keep one of each cluster.
  std::sort(node_levels.begin(), node_levels.end());
  node_levels.erase(std::unique(node_levels.begin(), node_levels.end(),
                                [&](double x, double y) { return y - x <= 1e-9 * (*hi - *lo); }),
                    node_levels.end());
  const Isotherms at_nodes = compute_isotherms(mesh, solution.temperature, node_levels);
  expect_valid_isotherms(mesh, solution.temperature, at_nodes);
}

TEST(Isotherms, LevelsThroughNodesGiveOneVertexAndNoZeroLengthSegment) {
  // Integer values and integer levels: crossings land on nodes everywhere.
  const QuadMesh mesh = quad_grid(12, 9);
  std::mt19937 rng(7);
  std::vector<double> t(mesh.nodes.size());
  for (double& v : t) v = double(rng() % 5);
  const Isotherms iso = compute_isotherms(mesh, t, {1.0, 2.0, 3.0});
  std::size_t at_nodes = 0;
  for (const auto& l : iso.lines)
    for (const auto& e : l.edges) at_nodes += e.a == e.b;
  EXPECT_GT(at_nodes, 10u) << "the test must put vertices at nodes";
  expect_valid_isotherms(mesh, t, iso);

  // A single hot node at exactly the level: a point, not a line (no zero-length loop).
  std::vector<double> peak(mesh.nodes.size(), 0.0);
  peak[5 * 13 + 6] = 1.0;
  EXPECT_TRUE(compute_isotherms(mesh, peak, {1.0}).lines.empty());
  // T = x with the level on a column of nodes: one line through the 10 nodes of x = 0.5.
  const QuadMesh square = quad_grid(10, 9);
  const Isotherms column =
      compute_isotherms(square, sample(square, [](double x, double) { return x; }), {0.5});
  ASSERT_EQ(column.lines.size(), 1u);
  EXPECT_EQ(column.lines[0].points.size(), 10u);
  for (const auto& e : column.lines[0].edges) EXPECT_EQ(e.a, e.b);
}

/// One segment as a sorted pair of points, for set comparison.
using Seg = std::pair<std::pair<double, double>, std::pair<double, double>>;
Seg seg(Point2 p, Point2 q) {
  auto a = std::make_pair(p.x, p.y), b = std::make_pair(q.x, q.y);
  return a < b ? Seg{a, b} : Seg{b, a};
}

/// Marching squares with the asymptotic decider, written out cell by cell for a grid.
std::multiset<Seg> marching_squares(const QuadMesh& grid, int nx, int ny,
                                    const std::vector<double>& t,
                                    const std::vector<double>& levels) {
  std::multiset<Seg> out;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::uint32_t c[4] = {std::uint32_t(j * (nx + 1) + i),
                                  std::uint32_t(j * (nx + 1) + i + 1),
                                  std::uint32_t((j + 1) * (nx + 1) + i + 1),
                                  std::uint32_t((j + 1) * (nx + 1) + i)};  // SW SE NE NW
      for (const double level : levels) {
        bool above[4];
        for (int k = 0; k < 4; ++k) above[k] = t[c[k]] >= level;
        Point2 x[4];
        bool has[4];
        for (int k = 0; k < 4; ++k) {  // side k joins corners k and k + 1
          std::uint32_t a = c[k], b = c[(k + 1) % 4];
          has[k] = above[k] != above[(k + 1) % 4];
          if (!has[k]) continue;
          if (t[a] > t[b]) std::swap(a, b);
          const Point2 pa = grid.nodes[a], pb = grid.nodes[b];
          const double s = (level - t[a]) / (t[b] - t[a]);
          x[k] = level == t[b] ? pb : Point2{pa.x + s * (pb.x - pa.x), pa.y + s * (pb.y - pa.y)};
        }
        std::vector<int> sides;
        for (int k = 0; k < 4; ++k)
          if (has[k]) sides.push_back(k);
        auto add = [&](int k, int l) {
          if (!(x[k] == x[l])) out.insert(seg(x[k], x[l]));
        };
        if (sides.size() == 2) add(sides[0], sides[1]);
        if (sides.size() == 4) {
          const double f0 = t[c[0]], f1 = t[c[1]], f2 = t[c[2]], f3 = t[c[3]];
          const double saddle = (f0 * f2 - f1 * f3) / (f0 + f2 - f1 - f3);
          if ((saddle >= level) == above[0]) {  // the centre joins corners 0 and 2
            add(0, 1);
            add(2, 3);
          } else {
            add(3, 0);
            add(1, 2);
          }
        }
      }
    }
  return out;
}

std::multiset<Seg> segments_of(const Isotherms& iso) {
  std::multiset<Seg> out;
  for (const auto& l : iso.lines)
    for (std::size_t i = 0; i < l.quads.size(); ++i)
      out.insert(seg(l.points[i], l.points[(i + 1) % l.points.size()]));
  return out;
}

std::vector<double> levels_inside01() { return quadra::fem::levels_inside(0, 1, 9); }

TEST(Isotherms, StructuredGridEqualsBruteForceMarchingSquares) {
  const int nx = 23, ny = 17;
  const QuadMesh grid = quad_grid(nx, ny, 0.0, -1.0, -0.5, 2.0, 1.5);
  const auto t = sample(grid, wavy);
  const std::vector<double> levels = quadra::fem::levels_inside(-1.0, 1.0, 9);
  const Isotherms iso = compute_isotherms(grid, t, levels);
  const auto reference = marching_squares(grid, nx, ny, t, levels);
  EXPECT_EQ(segments_of(iso).size(), reference.size());
  EXPECT_TRUE(segments_of(iso) == reference);

  // Random values: saddle quads everywhere, each paired as the reference pairs it.
  const auto r = random_values(grid.nodes.size(), 5);
  const Isotherms noisy = compute_isotherms(grid, r, levels_inside01());
  EXPECT_GT(noisy.work.saddles, 30u);
  EXPECT_TRUE(segments_of(noisy) == marching_squares(grid, nx, ny, r, levels_inside01()));
  // The corner-mean rule differs somewhere: the comparison can fail.
  EXPECT_FALSE(segments_of(compute_isotherms(grid, r, levels_inside01(), SaddleRule::Mean)) ==
               marching_squares(grid, nx, ny, r, levels_inside01()));

  // Integer data: levels through nodes, many saddles, same answer.
  std::mt19937 rng(3);
  std::vector<double> ints(grid.nodes.size());
  for (double& v : ints) v = double(rng() % 4);
  const std::vector<double> int_levels{0.5, 1.0, 1.5, 2.0, 2.5};
  EXPECT_TRUE(segments_of(compute_isotherms(grid, ints, int_levels)) ==
              marching_squares(grid, nx, ny, ints, int_levels));
}

/// The saddle cases of the issue, values at SW, SE, NW, NE, level 0.5: each segment's two ends
/// must lie on one branch of the bilinear interpolant's hyperbola, i.e. in one quadrant around
/// its saddle point.
bool pairs_follow_the_bilinear(const std::array<double, 4>& sw_se_nw_ne, SaddleRule rule) {
  QuadMesh unit;
  unit.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // SW SE NE NW
  unit.quads = {{0, 1, 2, 3}};
  const auto [sw, se, nw, ne] = sw_se_nw_ne;
  const std::vector<double> t{sw, se, ne, nw};
  const Isotherms iso = compute_isotherms(unit, t, {0.5}, rule);
  EXPECT_EQ(iso.work.saddles, 1u);
  EXPECT_EQ(iso.lines.size(), 2u);
  // f = sw + (se − sw) x + (nw − sw) y + (sw − se − nw + ne) x y; ∇f = 0 at (xs, ys).
  const double d = sw - se - nw + ne;
  const double xs = -(nw - sw) / d, ys = -(se - sw) / d;
  bool all = true;
  for (const auto& l : iso.lines) {
    EXPECT_EQ(l.points.size(), 2u);
    const Point2 p = l.points.front(), q = l.points.back();
    all = all && ((p.x < xs) == (q.x < xs)) && ((p.y < ys) == (q.y < ys));
  }
  return all;
}

TEST(Isotherms, SaddlePairingFollowsTheBilinearInterpolant) {
  EXPECT_TRUE(pairs_follow_the_bilinear({1, 0, 0, 1.2}, SaddleRule::Decider));
  EXPECT_TRUE(pairs_follow_the_bilinear({1, 0, 0, 0.8}, SaddleRule::Decider));
  EXPECT_TRUE(pairs_follow_the_bilinear({1, 0.3, 0.3, 0.55}, SaddleRule::Decider));
  // The corner mean (0.5375 > 0.5) gets the last one wrong: the check can fail.
  EXPECT_TRUE(pairs_follow_the_bilinear({1, 0, 0, 1.2}, SaddleRule::Mean));
  EXPECT_FALSE(pairs_follow_the_bilinear({1, 0.3, 0.3, 0.55}, SaddleRule::Mean));
  // Neighbour (the shorter pair of segments) agrees with the decider on these three squares.
  EXPECT_TRUE(pairs_follow_the_bilinear({1, 0, 0, 1.2}, SaddleRule::Neighbour));
  EXPECT_TRUE(pairs_follow_the_bilinear({1, 0, 0, 0.8}, SaddleRule::Neighbour));
  EXPECT_TRUE(pairs_follow_the_bilinear({1, 0.3, 0.3, 0.55}, SaddleRule::Neighbour));
}

TEST(Isotherms, WorkIsEdgesTimesLogKPlusOutput) {
  const QuadMesh mesh = quad_grid(64, 64);
  const auto t = sample(mesh, wavy);
  const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
  const Isotherms k1 = compute_isotherms(mesh, t, quadra::fem::levels_inside(*lo, *hi, 32));
  const Isotherms k2 = compute_isotherms(mesh, t, quadra::fem::levels_inside(*lo, *hi, 64));
  const auto& w1 = k1.work;
  const auto& w2 = k2.work;
  // Every edge once, whatever k.
  EXPECT_EQ(w1.edges_visited, 2u * 64 * 65);
  EXPECT_EQ(w2.edges_visited, w1.edges_visited);
  // The binary search costs one more probe per edge at most when k doubles ...
  EXPECT_LE(w1.search_steps, w1.edges_visited * 6);  // ceil(log2(33)) = 6
  EXPECT_LE(w2.search_steps, w2.edges_visited * 7);
  EXPECT_LE(w2.search_steps - w1.search_steps, w1.edges_visited + w1.edges_visited / 10);
  EXPECT_LT(double(w2.search_steps) / w1.search_steps, 1.25);
  // ... while the output-proportional part doubles.
  const double ratio = double(w2.crossings) / w1.crossings;
  EXPECT_GT(ratio, 1.9);
  EXPECT_LT(ratio, 2.1);
  EXPECT_NEAR(double(w2.segments) / w1.segments, ratio, 0.05);
  // A per-element scan of the k levels would cost M·k = 4096·64 level tests.
  EXPECT_LT(w2.search_steps, 4096u * 64 / 4);
  std::cout << "k = 32: edges " << w1.edges_visited << ", probes " << w1.search_steps
            << ", crossings " << w1.crossings << "; k = 64: edges " << w2.edges_visited
            << ", probes " << w2.search_steps << ", crossings " << w2.crossings << "\n";
}

TEST(Isotherms, BadInput) {
  const QuadMesh mesh = quad_grid(2, 2);
  std::vector<double> t(mesh.nodes.size(), 0.0);
  EXPECT_THROW((void)compute_isotherms(mesh, {1.0}, {0.5}), std::invalid_argument);
  EXPECT_THROW((void)compute_isotherms(mesh, t, {NAN}), quadra::geometry::InputError);
  t[3] = INFINITY;
  EXPECT_THROW((void)compute_isotherms(mesh, t, {0.5}), quadra::geometry::InputError);
  EXPECT_EQ(quadra::fem::parse_saddle_rule("mean"), SaddleRule::Mean);
  EXPECT_THROW((void)quadra::fem::parse_saddle_rule("nearest"), std::invalid_argument);
  EXPECT_EQ(quadra::fem::levels_inside(0, 10, 4), (std::vector<double>{2, 4, 6, 8}));
  EXPECT_TRUE(quadra::fem::levels_inside(1, 1, 4).empty());
}

}  // namespace
