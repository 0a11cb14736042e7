// Exact planar points and polygons with rational coordinates.
#pragma once

#include <vector>

#include "kernel/rational.h"

namespace fineplan {

struct Point2 {
  Rational x, y;
  friend bool operator==(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }
};

// Vertices in order; edge k runs from vertex k to vertex k+1 (mod n).
using Polygon = std::vector<Point2>;

}  // namespace fineplan
