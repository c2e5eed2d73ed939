// The Pareto front of quadra sweep's plot (apps/plot_sweep.cpp): a golden table of point sets
// (x minimized, y maximized) with the exact front indices, sorted by x then index.
#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "apps/plot_sweep.hpp"

namespace quadra::apps {
namespace {

/// One golden case: the points and the expected front, in order.
struct ParetoCase {
  std::string name;                ///< what the case exercises
  std::vector<double> x;           ///< to minimize (irregular share in the plot)
  std::vector<double> y;           ///< to maximize (min scaled Jacobian in the plot)
  std::vector<std::size_t> front;  ///< expected indices, sorted by x, ties by index
};

const std::vector<ParetoCase> kCases = {
    {"no points", {}, {}, {}},
    {"a single point", {0.3}, {0.4}, {0}},
    {"two equal points: neither dominates", {0.1, 0.1}, {0.5, 0.5}, {0, 1}},
    {"equal x: the higher y wins", {0.2, 0.2}, {0.5, 0.7}, {1}},
    {"equal y: the lower x wins", {0.3, 0.1}, {0.6, 0.6}, {1}},
    {"one point dominates all", {0.5, 0.0, 0.2, 0.0}, {0.5, 1.0, 0.9, 0.2}, {1}},
    {"a trade-off, given out of order, comes back sorted by x",
     {0.3, 0.1, 0.2, 0.25},
     {0.9, 0.2, 0.5, 0.45},
     {1, 2, 0}},
    {"duplicates on the front are both kept, dominated duplicates both dropped",
     {0.1, 0.1, 0.2, 0.05, 0.2},
     {0.3, 0.3, 0.3, 0.1, 0.3},
     {3, 0, 1}},
    {"a staircase: every point on the front",
     {0.4, 0.3, 0.2, 0.1},
     {0.4, 0.3, 0.2, 0.1},
     {3, 2, 1, 0}},
    {"a chain: each point dominated by the next", {0.4, 0.3, 0.2, 0.1}, {0.1, 0.2, 0.3, 0.4}, {3}},
    {"negative and zero values", {-1.0, 0.0, -1.0, 2.0}, {0.0, 3.0, -0.5, 3.0}, {0, 1}},
};

TEST(ParetoFront, GoldenTable) {
  for (const ParetoCase& c : kCases) {
    SCOPED_TRACE(c.name);
    ASSERT_EQ(c.x.size(), c.y.size());
    EXPECT_EQ(pareto_front(c.x, c.y), c.front);
  }
}

TEST(ParetoFront, NoFrontPointIsDominatedAndEveryOtherPointIs) {
  // 7 × 7 lattice with a few points pushed up: check the definition point by point.
  std::vector<double> x, y;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) {
      x.push_back(0.1 * i);
      y.push_back(0.1 * j + ((i * 7 + j) % 5 == 0 ? 0.35 : 0.0));
    }
  const std::vector<std::size_t> front = pareto_front(x, y);
  std::vector<char> on(x.size(), 0);
  for (std::size_t i : front) on[i] = 1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < x.size(); ++j)
      dominated |= x[j] <= x[i] && y[j] >= y[i] && (x[j] < x[i] || y[j] > y[i]);
    EXPECT_EQ(bool(on[i]), !dominated) << "point " << i;
  }
  for (std::size_t k = 1; k < front.size(); ++k) EXPECT_LE(x[front[k - 1]], x[front[k]]);
}

}  // namespace
}  // namespace quadra::apps
