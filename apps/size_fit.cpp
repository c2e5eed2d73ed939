// fit_size_to_count: a secant search on log(count) against log(h).
#include "apps/size_fit.hpp"

#include <algorithm>
#include <cmath>

namespace quadra::apps {

namespace {

/// |count / target - 1|: how far a count is from the target, relatively.
double miss(std::uint64_t count, double target) { return std::abs(double(count) / target - 1.0); }

}  // namespace

SizeFit fit_size_to_count(double h0, double target, int max_runs, double tolerance,
                          const std::function<std::optional<std::uint64_t>(double)>& count_at) {
  SizeFit best;
  double h = h0, prev_h = 0.0, prev_count = 0.0;
  for (int run = 1; run <= std::max(max_runs, 1); ++run) {
    const std::optional<std::uint64_t> count = count_at(h);
    best.runs = run;
    if (!count || *count == 0) break;
    if (best.count == 0 || miss(*count, target) < miss(best.count, target)) {
      best.size = h;
      best.count = *count;
    }
    best.within = miss(best.count, target) <= tolerance;
    if (best.within) break;
    // count ~ c / h^p: the exponent from the last two runs where they differ enough to tell.
    double p = 2.0;
    if (prev_h > 0.0 && std::abs(std::log(h / prev_h)) > 1e-3 && prev_count > 0.0)
      p = std::clamp(-std::log(double(*count) / prev_count) / std::log(h / prev_h), 0.5, 4.0);
    // A smaller h at most halves it (at most 4 times the elements, if the count goes as 1/h²:
    // a flat count gives p = 0.5, and a step as large could ask a mesher for 16 times the target).
    const double factor = std::clamp(std::pow(double(*count) / target, 1.0 / p), 0.5, 4.0);
    prev_h = h;
    prev_count = double(*count);
    h *= factor;
  }
  if (best.count == 0) best.size = h0;
  return best;
}

}  // namespace quadra::apps
