// Template search: golden results of random star-shaped rings (quad count and plan_score).
#include "mesh/quad_templates.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "mesh/fill_plan.hpp"
#include "mesh/polygon_generators.hpp"

namespace quadra::mesh {
namespace {

/// Ring k of the table: 8 nodes when k is a multiple of 3, else 10, at sorted random angles and
/// radii in [0.5, 1) (std::mt19937_64 seeded 20261222, doubles from its top 53 bits).
std::vector<std::vector<Point2>> random_star_rings(int count) {
  std::mt19937_64 rng(20261222);
  auto u = [&] { return test::unit_double(rng); };
  std::vector<std::vector<Point2>> rings;
  for (int k = 0; k < count; ++k) {
    const int n = k % 3 == 0 ? 8 : 10;
    std::vector<double> theta(n);
    for (double& t : theta) t = u() * 2.0 * std::numbers::pi;
    std::sort(theta.begin(), theta.end());
    std::vector<Point2> ring;
    for (int i = 0; i < n; ++i) {
      const double r = 0.5 + 0.5 * u();
      ring.push_back({r * std::cos(theta[i]), r * std::sin(theta[i])});
    }
    rings.push_back(ring);
  }
  return rings;
}

struct Golden {
  int ring;      // index in random_star_rings
  int quads;     // quads of the best plan, -1: no valid template
  double score;  // its plan_score
};

// Recorded with the exhaustive search before acute corners pruned it (commit 6639f55): the
// pruning must leave every result as it was, to the bit.
constexpr Golden kGolden[] = {
    {0, 5, 0.17313897490649977},
    {1, 10, 0.45027709042448288},
    {2, 6, 0.50831803606592885},
    {3, 4, 0.67842100441110043},
    {4, 5, 0.66480223321049525},
    {5, 9, 0.39438881522466313},
    {6, -1, 0.0},
    {7, 4, 0.51110835017542322},
    {8, 6, 0.42457846679537337},
    {9, 5, 0.58735192837665917},
    {10, 7, 0.24861463787062138},
    {11, 7, 0.26293833204911715},
    {12, 4, 0.44411839662762997},
    {13, 11, 0.2855499245555988},
    {14, 8, 0.443007096344391},
    {15, 6, 0.21916545549471136},
    {16, 9, 0.51619486188657437},
    {17, 5, 0.66395104811396088},
    {18, 4, 0.62514702115752008},
    {19, 5, 0.59980024478936156},
    {20, 12, 0.68950113560052873},
    {21, 3, 0.59430321629321181},
    {22, 6, 0.51285098254247696},
    {23, 9, 0.44141735713804331},
    {24, 4, 0.74010643515645813},
    {25, 9, 0.56721376476424434},
    {26, 6, 0.6277660498618014},
    {27, 4, 0.69667705545233727},
    {28, 9, 0.61282074909600148},
    {29, 8, 0.27841967022719138},
    {30, 5, 0.42332720343343894},
    {31, 9, 0.4191879797503843},
    {32, 9, 0.735788770955904},
    {33, 4, 0.67030074334675138},
    {34, 8, 0.57485905578368224},
    {35, 7, 0.5556286304793373},
    {36, 4, 0.51325931857039997},
    {37, 5, 0.66650390770840517},
    {38, 7, 0.089024504026619489},
    {39, 4, 0.48921426312711452},
    {40, 8, 0.40529926471045952},
    {41, 7, 0.20057896266116845},
    {42, 5, 0.48827900537080848},
    {43, 5, 0.42839934860501383},
    {44, 7, 0.7204056710722534},
    {45, 6, 0.46829603845005791},
    {46, 5, 0.62311246905218265},
    {47, 6, 0.62030679159384738},
    {48, 4, 0.51920179361657659},
    {49, 11, 0.33119768612012829},
    {50, 7, 0.53984326209728084},
    {51, 5, 0.66021444468243817},
    {52, 6, 0.65480846352314892},
    {53, -1, 0.0},
    {54, 4, 0.60301744524590395},
    {55, 6, 0.68264338911686973},
    {56, 10, 0.61406620432663928},
    {57, 4, 0.21527255204461268},
    {58, 11, 0.31744660664717211},
    {59, 5, 0.67481382464090034},
};

TEST(QuadTemplates, RandomStarRingsKeepTheExhaustiveSearchsResults) {
  const auto rings = random_star_rings(int(std::size(kGolden)));
  for (const Golden& g : kGolden) {
    SCOPED_TRACE("ring " + std::to_string(g.ring));
    const auto plan = best_template_plan(rings[std::size_t(g.ring)]);
    if (g.quads < 0) {
      EXPECT_FALSE(plan.has_value());
      continue;
    }
    ASSERT_TRUE(plan.has_value());
    EXPECT_TRUE(plan_is_valid(*plan));
    EXPECT_EQ(plan->quads.size(), std::size_t(g.quads));
    EXPECT_EQ(plan_score(*plan), g.score);
  }
}

}  // namespace
}  // namespace quadra::mesh
