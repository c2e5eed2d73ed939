#pragma once
// The spacing of doubles: how finely coordinates near a value can be placed.
#include <cmath>

namespace quadra::geometry {

/// The gap from |x| to the next larger double (one ulp at x), in x's units.
[[nodiscard]] inline double ulp(double x) {
  const double m = std::abs(x);
  return std::nextafter(m, INFINITY) - m;
}

}  // namespace quadra::geometry
