// fit_size_to_count against count functions with known answers.
#include "apps/size_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace quadra::apps {
namespace {

/// An area term and a boundary term, like a mesher's count: 1 / h^2 + boundary / h.
std::uint64_t area_and_boundary(double h, double boundary) {
  return std::uint64_t(std::llround(1.0 / (h * h) + boundary / h));
}

TEST(SizeFit, AnAreaLawIsHitInOneStep) {
  std::vector<double> asked;
  const SizeFit fit = fit_size_to_count(0.01, 40000.0, 4, 0.1, [&](double h) {
    asked.push_back(h);
    return std::optional<std::uint64_t>(area_and_boundary(h, 0.0));
  });
  // 1/h^2 = 10000 at h = 0.01; one step of sqrt(10000 / 40000) gives h = 0.005 exactly.
  ASSERT_EQ(asked.size(), 2u);
  EXPECT_DOUBLE_EQ(asked[1], 0.005);
  EXPECT_EQ(fit.count, 40000u);
  EXPECT_EQ(fit.runs, 2);
  EXPECT_TRUE(fit.within);
}

TEST(SizeFit, ABoundaryTermIsFoundByTheSecantSteps) {
  // Twice the target at the start, as Gmsh's all-quad mode on norway.
  const SizeFit fit = fit_size_to_count(0.0025, 100000.0, 4, 0.05, [](double h) {
    return std::optional<std::uint64_t>(area_and_boundary(h, 250.0));
  });
  EXPECT_TRUE(fit.within);
  EXPECT_LE(fit.runs, 4);
  EXPECT_NEAR(double(fit.count) / 1e5, 1.0, 0.05);
  EXPECT_GT(fit.size, 0.0025);
}

TEST(SizeFit, AFloorOfTheCountGivesTheClosestRunNotAFakeFit) {
  // A count that never falls below 37000 (boundary-bound, as norway at 1e4): the best run is
  // reported, and within says the target was not reached.
  const SizeFit fit = fit_size_to_count(0.02, 10000.0, 4, 0.1, [](double h) {
    return std::optional<std::uint64_t>(37000 + area_and_boundary(h, 0.0));
  });
  EXPECT_FALSE(fit.within);
  EXPECT_EQ(fit.runs, 4);
  EXPECT_GE(fit.count, 37000u);
  EXPECT_LT(fit.count, 37000u + 2500u);  // the last, largest h: 1/h^2 small
}

TEST(SizeFit, AFailedFirstRunLeavesTheStartSize) {
  const SizeFit fit =
      fit_size_to_count(0.3, 1000.0, 4, 0.1, [](double) { return std::optional<std::uint64_t>(); });
  EXPECT_EQ(fit.runs, 1);
  EXPECT_EQ(fit.count, 0u);
  EXPECT_DOUBLE_EQ(fit.size, 0.3);
  EXPECT_FALSE(fit.within);
}

TEST(SizeFit, AFailedLaterRunKeepsTheBestSoFar) {
  int calls = 0;
  const SizeFit fit = fit_size_to_count(0.01, 40000.0, 4, 0.01, [&](double h) {
    ++calls;
    if (calls == 2) return std::optional<std::uint64_t>();
    return std::optional<std::uint64_t>(area_and_boundary(h, 0.0));
  });
  EXPECT_EQ(fit.runs, 2);
  EXPECT_DOUBLE_EQ(fit.size, 0.01);
  EXPECT_EQ(fit.count, 10000u);
  EXPECT_FALSE(fit.within);
}

}  // namespace
}  // namespace quadra::apps
