// The splitting cost's terms against golden values (mesh/splitting_cost.hpp).
#include "mesh/splitting_cost.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace quadra::mesh {
namespace {

/// φ for the smallest angle of a chord: (90° − angle)₊ / 90°, plus 1000 under 30° and
/// kSliverTier (1e6) more under 1°.
TEST(SplittingCost, AngleTermTiers) {
  struct Row {
    double smallest_deg, phi;
  };
  for (const Row& r : {Row{90.0, 0.0}, Row{120.0, 0.0}, Row{45.0, 0.5}, Row{30.0, 2.0 / 3.0},
                       Row{29.0, 1000.0 + 61.0 / 90.0}, Row{1.0, 1000.0 + 89.0 / 90.0},
                       Row{0.5, 1001000.0 + 89.5 / 90.0}, Row{0.0066, 1001000.0 + 89.9934 / 90.0},
                       Row{0.0, 1001001.0}})
    EXPECT_NEAR(angle_term_of_smallest(r.smallest_deg), r.phi, 1e-9) << r.smallest_deg;
  EXPECT_EQ(kSliverTier, 1e6);
}

/// angle_term takes the smallest of the four angles at both ends: a chord along the bisector of
/// a square's corners has 45° everywhere; one leaving 0.5° at one end is in the sliver tier.
TEST(SplittingCost, AngleTermOfCorners) {
  const Corner lower_left{{0, 1}, {0, 0}, {1, 0}}, upper_right{{1, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(angle_term(lower_left, upper_right), 0.5, 1e-12);
  // From (0, 0) towards (1, tan 0.5°): 0.5° from the edge to (1, 0).
  const double t = std::tan(0.5 * 3.14159265358979323846 / 180.0);
  const Corner far{{1.0, t - 1.0}, {1.0, t}, {1.0, t + 1.0}};  // on the line x = 1
  EXPECT_GE(angle_term(lower_left, far), kSliverTier);
}

TEST(SplittingCost, LengthFactorBalanceAndWeights) {
  EXPECT_DOUBLE_EQ(length_term(3.0, 2.0), 1.5);
  EXPECT_DOUBLE_EQ(factor_term(3.0, 2.0, 2), 0.5);
  EXPECT_DOUBLE_EQ(factor_term(4.0, 2.0, 2), 0.0);
  EXPECT_DOUBLE_EQ(balance_term(1.0, 3.0), 0.5);
  EXPECT_DOUBLE_EQ(balance_term(-1.0, 1.0), 0.0);  // signed areas count by size
  EXPECT_DOUBLE_EQ(balance_term(0.0, 0.0), 0.0);
  const CostTerms t{0.5, 1.5, 0.5, 0.25};
  EXPECT_DOUBLE_EQ(weighted_cost(t, CostWeights{}), 0.5 + 0.25 * 1.5 + 0.5 * 0.5 + 0.5 * 0.25);
  EXPECT_DOUBLE_EQ(weighted_cost(t, CostWeights{1, 0, 0, 0}), 0.5);
}

}  // namespace
}  // namespace quadra::mesh
