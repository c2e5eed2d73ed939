// Fitting a mesher's size parameter to a target element count, for `quadra bench`: Gmsh's
// count at h = a or 2a is 1.15-2.5x the target on coastlines (it refines along short boundary
// edges), and the benchmark compares methods at the same quad count.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

namespace quadra::apps {

/// The outcome of fit_size_to_count.
struct SizeFit {
  double size = 0.0;        ///< the size whose count came closest to the target
  std::uint64_t count = 0;  ///< the element count at that size
  int runs = 0;             ///< how many times count_at was called
  bool within = false;      ///< |count / target - 1| <= tolerance at `size`
};

/// Searches h > 0 with count_at(h) within `tolerance` (relative) of `target` elements.
/// Inputs: start size h0 > 0 (polygon units), target > 0 elements, at most max_runs >= 1 calls
/// of count_at (the element count at a size, or nothing when that run failed). Each step assumes
/// count ~ c / h^p and takes p from the last two runs (p = 2 for the first step), clamped to
/// [0.5, 4], and a step in h of at most 4x up and 2x down. Output: the best size found; count_at's
/// failure at the first size gives runs = 1, count = 0, within = false.
SizeFit fit_size_to_count(double h0, double target, int max_runs, double tolerance,
                          const std::function<std::optional<std::uint64_t>(double)>& count_at);

}  // namespace quadra::apps
