#pragma once
// A point of the plane, in the polygon's own units.

namespace quadra::geometry {

/// A point (or vector) of the plane; plain doubles, the coordinates are the user's units.
struct Point2 {
  double x = 0.0;  ///< abscissa
  double y = 0.0;  ///< ordinate
  friend bool operator==(const Point2&, const Point2&) = default;
};

}  // namespace quadra::geometry
